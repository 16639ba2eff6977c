# Porosity of packed beds (issue 7 section 3): spheres from any H5MD file, voxelised with OpenVDB (Debian
# libopenvdb-dev; its CMake module wants Boost.IOStreams, so the library is found by hand). Host code only.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TBB REQUIRED CONFIG)
find_library(IMATH_LIBRARY NAMES Imath-3_1 Imath)
add_library(sievelab_porosity STATIC
  spheres.cpp
  h5md_spheres.cpp
  voxel_porosity.cpp
  monte_carlo.cpp
  porosity_csv.cpp
)
target_include_directories(sievelab_porosity PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(sievelab_porosity SYSTEM PRIVATE ${OPENVDB_INCLUDE_DIR})
target_link_libraries(sievelab_porosity PRIVATE sievelab_io HDF5::HDF5 ${OPENVDB_LIBRARY} TBB::tbb sievelab_warnings)
if(IMATH_LIBRARY)
  target_link_libraries(sievelab_porosity PRIVATE ${IMATH_LIBRARY})
endif()
