include(GoogleTest)
find_package(GTest REQUIRED)

# DEM tests: written once against the default execution space, run on whichever backend Kokkos was built
# for (Cabana's one-test-for-all-backends idea); kokkos_test_main.cpp initialises Kokkos.
add_executable(sievelab_dem_tests
  kokkos_test_main.cpp
  dem/test_contact_law.cpp
  dem/test_hertz_impact.cpp
  dem/test_restitution.cpp
  dem/test_friction.cpp
  dem/test_rolling.cpp
  dem/test_energy.cpp
  dem/test_neighbor_list.cpp
  dem/test_pair_blocks.cpp
  dem/test_pair_kernels.cpp
  dem/test_kick_drift.cpp
  dem/test_reductions_as_for.cpp
  dem/test_vibrating_wall.cpp
  dem/test_settled_bed.cpp
  dem/test_input_validation.cpp
  dem/test_checkpoint.cpp
  dem/test_deck.cpp
  dem/test_batched_scenes.cpp
  dem/test_wall_rows.cpp
)
target_include_directories(sievelab_dem_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_dem_tests PRIVATE sievelab_core GTest::gtest sievelab_warnings)
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_fp64
                     PROPERTIES LABELS dem)
# The same suite with the FP32 pair-force arithmetic (SimOptions::precision = Mixed, tests/dem/helpers.hpp):
# mixed precision is offered only where every physics bound still holds.
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_mixed
                     TEST_PREFIX mixed. PROPERTIES LABELS "dem;mixed" ENVIRONMENT SIEVELAB_TEST_PRECISION=mixed)
# The many-particle tests once more with the pair forces in blocks of rows (SimOptions::pair_blocks = 1), the
# path OpenMP takes where regions do not fit; not the bit-for-bit batch test (a scene's blocks fall differently in a batch).
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_blocks
                     TEST_PREFIX blocks.
                     TEST_FILTER "Energy.*:SettledBed.*:Checkpoint.*:DynamicParticles.*:PairBlocks.*:PairKernels.*:BatchedScenes.*-BatchedScenes.SceneInABatchRunsBitForBitAsAlone"
                     PROPERTIES LABELS "dem;blocks" ENVIRONMENT SIEVELAB_TEST_PAIR_BLOCKS=1)
# And in two regions of rows (SimOptions::pair_regions = 2, the path OpenMP takes by default where the list
# allows it; on Serial the two run one after the other).
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_regions
                     TEST_PREFIX regions.
                     TEST_FILTER "Energy.*:SettledBed.*:Checkpoint.*:DynamicParticles.*:PairKernels.*:BatchedScenes.*-BatchedScenes.SceneInABatchRunsBitForBitAsAlone"
                     PROPERTIES LABELS "dem;regions" ENVIRONMENT SIEVELAB_TEST_PAIR_BLOCKS=regions)
# The physics and many-particle tests once more with the step's kernels launched as meant for GPUs
# (SimOptions::reductions_as_for = 1: parallel_for with threshold atomics instead of parallel_reduce), on
# whichever backend this is.
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_as_for
                     TEST_PREFIX as_for.
                     TEST_FILTER "Energy.*:SettledBed.*:Checkpoint.*:DynamicParticles.*:PairKernels.*:BatchedScenes.*:InputValidation.*:HertzImpact.*:Restitution.*:Friction.*:Rolling.*:VibratingWall.*:WallRows.*"
                     PROPERTIES LABELS "dem;as_for" ENVIRONMENT SIEVELAB_TEST_REDUCTIONS_AS_FOR=1)
# The list, history and many-particle tests once more with the other layout of the neighbour list than the
# backend's default (padded on the host, compressed on GPUs; SimOptions::compressed_list).
if(SIEVELAB_GPU_BUILD)
  set(SIEVELAB_OTHER_LIST_LAYOUT compressed)
else()
  set(SIEVELAB_OTHER_LIST_LAYOUT padded)
endif()
gtest_discover_tests(sievelab_dem_tests DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST TEST_LIST dem_layout
                     TEST_PREFIX ${SIEVELAB_OTHER_LIST_LAYOUT}.
                     TEST_FILTER "NeighborList.*:Friction.*:Energy.*:SettledBed.*:Checkpoint.*:DynamicParticles.*:PairBlocks.*:PairKernels.*:BatchedScenes.*:WallRows.*"
                     PROPERTIES LABELS "dem;layout" ENVIRONMENT SIEVELAB_TEST_LIST_LAYOUT=${SIEVELAB_OTHER_LIST_LAYOUT})

configure_file(common/source_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tests/common/source_paths.hpp @ONLY)
set(SIEVELAB_TEST_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_subdirectory(scene)
add_subdirectory(run)
add_subdirectory(io)
add_subdirectory(analyses)
if(TARGET sievelab_ml)
  add_subdirectory(ml)
endif()
if(TARGET sievelab_superellipse)
  add_subdirectory(superellipse)
endif()
if(TARGET sievelab_porosity)  # SIEVELAB_ENABLE_OPENVDB
  add_subdirectory(porosity)
endif()
if(TARGET sievelab_render)  # SIEVELAB_ENABLE_OSMESA
  add_subdirectory(render)
endif()
add_subdirectory(plot)
add_subdirectory(sweep)
