# Rendering tests (issue 7 section 4): known scenes through the OSMesa renderer, colour maps, cameras,
# snapshots drawn from run directories, animations through ffmpeg.
add_executable(sievelab_render_tests
  ${PROJECT_SOURCE_DIR}/tests/io/io_test_util.cpp
  test_renderer.cpp
  test_scene_drawing.cpp
)
target_include_directories(sievelab_render_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_render_tests PRIVATE sievelab_render sievelab_io GTest::gtest_main sievelab_warnings)
gtest_discover_tests(sievelab_render_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render)

# The commands end to end on a small run directory (tests/render/make_test_run.cpp).
add_executable(sievelab_make_test_run make_test_run.cpp)
target_include_directories(sievelab_make_test_run PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_make_test_run PRIVATE sievelab_io nlohmann_json::nlohmann_json sievelab_warnings)
if(TARGET sievelab AND TARGET sievelab_porosity)
  add_test(NAME render_cli_pictures
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_pictures_test.sh $<TARGET_FILE:sievelab> $<TARGET_FILE:sievelab_make_test_run>)
  set_tests_properties(render_cli_pictures PROPERTIES LABELS render PASS_REGULAR_EXPRESSION "PASS")
endif()
