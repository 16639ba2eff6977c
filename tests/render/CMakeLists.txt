# Rendering tests (issue 7 section 4): known scenes through the OSMesa renderer, colour maps, cameras,
# snapshots drawn from run directories, animations through ffmpeg.
add_executable(sievelab_render_tests
  ${PROJECT_SOURCE_DIR}/tests/io/io_test_util.cpp
  test_renderer.cpp
)
target_include_directories(sievelab_render_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_render_tests PRIVATE sievelab_render sievelab_io GTest::gtest_main sievelab_warnings)
gtest_discover_tests(sievelab_render_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render)
