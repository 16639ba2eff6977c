# Scenes, state, time loop, observers, analyses, I/O (knows Kokkos, never CUDA).
add_library(sievelab_core STATIC
  materials.cpp
  system.cpp
  simulation.cpp
  simulation_checkpoint.cpp
  simulation_partial_rebuild.cpp
  simulation_step.cpp
  analysis.cpp
  scenes/settle.cpp
  run/scene_build.cpp
  run/feeder.cpp
  run/percolation_tracker.cpp
  run/screen_tracker.cpp
  run/run_directory.cpp
  run/scene_run.cpp
  run/batch_world.cpp
)
target_include_directories(sievelab_core PUBLIC ${PROJECT_SOURCE_DIR})
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(analyses)
target_link_libraries(sievelab_core PUBLIC sievelab_kernels sievelab_io sievelab_scene sievelab_analyses PRIVATE sievelab_warnings)
sievelab_device_library(sievelab_core)  # OpenMPTarget: its kernels into the executables' GPU images
# CPU builds that run where they are built may use the whole instruction set (AVX2, FMA) in the DEM
# kernels, which are instantiated here. PRIVATE on purpose: Eigen's types change layout with -march
# (AVX-512 alignment), so ml/ and everything linking it must keep the default flags. The integrator
# (simulation_step.cpp) is compiled without contraction into FMA: contraction depends on the shape of the
# code around an expression (the kick-drift kernel with the previous step's closing kick fused in would
# round differently from the two kernels apart), and the Serial bit-for-bit guarantees (restarts, batched
# scenes) must hold in a native build as in the default one.
if(SIEVELAB_NATIVE)
  target_compile_options(sievelab_core PRIVATE -march=native)
  set_source_files_properties(simulation_step.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
# The force kernels (instantiated in simulation.cpp): the chunked pair kernel's vector loop
# (kokkos_kernels/pair_forces_chunked.hpp) is vectorised only if the compiler may evaluate both sides of a
# select: -fno-trapping-math (no floating-point traps are enabled anywhere; the values are the same). And no
# contraction into FMA either, so that the vector loop and the row kernel round alike and give the same
# forces bit for bit (with contraction the two differ in the last bits; the chunked kernel without FMA was
# still 1.5x the row kernel with it: settled 10k bed, Serial, 2026-12-21).
# The kick-drift (simulation_step.cpp) likewise, and its loop is an `omp simd` one (integrate.hpp).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE simulation.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-trapping-math -ffp-contract=off)
  set_property(SOURCE simulation_step.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-trapping-math -fopenmp-simd)
endif()

if(SIEVELAB_ENABLE_SUPERELLIPSE)
  add_subdirectory(superellipse)
endif()

# Sweeps (issue 8): host code, no Kokkos; the `sievelab sweep` command runs `sievelab run` children.
add_subdirectory(sweep)
