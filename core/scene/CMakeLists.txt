# Scene files (TOML, toml++) and particle insertion: host code only, no Kokkos (so toml++ never meets nvcc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(sievelab_scene STATIC
  scene_spec.cpp
  scene_file.cpp
  toml_fields.cpp
  toml_includes.cpp
  screen_parts.cpp
  insertion.cpp
)
target_include_directories(sievelab_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_scene PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::TOMLPLUSPLUS sievelab_warnings)
