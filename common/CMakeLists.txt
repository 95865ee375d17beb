# common, in layers: each a library that links only the layers below it, so
# an upper layer's symbol used from below fails to link, and
# tests/common/layers_test.sh fails on an #include that points up:
#   util < image < scene (with shading) < render < metrics < report.
# `common` is all of them, for the backends and the app.
add_library(common_util STATIC
  util/atomic_file.cpp
  util/cancellation.cpp
  util/frame_range.cpp
  util/interrupt_cleanup.cpp
  util/regular_file.cpp
  util/resource_limits.cpp
  util/setting_spec.cpp
  util/subprocess.cpp
)
target_include_directories(common_util PUBLIC ${PROJECT_SOURCE_DIR})
add_library(common_image STATIC
  image/image.cpp
  image/image_io.cpp
  image/rgb8_image.cpp
  image/texture_image.cpp
)
target_include_directories(common_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common_image PUBLIC common_util)
add_library(common_scene STATIC
  scene/camera.cpp
  scene/json_reader.cpp
  scene/gltf_import.cpp
  scene/imported_shapes.cpp
  scene/scene_json.cpp
  scene/animation.cpp
  scene/texture_json.cpp
  scene/overrides.cpp
  scene/obj_materials.cpp
  scene/shapes.cpp
  scene/mesh_check.cpp
  scene/translate.cpp
  scene/area_light.cpp
  scene/tangents.cpp
  scene/texture_lookup.cpp
  scene/environment.cpp
  shading/shading.cpp
  shading/dfg_table.cpp
)
target_include_directories(common_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common_scene PUBLIC common_image common_brdf)
# The environment-BRDF table is integrated at build time (common/shading/dfg_table.h)
# by a tool over the BRDF's own sampling code, common_brdf.
add_library(common_brdf STATIC
  shading/ggx_vndf.cpp
  shading/dfg_integral.cpp
)
target_include_directories(common_brdf PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(make_dfg_table shading/make_dfg_table.cpp)
target_link_libraries(make_dfg_table PRIVATE common_brdf TBB::tbb)
set(DUO_DFG_DATA ${CMAKE_CURRENT_BINARY_DIR}/generated/dfg_table_data.inc)
add_custom_command(
  OUTPUT ${DUO_DFG_DATA}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND make_dfg_table > ${DUO_DFG_DATA}.tmp
  COMMAND ${CMAKE_COMMAND} -E rename ${DUO_DFG_DATA}.tmp ${DUO_DFG_DATA}
  DEPENDS make_dfg_table
  COMMENT "Integrating the environment-BRDF table"
  VERBATIM)
target_sources(common_scene PRIVATE ${DUO_DFG_DATA})
target_include_directories(common_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_library(common_render STATIC
  render/channels.cpp
  render/scene_description.cpp
  render/render_record.cpp
  render/supersampling.cpp
)
target_include_directories(common_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common_render PUBLIC common_scene)
add_library(common_metrics STATIC
  metrics/pixel_mask.cpp
  metrics/mae.cpp
  metrics/mse.cpp
  metrics/rmse.cpp
  metrics/max_error.cpp
  metrics/psnr.cpp
  metrics/relmse.cpp
  metrics/smape.cpp
  metrics/ssim.cpp
  metrics/flip.cpp
  metrics/flip_color.cpp
  metrics/flip_feature.cpp
  metrics/metric_table.cpp
  metrics/distance_transform.cpp
  metrics/shadow_artefacts.cpp
  metrics/temporal.cpp
  metrics/ao_artefacts.cpp
  metrics/comparison.cpp
)
target_include_directories(common_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common_metrics PUBLIC common_render)
add_library(common_report STATIC
  report/comparison_report.cpp
  report/base64.cpp
  report/colormap.cpp
  report/html_assets.cpp
  report/html_escape.cpp
  report/html_report.cpp
  report/json_tables.cpp
  report/pareto.cpp
  report/png_codec.cpp
  report/svg_plot.cpp
  report/thresholds.cpp
  report/comparison_page.cpp
  report/sequence_comparison.cpp
  report/animated_png.cpp
  report/folder_report.cpp
)
target_include_directories(common_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common_report PUBLIC common_metrics)
target_link_libraries(common_util PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_link_libraries(common_image PRIVATE OpenImageIO::OpenImageIO)
target_link_libraries(common_scene PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF TBB::tbb)
target_link_libraries(common_metrics PRIVATE TBB::tbb)
target_link_libraries(common_report PRIVATE OpenImageIO::OpenImageIO TBB::tbb ZLIB::ZLIB)
add_library(common INTERFACE)
target_link_libraries(common INTERFACE common_report)

