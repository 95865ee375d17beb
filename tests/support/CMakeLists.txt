# Scene builders and image output shared by the backends' test suites, so both
# build their scenes with the same helpers.
add_library(test_support STATIC
  chromium.cpp
  scene_builders.cpp
  test_output.cpp
)
# GTest: test_output asks GoogleTest whether the running test has failed.
target_link_libraries(test_support PUBLIC common GTest::gtest)
