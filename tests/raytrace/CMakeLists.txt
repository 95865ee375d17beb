add_executable(raytrace_tests
  test_scene.cpp
  embree_test.cpp
  ray_offset_test.cpp
  render_loop_test.cpp
  shading_test.cpp
  channels_test.cpp
  shadow_test.cpp
  robustness_test.cpp
  reference_precision_test.cpp
  renderer_test.cpp
  integrators_test.cpp
  settings_listing_test.cpp
  phong_environment_test.cpp
  metallic_roughness_test.cpp
  sky_sampling_test.cpp
  emissive_map_test.cpp
)
# TBB directly: render_loop_test sizes its own task_arena.
target_link_libraries(raytrace_tests PRIVATE raytrace test_support TBB::tbb GTest::gtest_main)
target_compile_definitions(raytrace_tests PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(raytrace_tests NO_PRETTY_VALUES)
