#pragma once
// An independent estimate of the solid fraction of a box: uniform random points, each tested against the
// spheres directly (a cell grid finds the candidates), no voxels. Used to validate the voxelisation.
#include <cstdint>

#include "core/porosity/spheres.hpp"

namespace sievelab::porosity {

struct MonteCarloEstimate {
  double solid_fraction = 0;
  double standard_error = 0;  // sqrt(p (1 - p) / n), the binomial standard error
  std::uint64_t points = 0;
};

// Periodic images across the set's periodic faces are included, like compute_porosity does.
MonteCarloEstimate monte_carlo_solid_fraction(const SphereSet& spheres, const Box& region, std::uint64_t points,
                                              std::uint64_t seed = 1);

}  // namespace sievelab::porosity
