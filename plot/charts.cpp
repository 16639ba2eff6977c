#include "plot/charts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab::plot {
namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

std::string pick(const std::string& given, const std::string& fallback) { return given.empty() ? fallback : given; }

std::string axis_labels(const ChartOptions& o, const std::string& x, const std::string& y) {
  return "set xlabel " + gp_quote(pick(o.xlabel, label_for(x))) + "\nset ylabel " + gp_quote(pick(o.ylabel, label_for(y))) +
         "\n" + (o.logx ? "set logscale x\n" : "") + (o.logy ? "set logscale y\n" : "");
}

std::string title(const ChartOptions& o, const std::string& fallback) {
  return "set title " + gp_quote(pick(o.title, fallback)) + "\n";
}

// Rows grouped by the text of column g (in order of first appearance), each as "x,y[,z]" lines.
std::vector<std::pair<std::string, std::string>> grouped(const CsvTable& t, std::size_t g, const std::vector<std::size_t>& cols) {
  std::vector<std::pair<std::string, std::string>> out;
  std::map<std::string, std::size_t> at;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string key = g < t.header.size() && g < t.rows[r].size() ? t.rows[r][g] : "";
    if (!at.count(key)) {
      at[key] = out.size();
      out.push_back({key, ""});
    }
    std::string line;
    for (std::size_t i = 0; i < cols.size(); ++i) line += (i ? "," : "") + num(t.number(r, cols[i]));
    out[at[key]].second += line + "\n";
  }
  return out;
}

std::string columns_data(const CsvTable& t, const std::vector<std::size_t>& cols) {
  std::string s;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + num(t.number(r, cols[i]));
    s += "\n";
  }
  return s;
}

// A value over a rectangular (x, y) grid, for contours: the distinct x and y values must form a full grid.
std::string grid_data(const CsvTable& t, std::size_t cx, std::size_t cy, std::size_t cz, const std::string& what) {
  std::map<std::pair<double, double>, double> v;
  std::set<double> xs, ys;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double x = t.number(r, cx), y = t.number(r, cy);
    xs.insert(x);
    ys.insert(y);
    v[{x, y}] = t.number(r, cz);
  }
  if (xs.size() < 2 || ys.size() < 2 || v.size() != xs.size() * ys.size())
    throw InputError(t.path + ": a " + what + " needs a full grid of (" + t.header[cx] + ", " + t.header[cy] + ") points: " +
                     std::to_string(xs.size()) + " x " + std::to_string(ys.size()) + " values but " +
                     std::to_string(v.size()) + " distinct points");
  std::string s;
  for (double x : xs) {  // gnuplot grid format: blocks of constant x separated by a blank line
    for (double y : ys) s += num(x) + "," + num(y) + "," + num(v[{x, y}]) + "\n";
    s += "\n";
  }
  return s;
}

std::string levels_text(const std::vector<double>& levels) {
  std::string s;
  for (double l : levels) s += (s.empty() ? "" : ",") + num(l);
  return s;
}

}  // namespace

std::vector<std::string> chart_kinds() {
  return {"partition", "vp-vb", "af-contour", "choking", "feed-threshold", "speed-accuracy"};
}

std::string label_for(const std::string& c) {
  static const std::map<std::string, std::string> known = {
      {"vp", "V_p, dimensionless percolation velocity (-)"},
      {"vb", "V_b = 2{/Symbol p}(A/D)f(D/g)^{1/2}, dimensionless vibration velocity (-)"},
      {"amplitude", "amplitude A (m)"},
      {"amplitude_mm", "amplitude A (mm)"},
      {"amplitude_over_D", "A/D (-)"},
      {"frequency", "frequency f (Hz)"},
      {"frequency_hz", "frequency f (Hz)"},
      {"size_ratio_d_over_D", "d/D (-)"},
      {"er_cm2_per_s", "E_r (cm^2/s)"},
      {"feed_rate", "feed rate (kg/s)"},
      {"feed_rate_kg_per_s", "feed rate (kg/s)"},
      {"aperture_ratio", "d/a, particle size over aperture (-)"},
      {"inclination_deg", "deck inclination (deg)"},
      {"ns_per_contact", "time per contact (ns)"},
      {"mean_normal_err_deg", "mean error of the contact normal (deg)"},
      {"max_normal_err_deg", "largest error of the contact normal (deg)"},
      {"mean_depth_err_over_D", "mean error of the overlap depth / D (-)"},
      {"passing_fraction", "fraction passed (-)"},
      {"efficiency", "screening efficiency (-)"},
  };
  const auto it = known.find(c);
  return it == known.end() ? c : it->second;
}

