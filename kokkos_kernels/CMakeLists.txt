# Every loop over particles or contacts: portable, header-only Kokkos code (no files, no TOML, no CUDA calls).
add_library(sievelab_kernels INTERFACE)
target_include_directories(sievelab_kernels INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_kernels INTERFACE Kokkos::kokkos)
# The kernels never read errno: let sqrt() compile to the bare instruction.
target_compile_options(sievelab_kernels INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)
