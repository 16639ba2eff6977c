# Sweeps (issue 8): sweep files, LHS, expressions, and whole sweeps through the sievelab executable over a
# tiny scene (data/tiny_bed.toml, under a second per case): the results table, failed cases, resuming after
# kill -9 and Ctrl-C, and (SIEVELAB_ENABLE_MPI) two MPI ranks on this host.
find_package(HDF5 REQUIRED COMPONENTS C)
# Paths through a generated header: quoted -D strings do not survive every compiler launcher.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/sweep_test_paths.hpp CONTENT
"#pragma once
#define SIEVELAB_EXE \"$<TARGET_FILE:sievelab>\"
#define SIEVELAB_SWEEP_TEST_DATA \"${CMAKE_CURRENT_SOURCE_DIR}/data\"
#define SIEVELAB_SWEEP_FILES \"${PROJECT_SOURCE_DIR}/scenarios/sweeps\"
#define SIEVELAB_MPIEXEC \"${MPIEXEC_EXECUTABLE}\"
")

add_executable(sievelab_sweep_tests
  test_expression.cpp
  test_lhs.cpp
  test_sweep_file.cpp
  test_sweep_run.cpp
  test_sweep_resume.cpp
)
target_include_directories(sievelab_sweep_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sievelab_sweep_tests PRIVATE sievelab_sweep sievelab_io HDF5::HDF5 GTest::gtest_main sievelab_warnings)
add_dependencies(sievelab_sweep_tests sievelab)  # the end-to-end tests run it
gtest_discover_tests(sievelab_sweep_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS sweep TIMEOUT 300)

if(SIEVELAB_ENABLE_MPI)
  add_executable(sievelab_sweep_mpi_tests test_sweep_mpi.cpp)
  target_include_directories(sievelab_sweep_mpi_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(sievelab_sweep_mpi_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main sievelab_warnings)
  add_dependencies(sievelab_sweep_mpi_tests sievelab)
  gtest_discover_tests(sievelab_sweep_mpi_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS "sweep;mpi" TIMEOUT 300)
endif()
