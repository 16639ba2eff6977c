# Pictures and porosity benchmarks (issue 7): they print JSON; results in bench/results/render_*.json and
# bench/results/porosity_*.json.
if(TARGET sievelab_render)
  add_executable(bench_render bench_render.cpp)
  target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_render PRIVATE sievelab_render nlohmann_json::nlohmann_json sievelab_warnings)
endif()
if(TARGET sievelab_porosity)
  add_executable(bench_porosity_convergence porosity_convergence.cpp)
  target_include_directories(bench_porosity_convergence PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_porosity_convergence PRIVATE sievelab_porosity nlohmann_json::nlohmann_json sievelab_warnings)
endif()
