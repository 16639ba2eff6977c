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
# CPU builds that run where they are built may use the whole instruction set (FMA) in the DEM kernels,
# which are instantiated here. PRIVATE on purpose: Eigen's types change layout with -march (AVX-512
# alignment), so ml/ and everything linking it must keep the default flags.
if(SIEVELAB_NATIVE)
  target_compile_options(sievelab_core PRIVATE -march=native)
endif()

if(SIEVELAB_ENABLE_SUPERELLIPSE)
  add_subdirectory(superellipse)
endif()
