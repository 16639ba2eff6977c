# Superellipse benchmarks (thesis chapter 7, issue 5): they print JSON and write bench/results/ files.
foreach(name table_accuracy speed_accuracy solver_robustness packing_speed contact_count_bias)
  add_executable(superellipse_${name} ${name}.cpp)
  target_include_directories(superellipse_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(superellipse_${name} PRIVATE sievelab_superellipse sievelab_io nlohmann_json::nlohmann_json sievelab_warnings)
  if(SIEVELAB_NATIVE)  # as the library (core/superellipse/CMakeLists.txt): the inlined solver and table too
    target_compile_options(superellipse_${name} PRIVATE -march=native)
  endif()
endforeach()
target_include_directories(superellipse_solver_robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/superellipse)
