# Benchmarks of sievelab_ml (issue 6, section 4). Prints JSON; committed results go to bench/results/.
add_executable(bench_ml bench_ml.cpp)
target_include_directories(bench_ml PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_ml PRIVATE sievelab_ml sievelab_warnings)
