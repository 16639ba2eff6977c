# The `sievelab` command: one executable, one file per subcommand group.
# The built-in default scene: scenarios/default.toml compiled in as a string.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/default.toml SIEVELAB_DEFAULT_SCENE)
configure_file(builtin_scenes.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/builtin_scenes.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/default.toml)

add_executable(sievelab
  main.cpp
  run_command.cpp
  batch_command.cpp
  info_command.cpp
)
target_include_directories(sievelab PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sievelab PRIVATE sievelab_core CLI11::CLI11 nlohmann_json::nlohmann_json sievelab_warnings)
if(TARGET sievelab_ml)  # `sievelab learn ...` (SIEVELAB_ENABLE_ML)
  target_sources(sievelab PRIVATE learn_command.cpp learn_active_command.cpp sweep_active.cpp)
  target_link_libraries(sievelab PRIVATE sievelab_ml)
  target_compile_definitions(sievelab PRIVATE SIEVELAB_HAVE_ML)
endif()
if(TARGET sievelab_superellipse)  # `sievelab superellipse ...` (SIEVELAB_ENABLE_SUPERELLIPSE)
  target_sources(sievelab PRIVATE superellipse_command.cpp)
  target_link_libraries(sievelab PRIVATE sievelab_superellipse)
  target_compile_definitions(sievelab PRIVATE SIEVELAB_HAVE_SUPERELLIPSE)
endif()
if(TARGET sievelab_porosity)  # `sievelab porosity` (SIEVELAB_ENABLE_OPENVDB)
  target_sources(sievelab PRIVATE porosity_command.cpp)
  target_link_libraries(sievelab PRIVATE sievelab_porosity)
  target_compile_definitions(sievelab PRIVATE SIEVELAB_HAVE_POROSITY)
endif()
if(TARGET sievelab_render)  # `sievelab render` (SIEVELAB_ENABLE_OSMESA)
  target_sources(sievelab PRIVATE render_command.cpp)
  target_link_libraries(sievelab PRIVATE sievelab_render)
  target_compile_definitions(sievelab PRIVATE SIEVELAB_HAVE_RENDER)
endif()
# `sievelab sweep` (core/sweep/; MPI inside sievelab_sweep when SIEVELAB_ENABLE_MPI)
target_sources(sievelab PRIVATE sweep_command.cpp)
target_link_libraries(sievelab PRIVATE sievelab_sweep)
# `sievelab plot` (gnuplot at run time)
target_sources(sievelab PRIVATE plot_command.cpp)
target_link_libraries(sievelab PRIVATE sievelab_plot)
