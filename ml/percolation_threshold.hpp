#pragma once
// Percolation threshold from a Vp surrogate (chapter 3.4.4): for given A and f, the size ratio d/D at which
// the predicted percolation velocity first falls to 0.01 (Figure 3-17), found on a fine scan of d/D and refined
// by bisection. Vp(A, f, d/D) is any callable (the GPR surrogate in practice).
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace sievelab::ml {

using PercolationVelocity = std::function<double(double amplitude, double frequency, double size_ratio)>;

struct ThresholdOptions {
  double level = 0.01;                 // Vp at the threshold (chapter 3.4.4)
  double ratio_min = 0.0, ratio_max = 1.0;
  int scan_points = 201;
};

// NaN when Vp never falls to `level` within [ratio_min, ratio_max].
double percolation_threshold(const PercolationVelocity& vp, double amplitude, double frequency, const ThresholdOptions& o = {});

// The threshold over the (A, f) matrix; rows = amplitudes, cols = frequencies.
Eigen::MatrixXd threshold_matrix(const PercolationVelocity& vp, const std::vector<double>& amplitudes,
                                 const std::vector<double>& frequencies, const ThresholdOptions& o = {});

// The (A, f) matrix of Figure 3-17 (A in units of D, f in Hz).
std::vector<double> figure_3_17_amplitudes();
std::vector<double> figure_3_17_frequencies();

// CSV with columns A, f, threshold (one row per grid point), atomic.
void write_threshold_csv(const std::string& path, const std::vector<double>& amplitudes, const std::vector<double>& frequencies,
                         const Eigen::MatrixXd& thresholds);
// A gnuplot script that draws the contour chart (pngcairo) from that CSV; returns gnuplot's exit status
// when `run` is true (0 = the PNG was written), or 0 after writing the script only.
int write_threshold_contour_script(const std::string& script_path, const std::string& csv_path, const std::string& png_path,
                                   bool run);
}  // namespace sievelab::ml