Chart partition_chart(const nlohmann::json& s, const std::string& source, const ChartOptions& o) {
  // Classes without particles have a null partition number (no point); null cut sizes are not reached by
  // the curve (not marked).
  if (!s.contains("classes_mm") || !s["classes_mm"].is_array()) throw InputError(source + ": no array 'classes_mm'");
  if (!s.contains("partition") || !s["partition"].is_array()) throw InputError(source + ": no array 'partition'");
  const nlohmann::json &dj = s["classes_mm"], &pj = s["partition"];
  if (dj.size() != pj.size() || dj.empty())
    throw InputError(source + ": classes_mm and partition must be non-empty and of the same length (" +
                     std::to_string(dj.size()) + " and " + std::to_string(pj.size()) + ")");
  std::vector<double> d, p;
  for (std::size_t i = 0; i < dj.size(); ++i) {
    if (!dj[i].is_number()) throw InputError(source + ": classes_mm[" + std::to_string(i) + "] is not a number");
    if (pj[i].is_null()) continue;
    if (!pj[i].is_number()) throw InputError(source + ": partition[" + std::to_string(i) + "] is neither a number nor null");
    d.push_back(dj[i].get<double>());
    p.push_back(pj[i].get<double>());
  }
  if (d.empty()) throw InputError(source + ": every partition number is null (no class has particles)");
  const auto cut = [&](const char* key) -> std::optional<double> {
    if (!s.contains(key)) throw InputError(source + ": no number '" + std::string(key) + "'");
    if (s[key].is_null()) return std::nullopt;
    if (!s[key].is_number()) throw InputError(source + ": '" + std::string(key) + "' is not a number");
    return s[key].get<double>();
  };
  const std::optional<double> d25 = cut("d25_mm"), d50 = cut("d50_mm"), d75 = cut("d75_mm");
  std::optional<double> ep;
  if (s.contains("ep_mm") && s["ep_mm"].is_number()) ep = s["ep_mm"].get<double>();
  else if (d25 && d75) ep = 0.5 * (*d75 - *d25);
  const bool percent = *std::max_element(p.begin(), p.end()) > 1.0 + 1e-9;
  Chart c;
  std::string data;
  for (std::size_t i = 0; i < d.size(); ++i) data += num(d[i]) + "," + num(percent ? p[i] : 100 * p[i]) + "\n";
  c.data = {{"partition.csv", data}};
  const auto mm = [](const std::optional<double>& v) {
    return v ? num(std::round(*v * 1000) / 1000) + " mm" : std::string("not reached");
  };
  std::ostringstream g;
  g << title(o, "Partition curve: d_{50} " + std::string(d50 ? "= " : "") + mm(d50) + ", E_p " + (ep ? "= " : "") +
                    (ep ? mm(ep) : std::string("undefined")));
  g << "set xlabel " << gp_quote(pick(o.xlabel, "particle size d (mm)")) << "\n";
  g << "set ylabel " << gp_quote(pick(o.ylabel, "partition number, fraction reporting to the oversize (%)")) << "\n";
  g << (o.logx ? "set logscale x\n" : "") << "set yrange [0:105]\nset grid\nset key bottom right\n";
  for (const auto& [name, v, pct] : {std::tuple<const char*, std::optional<double>, int>{"d_{25}", d25, 25}, {"d_{50}", d50, 50},
                                     {"d_{75}", d75, 75}}) {
    if (!v) continue;
    g << "set arrow from " << num(*v) << ",0 to " << num(*v) << "," << pct << " nohead dt 2 lc 'gray40'\n";
    g << "set arrow from graph 0," << "first " << pct << " to " << num(*v) << "," << pct << " nohead dt 3 lc 'gray60'\n";
    g << "set label " << gp_quote(std::string(name) + " = " + mm(v)) << " at " << num(*v) << "," << pct + 4
      << " left offset 0.5,0\n";
  }
  g << "plot 'partition.csv' using 1:2 with linespoints lw 2 pt 7 lc 'black' title 'partition curve'\n";
  c.script = g.str();
  return c;
}

Chart vp_vb_chart(const CsvTable& t, const ChartOptions& o) {
  const std::string x = pick(o.x, "vb"), y = pick(o.y, "vp");
  const std::size_t cx = t.column(x), cy = t.column(y);
  Chart c;
  std::ostringstream g;
  g << title(o, "Percolation velocity against vibration velocity") << axis_labels(o, x, y) << "set grid\nset key top right\n";
  if (o.group.empty()) {
    c.data = {{"vp_vb.csv", columns_data(t, {cx, cy})}};
    g << "plot 'vp_vb.csv' using 1:2 with points pt 7 ps 1.3 lc 'black' title " << gp_quote(y) << " noenhanced\n";
  } else {
    const auto groups = grouped(t, t.column(o.group), {cx, cy});
    std::string plot = "plot ";
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string file = "group" + std::to_string(i) + ".csv";
      c.data.push_back({file, groups[i].second});
      plot += std::string(i ? ", \\\n     " : "") + gp_quote(file) + " using 1:2 with linespoints lw 2 pt " +
              std::to_string(5 + 2 * (i % 4)) + " title " + gp_quote(o.group + " = " + groups[i].first) + " noenhanced";
    }
    g << plot << "\n";
  }
  c.script = g.str();
  return c;
}

