# Tests of sievelab_ml. Fixtures (and the scripts that made them) live in fixtures/.
find_package(GTest REQUIRED)
include(GoogleTest)
# The fixture folder reaches the code through a generated header: a quoted -D string does not survive every
# compiler launcher (Kokkos's nvcc_wrapper launcher in CUDA builds).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/ml_fixture_dir.hpp
     "#pragma once\n#define SIEVELAB_ML_FIXTURES \"${CMAKE_CURRENT_SOURCE_DIR}/fixtures\"\n")

function(sievelab_ml_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sievelab_ml GTest::gtest_main sievelab_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ml)
endfunction()

sievelab_ml_test(test_ml_data test_table.cpp test_split.cpp test_metrics.cpp)
sievelab_ml_test(test_ml_gpr test_gpr.cpp test_active_learning.cpp)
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
