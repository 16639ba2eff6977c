# Superellipse contact (thesis chapter 7): geometry integrals, overlap database, Fourier tables (FFTW3), table files,
# and the 2D DEM with its packing driver.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)
pkg_check_modules(SE_TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)

# Packing scene files (TOML): host code only, no Kokkos (so toml++ never meets nvcc).
add_library(sievelab_superellipse_scene STATIC pack_scene.cpp)
target_include_directories(sievelab_superellipse_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_superellipse_scene PRIVATE PkgConfig::SE_TOMLPLUSPLUS sievelab_warnings)

add_library(sievelab_superellipse
  geometry.cpp
  overlap_database.cpp
  fourier_series.cpp
  fourier_table.cpp
  table_file.cpp
  validated_range.cpp
  table_contact_batch.cpp
  dem2d.cpp
  packing.cpp
)
target_include_directories(sievelab_superellipse PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_superellipse
  PUBLIC sievelab_kernels nlohmann_json::nlohmann_json sievelab_superellipse_scene
  PRIVATE PkgConfig::FFTW3 sievelab_io sievelab_warnings)
# The vector loop of the table contacts (table_contact_batch.cpp): `omp simd`, and both sides of its selects may be
# evaluated (no floating-point traps are enabled anywhere; the values are the same).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE table_contact_batch.cpp APPEND PROPERTY COMPILE_OPTIONS -fopenmp-simd -fno-trapping-math)
endif()
# This machine's vector width (AVX-512 where there is one) for the table and the exact solver alike.
if(SIEVELAB_NATIVE)
  target_compile_options(sievelab_superellipse PRIVATE -march=native)
endif()
sievelab_device_library(sievelab_superellipse)  # OpenMPTarget: its kernels into the executables' GPU images
