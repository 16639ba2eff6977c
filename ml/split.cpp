#include "ml/split.hpp"

#include <cmath>
#include <random>
#include <string>

#include "ml/error.hpp"

namespace sievelab::ml {

std::vector<int> seeded_permutation(int n, std::uint64_t seed) {
  std::vector<int> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = i;
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]);
  }
  return p;
}

Split holdout_split(int n, double test_fraction, std::uint64_t seed, int min_rows) {
  if (!(test_fraction > 0.0 && test_fraction < 1.0))
    throw MlError("test fraction must lie in (0, 1), got " + std::to_string(test_fraction));
  const int n_test = static_cast<int>(std::lround(test_fraction * n));
  if (n_test < min_rows || n - n_test < min_rows)
    throw MlError("too few rows for the split: " + std::to_string(n) + " rows give " + std::to_string(n - n_test) +
                  " training and " + std::to_string(n_test) + " test rows, need at least " +
                  std::to_string(min_rows) + " in each");
  const auto p = seeded_permutation(n, seed);
  Split s;
  s.test.assign(p.begin(), p.begin() + n_test);
  s.train.assign(p.begin() + n_test, p.end());
  return s;
}

std::vector<Split> kfold_splits(int n, int k, std::uint64_t seed) {
  if (k < 2 || k > n)
    throw MlError("k-fold needs 2 <= k <= rows, got k = " + std::to_string(k) + " for " + std::to_string(n) + " rows");
  const auto p = seeded_permutation(n, seed);
  std::vector<Split> folds(static_cast<std::size_t>(k));
  for (int f = 0; f < k; ++f) {
    const int begin = static_cast<int>(static_cast<long>(f) * n / k);
    const int end = static_cast<int>(static_cast<long>(f + 1) * n / k);
    for (int i = 0; i < n; ++i)
      (i >= begin && i < end ? folds[static_cast<std::size_t>(f)].test : folds[static_cast<std::size_t>(f)].train)
          .push_back(p[static_cast<std::size_t>(i)]);
  }
  return folds;
}
}  // namespace sievelab::ml
