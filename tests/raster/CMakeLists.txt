# The rasterizer's tests: most render on the process's one headless context
# (llvmpipe here), so the whole suite runs in a few seconds.
add_executable(raster_tests
  baked_ao_test.cpp
  uploaded_scene_test.cpp
  cascade_render_test.cpp
  cascades_test.cpp
  context_test.cpp
  cube_seam_test.cpp
  debug_test.cpp
  env_cube_test.cpp
  reflection_options_test.cpp
  fit_test.cpp
  lightmap_atlas_test.cpp
  moment_pass_test.cpp
  moment_planar_render_test.cpp
  render_test.cpp
  settings_test.cpp
  shadow_bias_side_test.cpp
  shadow_filter_registry_test.cpp
  shadow_technique_registry_test.cpp
  frame_graph_test.cpp
  settings_listing_test.cpp
  moment_shadow_map_test.cpp
  shadow_allocation_cube_test.cpp
  shadow_options_test.cpp
  shadow_techniques_test.cpp
  shadow_test.cpp
  supersampling_test.cpp
  target_cache_test.cpp
  phong_area_light_environment_test.cpp
  metallic_roughness_raster_test.cpp
  test_scenes.cpp
)
target_link_libraries(raster_tests PRIVATE raster test_support GTest::gtest_main)
# The moment tests build probe shaders from the embedded GLSL (raster_shaders.h).
target_include_directories(raster_tests PRIVATE ${PROJECT_BINARY_DIR}/raster/generated)
target_compile_definitions(raster_tests PRIVATE DUO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(raster_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
