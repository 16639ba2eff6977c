#pragma once
// Seeded synthetic data sets for the learner tests: known functions plus Gaussian noise.
#include <Eigen/Dense>
#include <functional>
#include <random>

namespace sievelab::ml::testing {

struct Data {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
};

inline Data sample(int n, int d, double lo, double hi, double noise_sd, std::uint64_t seed,
                   const std::function<double(const Eigen::RowVectorXd&)>& f) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::normal_distribution<double> e(0.0, noise_sd);
  Data out{Eigen::MatrixXd(n, d), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) out.X(i, j) = u(rng);
    out.y(i) = f(out.X.row(i)) + (noise_sd > 0 ? e(rng) : 0.0);
  }
  return out;
}
}  // namespace sievelab::ml::testing
