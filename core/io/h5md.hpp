#pragma once
// Particle snapshots as HDF5 files in the H5MD 1.1 layout (https://www.nongnu.org/h5md/), one frame per
// file. What is stored where:
//   /h5md                      version = {1, 1}; author (name), creator (name, version), modules/units
//   /parameters                scene (string attribute)
//   /particles/all/box         dimension = 3, boundary = "periodic"/"none" per axis, box_lo and box_hi
//                              (sievelab attributes: the exact corners), element edges = hi - lo
//   /particles/all/<element>   position, velocity, angular_velocity, force (value (1,N,3)), radius (1,N),
//                              id, class_id, scene_id (int32 (1,N)); each a group of step (int64 (1,)),
//                              time (float64 (1,), unit "s") and value (with its "unit" attribute)
// All strings are fixed-length and NUL-terminated (units ASCII, as the H5MD units module asks; others UTF-8).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sievelab {

// One snapshot of the particles. velocity, omega and force may be empty, meaning "not stored".
struct ParticleFrame {
  long step = 0;
  double time = 0;                                     // s
  std::array<double, 3> box_lo{0, 0, 0}, box_hi{0, 0, 0};  // m
  std::array<bool, 3> periodic{false, false, false};
  std::vector<std::array<double, 3>> position, velocity, omega, force;  // m, m/s, 1/s, N
  std::vector<double> radius;                                           // m
  std::vector<int> id, class_id, scene_id;
  std::size_t size() const { return position.size(); }
};

// Who and what wrote the file (/h5md/author, /h5md/creator) and the scene it came from (/parameters).
struct H5mdMeta {
  std::string author = "sievelab user";
  std::string creator = "sievelab";
  std::string creator_version;
  std::string scene;
};

// Writes one frame as a complete H5MD file, atomically: to a temporary name in the same directory, then
// rename(2). Throws std::invalid_argument when a per-particle vector's length differs from position's
// (velocity, omega and force may also be empty) and std::runtime_error naming the path when writing fails;
// a failed write leaves no temporary file and whatever was at `path` before.
void write_h5md_frame(const std::string& path, const ParticleFrame& frame, const H5mdMeta& meta);

// Reads a file written by write_h5md_frame. Throws InputError naming the path and what is wrong when the
// file cannot be read or is not a sievelab H5MD file.
ParticleFrame read_h5md_frame(const std::string& path);

}  // namespace sievelab
