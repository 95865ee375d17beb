add_executable(common_tests
  gltf_import_test.cpp
  gltf_textures_test.cpp
  animation_test.cpp
  temporal_test.cpp
  animated_png_test.cpp
  tangents_mikktspace_test.cpp
  scene_loader_test.cpp
  scene_kinds_test.cpp
  scene_parameters_test.cpp
  environment_test.cpp
  shapes_test.cpp
  side_files_test.cpp
  shading_test.cpp
  textures_test.cpp
  metallic_roughness_test.cpp
  image_io_test.cpp
  output_safety_test.cpp
  metrics_test.cpp
  shadow_artefacts_test.cpp
  artefact_sections_test.cpp
  html_report_test.cpp
  flip_test.cpp
  fuzz_regression_test.cpp
  setting_spec_test.cpp
)
target_link_libraries(common_tests PRIVATE common test_support OpenImageIO::OpenImageIO GTest::gtest_main TBB::tbb TinyGLTF::TinyGLTF ZLIB::ZLIB)
target_compile_definitions(common_tests PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           DUO_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
gtest_discover_tests(common_tests)
# The layers (util < image < scene < render < metrics < report < the backends
# < suite, bench < app), checked on every #include of the tree.
add_test(NAME Layers.EveryIncludePointsDown COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
