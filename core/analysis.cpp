#include "core/analysis.hpp"

#include <algorithm>
#include <cmath>

namespace sievelab {

double slab_solid_fraction(const HostSnapshot& h, double area, double lo_z, double hi_z) {
  constexpr double pi = 3.14159265358979323846;
  double solid = 0;
  for (std::size_t i = 0; i < h.x.size(); ++i) {
    const double z0 = h.x[i][2], r = h.radius[i];
    const double l = std::max(lo_z, z0 - r), u = std::min(hi_z, z0 + r);
    if (u <= l) continue;
    // ∫ π (r² − (z − z0)²) dz from l to u
    solid += pi * (r * r * (u - l) - (std::pow(u - z0, 3) - std::pow(l - z0, 3)) / 3.0);
  }
  return solid / (area * (hi_z - lo_z));
}

double bed_top(const HostSnapshot& h) {
  double top = -1e300;
  for (std::size_t i = 0; i < h.x.size(); ++i) top = std::max(top, h.x[i][2] + h.radius[i]);
  return top;
}

double mean_coordination(const HostSnapshot& h, const std::vector<int>& contacts, double lo_z, double hi_z) {
  long sum = 0, count = 0;
  for (std::size_t i = 0; i < h.x.size(); ++i)
    if (h.x[i][2] >= lo_z && h.x[i][2] <= hi_z) {
      sum += contacts[i];
      ++count;
    }
  return count > 0 ? static_cast<double>(sum) / count : 0.0;
}

}  // namespace sievelab
