#include "core/porosity/porosity_csv.hpp"

#include <sstream>

namespace sievelab::porosity {

std::string porosity_csv(const PorosityResult& r, const std::string& source) {
  std::ostringstream o;
  o.precision(9);
  const char* axes = "xyz";
  o << "# porosity of " << source << "\n";
  o << "# box_m = " << r.region.lo[0] << "," << r.region.lo[1] << "," << r.region.lo[2] << "," << r.region.hi[0] << ","
    << r.region.hi[1] << "," << r.region.hi[2] << "\n";
  o << "# voxel_m = " << r.voxel << ", smallest radius in voxels = " << r.min_radius_voxels << "\n";
  o << "# spheres = " << r.spheres << ", periodic images = " << r.periodic_images << "\n";
  o << "# solid_fraction = " << r.solid_fraction << ", porosity = " << r.porosity << "\n";
  if (r.levelset_volume_solid_fraction >= 0)
    o << "# openvdb_levelset_volume_solid_fraction = " << r.levelset_volume_solid_fraction << "\n";
  for (const std::string& w : r.warnings) o << "# warning: " << w << "\n";
  if (r.profile_axis < 0) {
    o << "region_volume_m3,solid_volume_m3,solid_fraction,porosity\n";
    o << r.region_volume << "," << r.solid_volume << "," << r.solid_fraction << "," << r.porosity << "\n";
    return o.str();
  }
  const char a = axes[r.profile_axis];
  o << a << "_lo_m," << a << "_hi_m," << a << "_mid_m,region_volume_m3,solid_volume_m3,solid_fraction,porosity\n";
  for (const Slice& s : r.slices)
    o << s.lo << "," << s.hi << "," << 0.5 * (s.lo + s.hi) << "," << s.region_volume << "," << s.solid_volume << ","
      << s.solid_fraction() << "," << 1 - s.solid_fraction() << "\n";
  return o.str();
}

}  // namespace sievelab::porosity
