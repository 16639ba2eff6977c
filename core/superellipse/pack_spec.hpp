#pragma once
// The input of a 2D superellipse packing (thesis 7.2.4, Table 7-3): plain data, no Kokkos, so that the TOML reader
// (pack_scene.cpp) and the simulation driver (packing.cpp) share it. Lengths of the box are in units of D, the
// circumscribed diameter (Table 7-3); defaults are the thesis's values.
#include <cstdint>
#include <string>
#include <vector>

namespace sievelab::superellipse {

struct PackSpecies {
  double eta = 2.0;
  double alpha = 1.0;
  double fraction = 1.0;  // number fraction of the particles
};

struct PackSpec {
  std::string name = "pack";
  std::vector<PackSpecies> species{PackSpecies{}};  // 1 or 2 shapes (binary mixture: three tables)
  std::string model = "table";                      // "table" or "exact"
  double lambda = 0.02;                             // Eq. 7.13 truncation of the tables
  bool vector_table_contacts = true;                // Dem2DSetup's (not a scene key: for benchmarks)
  // Outside the table's validated range (validated_range.hpp) use the table anyway, with a warning, instead of
  // the exact solver: for studies of the table itself (Figure 7-10a at lambda > 0.02), never for results.
  bool table_beyond_validated_range = false;
  std::string table_cache;                          // directory of cached tables (empty: <out>/tables)
  std::uint64_t seed = 1;

  // Box and particle count (units of D).
  double width = 30.0;          // thesis: 30 D
  double fill_height = 150.0;   // generation region height (thesis: 150 D)
  double target_height = 45.0;  // particle count chosen to settle to about this height (thesis: about 45 D)
  double packing_estimate = 0.8;  // the packing fraction assumed for that count

  // Particles and material (Table 7-3).
  double diameter = 5e-3;      // m, circumscribed circle
  double density = 2500.0;     // kg/m^3
  double thickness = 1.0;      // units of D: a 2D particle is a prism of this thickness (mass = rho A t)
  double youngs_modulus = 1e7;
  double poisson_ratio = 0.29;
  double gamma_n = 0.3;
  double gamma_t = 0.3;
  double mu = 0.3;
  double mu_r = 0.005;

  // Run.
  double dt = 1e-5;              // s
  double gravity = 9.81;         // m/s^2
  double min_time = 0.2;         // s before the settling test is applied
  double max_time = 3.0;         // s: stop there even if not settled (summary says so)
  double settle_speed = 0.005;   // m/s: settled when every particle is slower than this
  double check_interval = 0.01;  // s between settling tests
  double initial_gap = 0.02;     // units of D: smallest gap between particles when generated

  // Analysis.
  double discard = 3.0;  // units of D: top and bottom layers left out of packing fraction and coordination
  double pixel = 0.01;   // units of D: raster step of the packing fraction
};

// Checks ranges; throws std::invalid_argument naming the key.
void validate_pack_spec(const PackSpec& s);

}  // namespace sievelab::superellipse
