add_executable(duorender main.cpp cmd_render.cpp cmd_compare.cpp cmd_report.cpp cmd_bench.cpp cmd_scenes.cpp cmd_suite.cpp cmd_info.cpp cmd_settings.cpp cmd_serve.cpp)
target_link_libraries(duorender PRIVATE common raster raytrace suite serve duo_bench CLI11::CLI11)
# duorender scenes lists the bundled scenes when given no folder.
target_compile_definitions(duorender PRIVATE DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                             DUO_SUITES_DIR="${PROJECT_SOURCE_DIR}/suites"
                                             DUO_VERSION="${PROJECT_VERSION}")
