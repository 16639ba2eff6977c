#pragma once
// Spheres to voxelise: centres, radii and the box they live in (with its periodic axes), as read from an
// H5MD file of sievelab or of another tool.
#include <array>
#include <string>
#include <vector>

namespace sievelab::porosity {

using Vec3 = std::array<double, 3>;

struct Box {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  double volume() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
  bool valid() const { return hi[0] > lo[0] && hi[1] > lo[1] && hi[2] > lo[2]; }
};

struct SphereSet {
  std::vector<Vec3> centre;    // m
  std::vector<double> radius;  // m
  Box box;                     // the simulation box (from the file)
  bool has_box = false;        // false: the file had no box group
  std::array<bool, 3> periodic{false, false, false};
  long step = 0;     // of the frame read (0 when the file has none)
  double time = 0;   // s
  std::string group;  // /particles/<group> it came from
  std::size_t size() const { return centre.size(); }
};

// Adds the periodic images of every sphere that reaches across a periodic face of `set.box` (faces, edges
// and corners), so that a voxelisation of the box sees the whole of every sphere that overlaps it.
SphereSet with_periodic_images(const SphereSet& set);

}  // namespace sievelab::porosity
