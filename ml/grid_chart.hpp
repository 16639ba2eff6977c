#pragma once
// A value over an (A, f) grid as a CSV table (one row per grid point, a blank line between amplitude blocks:
// gnuplot's grid format) and a gnuplot (pngcairo) contour chart of it. Used for the percolation threshold
// (Figure 3-17) and the choking feed threshold C_T (Figures 6-11, 6-13).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace sievelab::ml {

struct GridAxes {
  std::string row_header = "A [mm]";     // CSV header of the row variable (amplitudes)
  std::string column_header = "f [Hz]";  // CSV header of the column variable (frequencies)
  std::string value_header;              // CSV header of the value
  std::string title, x_label = "f (Hz)", y_label = "A (mm)";
};

// Atomic write of values(i, j) at (rows[i], columns[j]).
void write_grid_csv(const std::string& path, const GridAxes& axes, const std::vector<double>& rows,
                    const std::vector<double>& columns, const Eigen::MatrixXd& values);
// Writes the gnuplot script; runs gnuplot when `run` (returns its exit status, 0 = PNG written), else 0.
int write_contour_script(const std::string& script_path, const std::string& csv_path, const std::string& png_path,
                         const GridAxes& axes, bool run);
}  // namespace sievelab::ml
