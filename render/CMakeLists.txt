# Pictures (issue 7 section 1): the renderer interface and its OSMesa backend (Debian libosmesa6-dev,
# OpenGL 3.3 core in Mesa's llvmpipe), PNG files (libpng), scenes drawn from snapshots, animations through
# ffmpeg. Host code only.
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(sievelab_render STATIC
  png_io.cpp
  colormap.cpp
  camera.cpp
  gl_api.cpp
  gl_scene.cpp
  osmesa_renderer.cpp
  wall_mesh.cpp
  snapshot_scene.cpp
  run_frames.cpp
  video_writer.cpp
  superellipse_outlines.cpp
  deck_mesh.cpp
)
target_include_directories(sievelab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_render PUBLIC nlohmann_json::nlohmann_json sievelab_io
                      PRIVATE PNG::PNG PkgConfig::OSMESA PkgConfig::TOMLPLUSPLUS sievelab_warnings)
# GL prototypes are declared only for decltype in gl_api.hpp (functions come from the get-proc-address
# call); defined for the whole target so that whichever header includes GL/gl.h first declares them.
target_compile_definitions(sievelab_render PRIVATE GL_GLEXT_PROTOTYPES)
