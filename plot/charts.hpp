#pragma once
// The thesis's charts as gnuplot scripts over their data (issue 7 section 2), axes labelled with units:
//   partition      partition curve of a screen, d25/d50/d75 marked (summary.json: classes_mm, partition,
//                  d25_mm, d50_mm, d75_mm, ep_mm)                             Figures 4-x, 5-x
//   vp-vb          Vp against Vb, one series per value of a grouping column   Figures 3-7, 3-17
//   af-contour     a value (Vp) over amplitude and frequency, filled contours Figure 3-9
//   choking        phase diagram: points of two variables marked by a state column   Figures 6-5 to 6-8
//   feed-threshold contour lines of a value over two variables at given levels       Figure 6-11
//   speed-accuracy time per contact against error, one series per model (bench/superellipse CSVs)
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plot/csv_table.hpp"
#include "plot/gnuplot.hpp"

namespace sievelab::plot {

struct ChartOptions {
  std::string title;
  std::string x, y, z;          // column names (defaults per chart)
  std::string group;            // grouping column (vp-vb, speed-accuracy), state column (choking)
  std::string xlabel, ylabel, zlabel;  // override the labels derived from the column names
  std::vector<double> levels;   // contour levels (af-contour, feed-threshold)
  bool logx = false, logy = false;
};

// The axis label of a known column ("vp" -> "V_p (-)", "frequency" -> "frequency f (Hz)", ...), else the
// name itself.
std::string label_for(const std::string& column);

Chart partition_chart(const nlohmann::json& summary, const std::string& source, const ChartOptions& o);
Chart vp_vb_chart(const CsvTable& t, const ChartOptions& o);
Chart af_contour_chart(const CsvTable& t, const ChartOptions& o);
Chart choking_chart(const CsvTable& t, const ChartOptions& o);
Chart feed_threshold_chart(const CsvTable& t, const ChartOptions& o);
Chart speed_accuracy_chart(const CsvTable& t, const ChartOptions& o);

std::vector<std::string> chart_kinds();

}  // namespace sievelab::plot
