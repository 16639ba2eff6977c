# Sweeps (issue 8): sweep files, cases, child processes, the results table, optional MPI. Host code only,
# no Kokkos: a sweep runs its cases as `sievelab run` children.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(sievelab_sweep STATIC
  expression.cpp
  lhs.cpp
  sweep_file.cpp
  cases.cpp
  manifest.cpp
  child_process.cpp
  sweep_lock.cpp
  ranks.cpp
  sweep_progress.cpp
  case_runner.cpp
  batch_jobs.cpp
  results_table.cpp
  sweep_run.cpp
)
target_include_directories(sievelab_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_sweep PUBLIC sievelab_scene sievelab_io nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::TOMLPLUSPLUS HDF5::HDF5 sievelab_warnings)
if(SIEVELAB_ENABLE_MPI)
  target_link_libraries(sievelab_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sievelab_sweep PRIVATE SIEVELAB_HAVE_MPI)
endif()
