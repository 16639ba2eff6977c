# Superellipse contact (thesis chapter 7): geometry integrals, overlap database, Fourier tables (FFTW3), table files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)

add_library(sievelab_superellipse
  geometry.cpp
  overlap_database.cpp
  fourier_series.cpp
  fourier_table.cpp
  table_file.cpp
  validated_range.cpp
)
target_include_directories(sievelab_superellipse PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_superellipse
  PUBLIC sievelab_kernels nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::FFTW3 sievelab_io sievelab_warnings)
