#pragma once
// Latin-hypercube samples: n points in d dimensions such that, along every dimension, each of the n equal
// strata of [0, 1) holds exactly one point (McKay, Beckman and Conover 1979); a point lies uniformly at
// random inside its stratum. Deterministic for a seed, on every platform: std::mt19937_64 is specified
// bit for bit by the standard, but the standard distributions and std::shuffle are not, so the
// conversions to [0, 1) and to a bounded integer are written here.
#include <cstdint>
#include <vector>

namespace sievelab::sweep {

// samples[i][k]: the unit coordinate in [0, 1) of point i along dimension k.
std::vector<std::vector<double>> latin_hypercube(int n, int d, std::uint64_t seed);

// A unit coordinate mapped onto [lo, hi], linearly or (log_scale, lo > 0) uniformly in log(value).
double scale_unit(double u, double lo, double hi, bool log_scale);

}  // namespace sievelab::sweep
