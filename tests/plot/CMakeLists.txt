# Chart tests (issue 7 section 2): the gnuplot scripts (labels, units, marks, data) and, where gnuplot is
# installed (not on the GPU machine, whose CUDA/OpenMPTarget bundle carries no Debian programs), the PNGs it draws.
find_program(SIEVELAB_GNUPLOT gnuplot)
if(SIEVELAB_GNUPLOT AND NOT SIEVELAB_GPU_BUILD)
  configure_file(plot_test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tests/plot/plot_test_paths.hpp @ONLY)
  add_executable(sievelab_plot_tests
    ${PROJECT_SOURCE_DIR}/tests/io/io_test_util.cpp
    test_charts.cpp
  )
  target_include_directories(sievelab_plot_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(sievelab_plot_tests PRIVATE sievelab_plot sievelab_io GTest::gtest_main sievelab_warnings)
  gtest_discover_tests(sievelab_plot_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS plot)
endif()
