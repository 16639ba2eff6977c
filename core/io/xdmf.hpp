#pragma once
// An XDMF 3 sidecar that lets ParaView (and VisIt) open a series of H5MD snapshot files as one
// time-dependent point cloud: the XML holds only descriptions, the numbers stay in the .h5 files.
#include <string>
#include <vector>

namespace sievelab {

// One snapshot file in the series.
struct XdmfFrame {
  std::string h5_file;  // path of the H5MD file relative to the .xmf
  long n = 0;           // particles in it
  double time = 0;      // s
  bool has_velocity = true, has_omega = true, has_force = true;  // which optional elements the file stores
};

// Writes (atomically) an XDMF 3 file with a temporal collection of Polyvertex grids, one per frame, whose
// Geometry (XYZ) and Attributes (velocity, angular_velocity, force as Vector; radius, id, class_id,
// scene_id as Scalar) point into the H5MD files. Frames with n = 0 are left out. Throws
// std::invalid_argument for a negative n or an empty h5_file, std::runtime_error when writing fails.
void write_xdmf_series(const std::string& xmf_path, const std::vector<XdmfFrame>& frames);

}  // namespace sievelab
