# Google Benchmark micro-benchmarks of hot kernels (not run by ctest: speed is
# measured here, never by timed unit tests). `duorender bench` arrives with the
# performance issue.
add_executable(micro_bench metrics_bench.cpp shading_bench.cpp)
target_link_libraries(micro_bench PRIVATE common benchmark::benchmark_main)