Chart af_contour_chart(const CsvTable& t, const ChartOptions& o) {
  const std::string x = pick(o.x, "amplitude"), y = pick(o.y, "frequency"), z = pick(o.z, "vp");
  Chart c;
  c.data = {{"grid.csv", grid_data(t, t.column(x), t.column(y), t.column(z), "contour map")}};
  std::ostringstream g;
  g << title(o, label_for(z) + " over amplitude and frequency") << axis_labels(o, x, y);
  g << "set cblabel " << gp_quote(pick(o.zlabel, label_for(z))) << "\n";
  g << "set view map\nset pm3d map interpolate 4,4\nset autoscale xfix\nset autoscale yfix\nset contour base\nset cntrparam bspline\n";
  g << (o.levels.empty() ? "set cntrparam levels auto 8\n" : "set cntrparam levels discrete " + levels_text(o.levels) + "\n");
  g << "set cntrlabel format '%.3g' font ',9' start 5 interval 40\nset palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\nset key off\n";
  g << "splot 'grid.csv' using 1:2:3 with pm3d notitle, '' using 1:2:3 with lines nosurface lc 'black' notitle, "
       "'' using 1:2:3 with labels nosurface notitle\n";
  c.script = g.str();
  return c;
}

Chart choking_chart(const CsvTable& t, const ChartOptions& o) {
  const std::string x = pick(o.x, "aperture_ratio"), y = pick(o.y, "feed_rate"), state = pick(o.group, "state");
  const auto groups = grouped(t, t.column(state), {t.column(x), t.column(y)});
  Chart c;
  std::ostringstream g;
  g << title(o, "Choking phase diagram") << axis_labels(o, x, y) << "set grid\nset key outside right top\n";
  std::string plot = "plot ";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string file = "state" + std::to_string(i) + ".csv";
    c.data.push_back({file, groups[i].second});
    plot += std::string(i ? ", \\\n     " : "") + gp_quote(file) + " using 1:2 with points pt " + std::to_string(5 + 2 * (i % 4)) +
            " ps 1.6 lc rgb '" + colours[i % 6] + "' title " + gp_quote(groups[i].first) + " noenhanced";
  }
  g << plot << "\n";
  c.script = g.str();
  return c;
}

Chart feed_threshold_chart(const CsvTable& t, const ChartOptions& o) {
  if (o.levels.empty()) throw InputError("feed-threshold: give the threshold level(s) with --levels");
  const std::string x = pick(o.x, "aperture_ratio"), y = pick(o.y, "feed_rate"), z = pick(o.z, "passing_fraction");
  Chart c;
  c.data = {{"grid.csv", grid_data(t, t.column(x), t.column(y), t.column(z), "threshold contour")}};
  std::ostringstream g;
  g << title(o, "Feed threshold: " + label_for(z) + " = " + levels_text(o.levels)) << axis_labels(o, x, y);
  g << "set view map\nunset surface\nset autoscale xfix\nset autoscale yfix\nset contour base\nset cntrparam bspline\nset cntrparam levels discrete "
    << levels_text(o.levels) << "\nset grid\nset key outside right top\n";
  g << "splot 'grid.csv' using 1:2:3 with lines lw 2 title " << gp_quote(pick(o.zlabel, z)) << " noenhanced\n";
  c.script = g.str();
  return c;
}

Chart speed_accuracy_chart(const CsvTable& t, const ChartOptions& o) {
  const std::string x = pick(o.x, "ns_per_contact"), y = pick(o.y, "mean_normal_err_deg"), model = pick(o.group, "model");
  const std::size_t cx = t.column(x), cy = t.column(y), cm = t.column(model);
  // Points with a zero error (the exact reference) cannot sit on a log axis; they are drawn at the bottom.
  const auto groups = grouped(t, cm, {cx, cy});
  Chart c;
  std::ostringstream g;
  ChartOptions lo = o;
  lo.logx = true;
  g << title(o, "Speed against accuracy of the contact models") << axis_labels(lo, x, y) << "set grid\nset key outside right top\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string file = "model" + std::to_string(i) + ".csv";
    c.data.push_back({file, groups[i].second});
    plot += std::string(i ? ", \\\n     " : "") + gp_quote(file) + " using 1:2 with points pt " + std::to_string(5 + 2 * (i % 4)) +
            " ps 1.4 title " + gp_quote(groups[i].first) + " noenhanced";
  }
  g << plot << "\n";
  c.width = 1100;
  c.script = g.str();
  return c;
}

}  // namespace sievelab::plot
