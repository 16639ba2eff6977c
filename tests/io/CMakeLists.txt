# I/O tests: H5MD snapshots (round trip, layout, atomic writes, reader errors) and their XDMF sidecar. The
# layout and sidecar tests look into the files with the HDF5 C API themselves.
find_package(HDF5 REQUIRED COMPONENTS C)
add_executable(sievelab_io_tests
  io_test_util.cpp
  mini_xml.cpp
  test_h5md.cpp
  test_h5md_atomic.cpp
  test_h5md_errors.cpp
  test_h5md_layout.cpp
  test_xdmf.cpp
)
target_include_directories(sievelab_io_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_io_tests PRIVATE sievelab_io HDF5::HDF5 GTest::gtest_main sievelab_warnings)
gtest_discover_tests(sievelab_io_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS io)
