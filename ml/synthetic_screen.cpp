#include "ml/synthetic_screen.hpp"

#include <cmath>
#include <random>

namespace sievelab::ml {

double SyntheticScreen::passage_probability(double d, double inclination_deg) const {
  if (d >= aperture) return 0.0;
  const double c = std::cos(inclination_deg * M_PI / 180.0);
  const double p = ((aperture + wire) * c - wire - d) * (aperture - d) / ((aperture + wire) * (aperture + wire) * c);
  return std::clamp(p, 0.0, 1.0);
}

double SyntheticScreen::attempts(const SegmentConditions& c) const {
  return attempts_ref * (c.amplitude * c.frequency) / (amplitude_ref * frequency_ref);
}

double SyntheticScreen::retained_fraction(double d, const SegmentConditions& c) const {
  return std::pow(1.0 - passage_probability(d, c.inclination), attempts(c));  // Eq. 2.13
}

PassingFunction SyntheticScreen::passing_function() const {
  const SyntheticScreen s = *this;
  return [s](const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c) {
    Eigen::VectorXd p(sizes.size());
    for (Eigen::Index i = 0; i < sizes.size(); ++i) p(i) = input(i) * (1.0 - s.retained_fraction(sizes(i), c));
    return p;
  };
}

Eigen::VectorXd SyntheticScreen::exact_partition(const Eigen::VectorXd& sizes, const std::vector<SegmentConditions>& segments) const {
  Eigen::VectorXd e = Eigen::VectorXd::Ones(sizes.size());
  for (const auto& c : segments)
    for (Eigen::Index i = 0; i < sizes.size(); ++i) e(i) *= retained_fraction(sizes(i), c);
  return e;
}

Table SyntheticScreen::segment_table(const Eigen::VectorXd& sizes, int rows, std::uint64_t seed, double a_min, double a_max,
                                     double f_min, double f_max, double theta_min, double theta_max, double input_min,
                                     double input_max) const {
  const auto K = static_cast<int>(sizes.size());
  Table t;
  t.source = "synthetic screen";
  t.names = passing_feature_names(K);
  for (int i = 1; i <= K; ++i) t.names.push_back("P" + std::to_string(i));
  for (int i = 1; i <= K; ++i) t.names.push_back("p" + std::to_string(i));
  t.units.assign(t.names.size(), "");
  for (int i = 0; i < K; ++i) t.units[static_cast<std::size_t>(i)] = "mm", t.units[static_cast<std::size_t>(K + i)] = "1/s";
  t.units[static_cast<std::size_t>(2 * K)] = "mm";
  t.units[static_cast<std::size_t>(2 * K + 1)] = "Hz";
  t.units[static_cast<std::size_t>(2 * K + 2)] = "deg";
  t.values.resize(rows, static_cast<Eigen::Index>(t.names.size()));
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto fp = passing_function();
  for (int r = 0; r < rows; ++r) {
    SegmentConditions c{uniform(a_min, a_max), uniform(f_min, f_max), uniform(theta_min, theta_max)};
    Eigen::VectorXd input(K);
    for (int i = 0; i < K; ++i) input(i) = uniform(input_min, input_max);
    const Eigen::VectorXd p = fp(sizes, input, c);
    t.values.row(r).head(2 * K + 3) = passing_feature_row(sizes, input, c);
    t.values.row(r).segment(2 * K + 3, K) = p.transpose();
    t.values.row(r).segment(3 * K + 3, K) = p.cwiseQuotient(input).transpose();
  }
  return t;
}
}  // namespace sievelab::ml
