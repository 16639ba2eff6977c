# Whole runs of small scenes through the run driver (core/run/): restarts, run-directory rules, summary keys,
# and the percolation threshold on a reduced static bed.
add_executable(sievelab_run_tests
  ${PROJECT_SOURCE_DIR}/tests/kokkos_test_main.cpp
  test_restart.cpp
  test_run_directory.cpp
  test_percolation_threshold.cpp
  test_screen_run.cpp
  test_batch_run.cpp
)
target_include_directories(sievelab_run_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(sievelab_run_tests PRIVATE ${SIEVELAB_TEST_GENERATED_INCLUDE})
target_link_libraries(sievelab_run_tests PRIVATE sievelab_core GTest::gtest sievelab_warnings)
gtest_discover_tests(sievelab_run_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS run)
