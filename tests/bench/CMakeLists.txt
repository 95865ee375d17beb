# bench's own arithmetic (never its timings: speed is measured by duorender bench, not asserted).
add_executable(bench_tests frame_ms_test.cpp scaling_fit_test.cpp)
target_link_libraries(bench_tests PRIVATE duo_bench GTest::gtest_main)
gtest_discover_tests(bench_tests)
