#pragma once
// Packing of superellipses (thesis 7.2.4): random non-overlapping generation in the box, settling under gravity
// with the 2D DEM, then the packing fraction (top and bottom layers discarded) and the mean coordination number
// (particle contacts with a force, cut-off gap zero).
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/superellipse/dem2d.hpp"
#include "core/superellipse/pack_spec.hpp"

namespace sievelab::superellipse {

// Shape of species k in metres: circumscribed diameter spec.diameter (Table 7-3).
Shape physical_shape(const PackSpec& spec, int k);

// Random sequential placement in [0, width] x [0, fill_height] (units of D converted to metres): uniform
// centres and orientations, each particle at least initial_gap * D from the walls' bounding circle limits and
// from every placed particle (exact common-normal gap). Throws when the region cannot hold them.
std::vector<Particle2D> generate_particles(const PackSpec& spec, const std::vector<Shape>& shapes,
                                           const std::vector<int>& counts);

// Packing fraction and coordination number of a settled bed.
struct PackAnalysis {
  double bed_height = 0;  // m: mean over D-wide columns of the highest particle top
  double band_lo = 0, band_hi = 0;  // m: the analysed band
  double packing_fraction = 0;
  double coordination_number = 0;      // mean particle contacts of the particles centred in the band
  double rattler_fraction = 0;         // of those, the fraction with no contact
  int particles_in_band = 0;
};
PackAnalysis analyse_packing(const PackSpec& spec, const std::vector<Shape>& shapes,
                             const std::vector<Particle2D>& particles, const std::vector<int>& contacts);

struct PackResult {
  nlohmann::json summary;
  std::vector<Particle2D> particles;
  std::vector<Shape> shapes;
};

// The whole run. Tables are loaded from or built into `table_dir`; progress lines go to `log` when not null.
PackResult run_packing(const PackSpec& spec, const std::string& table_dir, std::ostream* log);

}  // namespace sievelab::superellipse
