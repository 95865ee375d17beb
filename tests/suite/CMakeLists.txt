# The suite: its plan, run and results, the analysis of records and the HTML report.
add_executable(suite_tests analysis_test.cpp suite_report_test.cpp suite_run_test.cpp slurm_round_test.cpp
                           run_files_test.cpp run_integrity_test.cpp suite_fields_test.cpp
                           sequence_study_test.cpp)
target_link_libraries(suite_tests PRIVATE suite test_support GTest::gtest_main)
target_compile_definitions(suite_tests PRIVATE DUO_SUITES_DIR="${PROJECT_SOURCE_DIR}/suites"
                                               DUO_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(suite_tests)
