#pragma once
// Bulk measures of a packed bed from a host snapshot.
#include <vector>

#include "core/simulation.hpp"

namespace sievelab {

// Solid fraction of the slab lo_z ≤ z ≤ hi_z of a box with the given horizontal area: the exact volume of
// every sphere inside the slab (sphere–slab intersection), over the slab volume.
double slab_solid_fraction(const HostSnapshot& h, double area, double lo_z, double hi_z);

// Top of the bed: the highest sphere surface (max z + r).
double bed_top(const HostSnapshot& h);

// Mean number of particle–particle contacts of the particles whose centres lie in [lo_z, hi_z].
double mean_coordination(const HostSnapshot& h, const std::vector<int>& contacts, double lo_z, double hi_z);

}  // namespace sievelab
