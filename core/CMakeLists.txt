# Scenes, state, time loop, observers, analyses, I/O (knows Kokkos, never CUDA).
add_library(sievelab_core STATIC
  materials.cpp
  system.cpp
  simulation.cpp
  analysis.cpp
  scenes/settle.cpp
  io/atomic_write.cpp
)
target_include_directories(sievelab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_core PUBLIC sievelab_kernels PRIVATE sievelab_warnings)

if(SIEVELAB_ENABLE_SUPERELLIPSE)
  add_subdirectory(superellipse)
endif()
