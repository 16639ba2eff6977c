#pragma once
// Seeded, reproducible data splits: hold-out (the thesis uses 70 % training / 30 % testing) and k-fold.
#include <cstdint>
#include <vector>

namespace sievelab::ml {

struct Split {
  std::vector<int> train;
  std::vector<int> test;
};

// Fisher-Yates shuffle of 0..n-1 driven by std::mt19937_64 (whose output sequence the C++ standard fixes),
// so a seed gives the same split on every platform.
std::vector<int> seeded_permutation(int n, std::uint64_t seed);

// round(test_fraction * n) rows go to the test set. Throws when either part would have fewer than
// `min_rows` rows ("too few rows for the split").
Split holdout_split(int n, double test_fraction, std::uint64_t seed, int min_rows = 2);

// k folds of (almost) equal size; fold i's test set is the i-th slice of the seeded permutation.
std::vector<Split> kfold_splits(int n, int k, std::uint64_t seed);

}  // namespace sievelab::ml
