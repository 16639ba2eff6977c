# Stand-alone smoke test for a Kokkos install (not part of the main build):
#   cmake -S tests/smoke -B build-smoke-cuda -DKokkos_ROOT=.deps/kokkos-cuda \
#         -DCMAKE_CXX_COMPILER=.deps/kokkos-3.4.01-src/bin/nvcc_wrapper
#   cmake --build build-smoke-cuda && build-smoke-cuda/kokkos_smoke
cmake_minimum_required(VERSION 3.16)
project(sievelab_kokkos_smoke LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Kokkos REQUIRED)

add_executable(kokkos_smoke kokkos_smoke.cpp)
target_compile_options(kokkos_smoke PRIVATE -Wall -Wextra)
target_link_libraries(kokkos_smoke PRIVATE Kokkos::kokkos)
