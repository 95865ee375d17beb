add_library(common STATIC
  scene/camera.cpp
  scene/json_reader.cpp
  scene/scene_json.cpp
  scene/overrides.cpp
  scene/shapes.cpp
  scene/area_light.cpp
  scene/environment.cpp
  shading/shading.cpp
  image/image.cpp
  image/image_io.cpp
  image/channels.cpp
  image/rgb8_image.cpp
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
  metrics/ao_artefacts.cpp
  metrics/comparison.cpp
  render/scene_description.cpp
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
  util/atomic_file.cpp
)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PRIVATE OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader TBB::tbb)
