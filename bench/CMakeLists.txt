# Benchmarks print JSON; measured results are committed under bench/results/ with the machine named.
add_executable(bench_settle settle/bench_settle.cpp)
target_include_directories(bench_settle PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_settle PRIVATE sievelab_core nlohmann_json::nlohmann_json sievelab_warnings)
add_executable(bench_copy_bandwidth gpu/bench_copy_bandwidth.cpp)
target_link_libraries(bench_copy_bandwidth PRIVATE Kokkos::kokkos nlohmann_json::nlohmann_json sievelab_warnings)

if(TARGET sievelab_ml)
  add_subdirectory(ml)
endif()
if(TARGET sievelab_superellipse)
  add_subdirectory(superellipse)
endif()
add_subdirectory(render)  # pictures and porosity (issue 7); empty without OSMesa and OpenVDB
