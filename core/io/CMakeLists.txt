# Files: atomic writes, HDF5 snapshots in the H5MD layout and their XDMF sidecar. Host code only, no Kokkos.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(sievelab_io STATIC
  atomic_write.cpp
  archive.cpp
  h5md.cpp
  hdf5_util.cpp
  xdmf.cpp
)
target_include_directories(sievelab_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_io PRIVATE HDF5::HDF5 sievelab_warnings)
