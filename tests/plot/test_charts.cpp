// Charts through gnuplot: every kind's script labels its axes with units and marks what the thesis marks
// (d25/d50/d75 on partition curves), bad input names the missing key or column, and gnuplot turns every
// kind into a PNG of the requested size (the committed superellipse benchmark CSV for speed-accuracy).
#include <gtest/gtest.h>

#include <fstream>

#include "plot/charts.hpp"
#include "tests/common/error_message.hpp"
#include "tests/io/io_test_util.hpp"
#include "tests/plot/plot_test_paths.hpp"

namespace sievelab {
namespace {

using plot::ChartOptions;

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian), or {0, 0} when not a PNG.
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {0};
  in.read(reinterpret_cast<char*>(h), 24);
  const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (!in || !std::equal(sig, sig + 8, h)) return {0, 0};
  const auto be = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  return {be(16), be(20)};
}

plot::CsvTable table(const test::TempDir& tmp, const std::string& name, const std::string& content) {
  std::ofstream(tmp.path(name)) << content;
  return plot::read_csv(tmp.path(name));
}

nlohmann::json screen_summary() {
  return {{"classes_mm", {1.0, 2.0, 3.0, 4.0, 5.0}}, {"partition", {0.02, 0.15, 0.55, 0.9, 0.99}},
          {"d25_mm", 2.3}, {"d50_mm", 2.9}, {"d75_mm", 3.5}, {"ep_mm", 0.6}};
}

TEST(Charts, PartitionCurveMarksTheCutSizesWithUnits) {
  const plot::Chart c = plot::partition_chart(screen_summary(), "summary.json", ChartOptions{});
  for (const char* s : {"d_{25} = 2.3 mm", "d_{50} = 2.9 mm", "d_{75} = 3.5 mm", "E_p = 0.6 mm", "particle size d (mm)",
                        "oversize (%)"})
    EXPECT_NE(c.script.find(s), std::string::npos) << s;
  ASSERT_EQ(c.data.size(), 1u);
  EXPECT_NE(c.data[0].second.find("3,55\n"), std::string::npos);  // fractions drawn in per cent
  nlohmann::json bad = screen_summary();
  bad.erase("d50_mm");
  EXPECT_NE(test::error_message([&] { plot::partition_chart(bad, "s.json", {}); }).find("no number 'd50_mm'"), std::string::npos);
  // A screen run's summary: empty classes have null partition numbers, cut sizes the curve does not reach
  // are null; those are left out, not errors.
  nlohmann::json partial = screen_summary();
  partial["partition"] = {0.02, 0.15, 0.55, nullptr, nullptr};
  partial["d75_mm"] = nullptr;
  partial["ep_mm"] = nullptr;
  const plot::Chart pc = plot::partition_chart(partial, "summary.json", {});
  EXPECT_EQ(pc.data[0].second, "1,2\n2,15\n3,55\n");
  EXPECT_EQ(pc.script.find("d_{75} ="), std::string::npos);
  EXPECT_NE(pc.script.find("E_p undefined"), std::string::npos);
  bad = screen_summary();
  bad["partition"] = {0.1, 0.2};
  EXPECT_NE(test::error_message([&] { plot::partition_chart(bad, "s.json", {}); }).find("same length"), std::string::npos);
}

TEST(Charts, CsvChartsLabelTheirAxesAndNameMissingColumns) {
  const test::TempDir tmp;
  const plot::CsvTable perc = table(tmp, "perc.csv", "amplitude,frequency,vb,vp,dD\n0.001,10,0.1,0.3,0.1\n0.002,10,0.2,0.35,0.1\n"
                                                     "0.001,20,0.2,0.34,0.2\n0.002,20,0.4,0.4,0.2\n");
  ChartOptions by_size;
  by_size.group = "dD";
  const plot::Chart vpvb = plot::vp_vb_chart(perc, by_size);
  EXPECT_NE(vpvb.script.find("V_b = 2{/Symbol p}(A/D)f(D/g)^{1/2}"), std::string::npos);
  EXPECT_NE(vpvb.script.find("dD = 0.2"), std::string::npos);
  EXPECT_EQ(vpvb.data.size(), 2u);
  const plot::Chart af = plot::af_contour_chart(perc, ChartOptions{});
  EXPECT_NE(af.script.find("frequency f (Hz)"), std::string::npos);
  EXPECT_NE(af.script.find("amplitude A (m)"), std::string::npos);
  ChartOptions wrong;
  wrong.y = "vq";
  EXPECT_NE(test::error_message([&] { plot::vp_vb_chart(perc, wrong); }).find("no column 'vq' (columns: amplitude, frequency, vb, vp, dD)"),
            std::string::npos);
  const plot::CsvTable holes = table(tmp, "holes.csv", "amplitude,frequency,vp\n1,1,0.1\n2,1,0.2\n1,2,0.3\n");
  EXPECT_NE(test::error_message([&] { plot::af_contour_chart(holes, {}); }).find("needs a full grid"), std::string::npos);
  const plot::CsvTable text = table(tmp, "text.csv", "vb,vp\n0.1,abc\n");
  EXPECT_NE(test::error_message([&] { plot::vp_vb_chart(text, {}); }).find("text.csv:2: column 'vp': 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { plot::feed_threshold_chart(holes, {}); }).find("--levels"), std::string::npos);
}

TEST(Charts, GnuplotDrawsEveryKindAtTheRequestedSize) {
  const test::TempDir tmp;
  std::string grid = "aperture_ratio,feed_rate,passing_fraction,state\n";
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 0.5 + 0.1 * i, y = 1.0 + j, p = 1.0 - 0.15 * x * y;
      grid += std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(p) + "," + (p < 0.6 ? "choked" : "free") + "\n";
    }
  const plot::CsvTable screen = table(tmp, "screen.csv", grid);
  const plot::CsvTable perc = table(tmp, "perc.csv", "amplitude,frequency,vb,vp\n0.001,10,0.1,0.3\n0.002,10,0.2,0.35\n"
                                                     "0.001,20,0.2,0.34\n0.002,20,0.4,0.4\n");
  ChartOptions levels;
  levels.levels = {0.7, 0.8};
  const plot::CsvTable speed = plot::read_csv(std::string(SIEVELAB_BENCH_RESULTS_DIR) + "/superellipse_speed_accuracy.csv");
  const std::vector<std::pair<std::string, plot::Chart>> charts = {
      {"partition", plot::partition_chart(screen_summary(), "summary.json", {})},
      {"vp-vb", plot::vp_vb_chart(perc, {})},
      {"af-contour", plot::af_contour_chart(perc, {})},
      {"choking", plot::choking_chart(screen, {})},
      {"feed-threshold", plot::feed_threshold_chart(screen, levels)},
      {"speed-accuracy", plot::speed_accuracy_chart(speed, {})},
  };
  for (const auto& [name, chart] : charts) {
    const std::string out = tmp.path(name + ".png");
    plot::render_chart(chart, out);
    EXPECT_EQ(png_size(out), std::make_pair(chart.width, chart.height)) << name;
  }
}

TEST(Charts, AFailingScriptLeavesNoPicture) {
  const test::TempDir tmp;
  plot::Chart broken;
  broken.script = "plot 'no-such-file.csv' using 1:2\n";
  const std::string msg = test::error_message<std::runtime_error>([&] { plot::render_chart(broken, tmp.path("x.png")); });
  EXPECT_NE(msg.find("gnuplot failed"), std::string::npos) << msg;
  EXPECT_TRUE(tmp.entries().empty());
}

}  // namespace
}  // namespace sievelab
