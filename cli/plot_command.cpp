// `sievelab plot KIND INPUT --out chart.png`: the thesis's charts from result CSV/JSON files through
// gnuplot (plot/charts.hpp lists the kinds and the columns each reads).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "plot/charts.hpp"

namespace sievelab::cli {

namespace {

struct PlotArgs {
  std::string kind, input, out, levels;
  plot::ChartOptions o;
};

std::vector<double> parse_levels(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("--levels: '" + item + "' is not a number");
    }
  }
  return v;
}

void run_plot(PlotArgs& a) {
  const std::vector<std::string> kinds = plot::chart_kinds();
  if (std::find(kinds.begin(), kinds.end(), a.kind) == kinds.end())
    throw InputError("unknown chart '" + a.kind + "' (known: partition, vp-vb, af-contour, choking, feed-threshold, "
                     "speed-accuracy)");
  if (!a.levels.empty()) a.o.levels = parse_levels(a.levels);
  plot::Chart chart;
  if (a.kind == "partition") {
    std::ifstream in(a.input);
    if (!in) throw InputError("cannot read '" + a.input + "': it does not exist or is unreadable");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(a.input + ": not valid JSON (" + e.what() + ")");
    }
    chart = plot::partition_chart(j, a.input, a.o);
  } else {
    const plot::CsvTable t = plot::read_csv(a.input);
    if (a.kind == "vp-vb") chart = plot::vp_vb_chart(t, a.o);
    else if (a.kind == "af-contour") chart = plot::af_contour_chart(t, a.o);
    else if (a.kind == "choking") chart = plot::choking_chart(t, a.o);
    else if (a.kind == "feed-threshold") chart = plot::feed_threshold_chart(t, a.o);
    else if (a.kind == "speed-accuracy") chart = plot::speed_accuracy_chart(t, a.o);
    else
      throw InputError("unknown chart '" + a.kind + "' (known: partition, vp-vb, af-contour, choking, feed-threshold, "
                       "speed-accuracy)");
  }
  plot::render_chart(chart, a.out);
  std::cout << "wrote " << a.out << " (" << a.kind << " chart of " << a.input << ")\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Charts of results through gnuplot (pngcairo)");
  cmd->add_option("kind", a->kind, "partition, vp-vb, af-contour, choking, feed-threshold, speed-accuracy")->required();
  cmd->add_option("input", a->input, "summary.json (partition) or a CSV with a header line")->required();
  cmd->add_option("--out", a->out, "PNG file to write")->required();
  cmd->add_option("--x", a->o.x, "column on the x axis");
  cmd->add_option("--y", a->o.y, "column on the y axis");
  cmd->add_option("--z", a->o.z, "column of the value (af-contour, feed-threshold)");
  cmd->add_option("--group", a->o.group, "column naming the series (vp-vb, speed-accuracy) or the state (choking)");
  cmd->add_option("--levels", a->levels, "contour levels, comma-separated (feed-threshold: required)");
  cmd->add_option("--title", a->o.title, "chart title");
  cmd->add_option("--xlabel", a->o.xlabel, "x axis label (with its unit)");
  cmd->add_option("--ylabel", a->o.ylabel, "y axis label (with its unit)");
  cmd->add_option("--zlabel", a->o.zlabel, "colour-bar label (af-contour)");
  cmd->add_flag("--logx", a->o.logx, "logarithmic x axis");
  cmd->add_flag("--logy", a->o.logy, "logarithmic y axis");
  cmd->callback([a]() { run_plot(*a); });
}

}  // namespace sievelab::cli
