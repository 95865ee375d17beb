# The CLI's promises: exit codes, clear errors, outputs written whole or not at
# all; and the bundled scene library: duorender scenes, and every scene rendered
# with both backends; duorender suite run, killed, resumed, sliced and merged,
# and through a real single-node Slurm (slurm_test.cpp).
add_executable(cli_tests cli_test.cpp hostile_cli_test.cpp settings_cli_test.cpp scenes_cli_test.cpp suite_cli_test.cpp slurm_test.cpp)
target_link_libraries(cli_tests PRIVATE common test_support GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE DUORENDER="$<TARGET_FILE:duorender>"
                                             DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                             DUO_SUITES_DIR="${PROJECT_SOURCE_DIR}/suites"
                                             DUO_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
add_dependencies(cli_tests duorender)
gtest_discover_tests(cli_tests)
