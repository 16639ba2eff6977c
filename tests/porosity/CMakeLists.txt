# Porosity tests (issue 7 sections 3-4): voxelisation against closed forms and a Monte Carlo estimate, and
# reading H5MD files of sievelab and of other tools.
find_package(HDF5 REQUIRED COMPONENTS C)
add_executable(sievelab_porosity_tests
  ${PROJECT_SOURCE_DIR}/tests/io/io_test_util.cpp
  test_voxel_porosity.cpp
  test_h5md_spheres.cpp
)
target_include_directories(sievelab_porosity_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_porosity_tests PRIVATE sievelab_porosity sievelab_io HDF5::HDF5 GTest::gtest_main sievelab_warnings)
gtest_discover_tests(sievelab_porosity_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS porosity)
