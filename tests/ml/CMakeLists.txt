# Tests of sievelab_ml. Fixtures (and the scripts that made them) live in fixtures/.
find_package(GTest REQUIRED)
include(GoogleTest)
set(SIEVELAB_ML_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

function(sievelab_ml_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sievelab_ml GTest::gtest_main sievelab_warnings)
  target_compile_definitions(${name} PRIVATE SIEVELAB_ML_FIXTURES="${SIEVELAB_ML_FIXTURES}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ml)
endfunction()

sievelab_ml_test(test_ml_data test_table.cpp test_split.cpp test_metrics.cpp)
sievelab_ml_test(test_ml_gpr test_gpr.cpp)
sievelab_ml_test(test_ml_linear test_linear.cpp)
sievelab_ml_test(test_ml_libsvm test_libsvm.cpp)
sievelab_ml_test(test_ml_classifiers test_classifiers.cpp)
sievelab_ml_test(test_ml_process test_process_model.cpp test_surrogates.cpp)
sievelab_ml_test(test_ml_model_file test_model_file.cpp)

# End-to-end CLI test, when the `sievelab` executable is part of the build (SIEVELAB_ENABLE_ML and cli/).
if(TARGET sievelab)
  add_test(NAME ml_cli_learn COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_learn_test.sh $<TARGET_FILE:sievelab>)
  set_tests_properties(ml_cli_learn PROPERTIES LABELS ml PASS_REGULAR_EXPRESSION "PASS")
endif()
