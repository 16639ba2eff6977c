cmake_minimum_required(VERSION 3.16)
project(sievelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

set(SIEVELAB_BACKEND "serial" CACHE STRING "Kokkos backend this build was made for (serial, openmp, cuda, openmptarget)")
# GPU builds (cuda; openmptarget, OpenMP offload through clang 14, docs/openmp-offload.md) make binaries that
# travel to the GPU machine, which has none of Debian's libraries and programs.
set(SIEVELAB_GPU_BUILD OFF)
if(SIEVELAB_BACKEND STREQUAL "cuda" OR SIEVELAB_BACKEND STREQUAL "openmptarget")
  set(SIEVELAB_GPU_BUILD ON)
endif()
option(SIEVELAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SIEVELAB_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SIEVELAB_ENABLE_ML "Build ml/ (Eigen, LIBSVM, LBFGSpp)" ON)
option(SIEVELAB_ENABLE_SUPERELLIPSE "Build the superellipse tables (FFTW)" ON)
# Pictures and porosity (issue 7) need Debian libraries that setup.sh installs: on by default where they are
# found, except in GPU builds (CUDA, OpenMPTarget), whose binaries travel to a machine without them (pass =OFF
# to switch off).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
find_package(PNG QUIET)
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_library(OPENVDB_LIBRARY openvdb)
set(SIEVELAB_OSMESA_DEFAULT OFF)
set(SIEVELAB_OPENVDB_DEFAULT OFF)
if(NOT SIEVELAB_GPU_BUILD)
  if(OSMESA_FOUND AND PNG_FOUND)
    set(SIEVELAB_OSMESA_DEFAULT ON)
  endif()
  if(OPENVDB_INCLUDE_DIR AND OPENVDB_LIBRARY)
    set(SIEVELAB_OPENVDB_DEFAULT ON)
  endif()
endif()
option(SIEVELAB_ENABLE_OPENVDB "Build porosity voxelisation with OpenVDB" ${SIEVELAB_OPENVDB_DEFAULT})
option(SIEVELAB_ENABLE_OSMESA "Build offscreen rendering with OSMesa (and libpng)" ${SIEVELAB_OSMESA_DEFAULT})
# MPI sweeps (`mpirun -np N sievelab sweep ...`, issue 8): on where an MPI C++ library is found (Debian's
# OpenMPI), except in GPU builds, whose binaries travel to a machine without it. Without MPI the sweep
# runs its cases on one machine.
find_package(MPI QUIET COMPONENTS CXX)
set(SIEVELAB_MPI_DEFAULT OFF)
if(MPI_CXX_FOUND AND NOT SIEVELAB_GPU_BUILD)
  set(SIEVELAB_MPI_DEFAULT ON)
endif()
option(SIEVELAB_ENABLE_MPI "Build MPI sweeps" ${SIEVELAB_MPI_DEFAULT})
if(SIEVELAB_ENABLE_MPI AND NOT MPI_CXX_FOUND)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
option(SIEVELAB_WERROR "Treat warnings in project code as errors" OFF)
option(SIEVELAB_NATIVE "Compile for this machine's CPU (-march=native); never for binaries that travel" OFF)

find_package(Kokkos REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for project code only (never for Kokkos or other libraries' headers).
add_library(sievelab_warnings INTERFACE)
target_compile_options(sievelab_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SIEVELAB_WERROR}>:-Werror>)

# OpenMPTarget (clang 14's offload driver) links the device code (the kernels) of a static library into an
# executable's GPU image only where the library is named as -L<dir> -l<name>. Named by its path, as CMake does,
# only its host code is linked: the image then lacks the kernels that this host code launches, and libomptarget
# cannot load it (cuModuleGetFunction fails for the missing entries). For each static library with Kokkos
# kernels; the path stays on the link line for the host, the -l adds nothing more there.
function(sievelab_device_library tgt)
  if(SIEVELAB_BACKEND STREQUAL "openmptarget")
    target_link_options(${tgt} INTERFACE "-L$<TARGET_FILE_DIR:${tgt}>" "-l$<TARGET_FILE_BASE_NAME:${tgt}>")
  endif()
endfunction()

add_subdirectory(kokkos_kernels)
add_subdirectory(core)
if(SIEVELAB_ENABLE_ML)
  add_subdirectory(ml)
endif()
add_subdirectory(plot)
if(SIEVELAB_ENABLE_OSMESA)
  add_subdirectory(render)
endif()
if(SIEVELAB_ENABLE_OPENVDB)
  add_subdirectory(core/porosity)
endif()
add_subdirectory(cli)

if(SIEVELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIEVELAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
