# The `sievelab` command: one executable, one file per subcommand group.
add_executable(sievelab
  main.cpp
  run_command.cpp
)
target_include_directories(sievelab PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab PRIVATE sievelab_core CLI11::CLI11 nlohmann_json::nlohmann_json sievelab_warnings)
