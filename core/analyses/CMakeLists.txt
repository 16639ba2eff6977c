# Analyses of recorded observer data (percolation velocity, radial dispersion, segregation): host only.
add_library(sievelab_analyses STATIC
  percolation.cpp
  segregation.cpp
  screen.cpp
)
target_include_directories(sievelab_analyses PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_analyses PRIVATE sievelab_warnings)
