# Raster against ray-traced reference on bundled scenes: the project's own claims.
add_executable(comparison_tests cornell_box_test.cpp acne_grazing_test.cpp aa_silhouette_test.cpp
               shadow_techniques_test.cpp planar_shadow_test.cpp reflection_cube_test.cpp
               planar_mirror_test.cpp screen_space_ao_test.cpp baked_ao_test.cpp
               far_from_origin_test.cpp stability_test.cpp coplanar_test.cpp emitters_test.cpp
               point_lamp_test.cpp textures_test.cpp baked_once_test.cpp ../raster/test_scenes.cpp)
target_link_libraries(comparison_tests PRIVATE common raster raytrace test_support GTest::gtest_main)
target_compile_definitions(comparison_tests PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           DUO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(comparison_tests)

