#include "ml/percolation_threshold.hpp"

#include <cmath>
#include <limits>

#include "ml/grid_chart.hpp"

namespace sievelab::ml {

double percolation_threshold(const PercolationVelocity& vp, double amplitude, double frequency, const ThresholdOptions& o) {
  const double h = (o.ratio_max - o.ratio_min) / (o.scan_points - 1);
  double lo = o.ratio_min;
  double vlo = vp(amplitude, frequency, lo);
  if (vlo <= o.level) return lo;
  for (int k = 1; k < o.scan_points; ++k) {
    double hi = o.ratio_min + k * h;
    const double vhi = vp(amplitude, frequency, hi);
    if (vhi <= o.level) {
      for (int it = 0; it < 60; ++it) {  // bisection on the bracket [lo, hi]
        const double mid = 0.5 * (lo + hi);
        (vp(amplitude, frequency, mid) > o.level ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = hi;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Eigen::MatrixXd threshold_matrix(const PercolationVelocity& vp, const std::vector<double>& amplitudes,
                                 const std::vector<double>& frequencies, const ThresholdOptions& o) {
  Eigen::MatrixXd t(static_cast<Eigen::Index>(amplitudes.size()), static_cast<Eigen::Index>(frequencies.size()));
  for (std::size_t i = 0; i < amplitudes.size(); ++i)
    for (std::size_t j = 0; j < frequencies.size(); ++j)
      t(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = percolation_threshold(vp, amplitudes[i], frequencies[j], o);
  return t;
}

std::vector<double> figure_3_17_amplitudes() { return {0.02, 0.04, 0.05, 0.07, 0.08, 0.09, 0.10, 0.13, 0.15}; }
std::vector<double> figure_3_17_frequencies() { return {1, 3, 5, 7, 8, 9, 12, 14, 15}; }

GridAxes threshold_axes() {
  GridAxes a;
  a.row_header = "A [D]";
  a.value_header = "threshold_size_ratio";
  a.title = "Percolation threshold d/D (V_p = 0.01)";
  a.y_label = "A (D)";
  return a;
}

void write_threshold_csv(const std::string& path, const std::vector<double>& amplitudes, const std::vector<double>& frequencies,
                         const Eigen::MatrixXd& thresholds) {
  write_grid_csv(path, threshold_axes(), amplitudes, frequencies, thresholds);
}

int write_threshold_contour_script(const std::string& script_path, const std::string& csv_path, const std::string& png_path,
                                   bool run) {
  return write_contour_script(script_path, csv_path, png_path, threshold_axes(), run);
}
}  // namespace sievelab::ml
