#pragma once
// Segregation of a binary mixture (Brazil-nut runs, thesis chapter 3.3.2). Host code, SI units.
#include <vector>

namespace sievelab {

struct Segregation {
  // S = (⟨h⟩_large − ⟨h⟩_small) / (½(⟨h⟩_large + ⟨h⟩_small)), heights h = z − z0 above the floor z0.
  // S > 0: the large particles are on top (Brazil nut); S < 0: at the bottom (reverse Brazil nut); 0: as
  // mixed. Within [−2, 2] when every height is >= 0.
  double index = 0;
  // The bounded alternative, in [−1, 1]: the fraction of the large particles lying in the top half of the
  // mixture minus the fraction lying in the bottom half. The halves are by count: of all N particles
  // sorted by height, the ⌊N/2⌋ highest form the top half and the ⌊N/2⌋ lowest the bottom half (for odd
  // N the middle particle is in neither). Particles of equal height that straddle a boundary share it: each
  // counts in a half with the fraction of their group's ranks that fall there, so ties favour no class.
  // +1 when all large particles are in the top half (possible when they are at most half the mixture),
  // −1 when all are in the bottom half, about 0 when mixed. Independent of z0.
  double top_bottom = 0;
  double large_top_fraction = 0, large_bottom_fraction = 0;  // the two fractions of top_bottom
  double mean_height_large = 0, mean_height_small = 0;       // ⟨z − z0⟩, m
  int n_large = 0, n_small = 0;
};

// z_large, z_small: the centre heights (m) of the particles of the large and small classes. Throws
// InputError when a class is empty, a height is not finite, z0 is not finite, or ⟨h⟩_large + ⟨h⟩_small
// is not > 0 (the mixture must lie above the floor on average for S to be defined).
Segregation segregation(const std::vector<double>& z_large, const std::vector<double>& z_small, double z0);

// segregation(...).index and segregation(...).top_bottom.
double segregation_index(const std::vector<double>& z_large, const std::vector<double>& z_small, double z0);
double segregation_top_bottom(const std::vector<double>& z_large, const std::vector<double>& z_small);

}  // namespace sievelab
