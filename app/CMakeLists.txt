add_executable(duorender main.cpp cmd_render.cpp cmd_compare.cpp cmd_report.cpp cmd_bench.cpp)
target_link_libraries(duorender PRIVATE common raster raytrace duo_bench CLI11::CLI11)
