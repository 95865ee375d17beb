# duorender bench's measurements (a library the CLI links), and Google Benchmark
# micro-benchmarks of hot kernels. Neither runs under ctest: speed is measured
# here, never by timed unit tests.
add_library(duo_bench STATIC
  embree_ceilings.cpp
  exr_write_check.cpp
  fill_floor.cpp
  flip_peer.cpp
  integrator_throughput.cpp
  metric_throughput.cpp
  pass_clock_check.cpp
  raster_passes.cpp
  tutorial_pathtracer.cpp
  scaling.cpp
  scaling_plot.cpp
)
target_link_libraries(duo_bench PUBLIC common PRIVATE raster raytrace embree TBB::tbb)
# The fill passes use the rasterizer's embedded full-screen vertex stage (raster_shaders.h).
target_include_directories(duo_bench PRIVATE ${PROJECT_BINARY_DIR}/raster/generated)

add_executable(micro_bench environment_bench.cpp metrics_bench.cpp primary_pass_bench.cpp shading_bench.cpp)
target_link_libraries(micro_bench PRIVATE common duo_bench raytrace benchmark::benchmark_main)
target_compile_definitions(micro_bench PRIVATE DUO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
