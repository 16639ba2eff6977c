#include "core/porosity/spheres.hpp"

namespace sievelab::porosity {

SphereSet with_periodic_images(const SphereSet& set) {
  SphereSet out = set;
  if (!set.has_box) return out;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec3& c = set.centre[i];
    const double r = set.radius[i];
    // Per axis, the shifts (0 and, for a periodic axis the sphere reaches across, +-L) ...
    std::array<std::array<double, 2>, 3> shifts{};
    std::array<int, 3> count{};
    for (int a = 0; a < 3; ++a) {
      shifts[a][0] = 0;
      count[a] = 1;
      if (!set.periodic[a]) continue;
      const double length = set.box.hi[a] - set.box.lo[a];
      if (c[a] - r < set.box.lo[a]) shifts[a][count[a]++] = length;
      else if (c[a] + r > set.box.hi[a]) shifts[a][count[a]++] = -length;
    }
    // ... and every combination but the sphere itself (faces, edges, corners).
    for (int ix = 0; ix < count[0]; ++ix)
      for (int iy = 0; iy < count[1]; ++iy)
        for (int iz = 0; iz < count[2]; ++iz) {
          if (ix == 0 && iy == 0 && iz == 0) continue;
          out.centre.push_back({c[0] + shifts[0][ix], c[1] + shifts[1][iy], c[2] + shifts[2][iz]});
          out.radius.push_back(r);
        }
  }
  return out;
}

}  // namespace sievelab::porosity
