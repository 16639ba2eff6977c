#pragma once
// Runs Debian's gnuplot (pngcairo terminal) on a chart: the data blocks go to files in a fresh temporary
// directory, the script refers to them by name, and the PNG appears under `out` only when gnuplot
// succeeded (core/io/atomic_write.hpp).
#include <string>
#include <utility>
#include <vector>

namespace sievelab::plot {

struct Chart {
  std::string script;  // plot commands; data files are named as in `data`, output and terminal are set here
  std::vector<std::pair<std::string, std::string>> data;  // file name, content
  int width = 1000, height = 700;
};

// std::runtime_error with gnuplot's message when it fails or is missing.
void render_chart(const Chart& chart, const std::string& out);

// Quotes a string for a gnuplot script (single quotes; '' inside).
std::string gp_quote(const std::string& s);

}  // namespace sievelab::plot
