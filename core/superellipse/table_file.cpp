#include "core/superellipse/table_file.hpp"

#include "core/io/atomic_write.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace sievelab::superellipse {

namespace {
using nlohmann::json;

json shape_json(const Shape& s) { return {{"eta", s.eta}, {"a", s.a}, {"b", s.b}, {"alpha", s.a / s.b}}; }

json series_json(const FourierSeries& s) {
  json terms = json::array();
  for (const FourierTerm& t : s.terms) terms.push_back({t.p, t.q, t.re, t.im});
  return {{"x_max", s.x_max}, {"full_spectrum_terms", s.full_spectrum_terms()}, {"terms", terms}};
}

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw std::runtime_error(path + ": key '" + key + "': " + what);
}

const json& require(const json& j, const std::string& key, const std::string& path, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) fail(path, where + key, "missing");
  return j.at(key);
}

double require_number(const json& j, const std::string& key, const std::string& path, const std::string& where) {
  const json& v = require(j, key, path, where);
  if (!v.is_number()) fail(path, where + key, "expected a number");
  return v.get<double>();
}

Shape shape_from(const json& j, const std::string& path, const std::string& where) {
  Shape s{require_number(j, "a", path, where), require_number(j, "b", path, where),
          require_number(j, "eta", path, where)};
  if (!is_valid_shape(s)) fail(path, where, "expected eta > 1, a > 0, b > 0");
  return s;
}

FourierSeries series_from(const json& j, int n, const std::string& path, const std::string& where) {
  FourierSeries s;
  s.n = n;
  s.x_max = require_number(j, "x_max", path, where);
  const json& terms = require(j, "terms", path, where);
  if (!terms.is_array()) fail(path, where + "terms", "expected an array of [p, q, re, im]");
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const json& t = terms[k];
    const std::string key = where + "terms[" + std::to_string(k) + "]";
    if (!t.is_array() || t.size() != 4 || !t[0].is_number_integer() || !t[1].is_number_integer() || !t[2].is_number() ||
        !t[3].is_number())
      fail(path, key, "expected [p, q, re, im] with integer p, q");
    const int p = t[0].get<int>(), q = t[1].get<int>();
    if (p < 0 || p >= n || q < 0 || q > n / 2)
      fail(path, key, "index outside the " + std::to_string(n) + "-point half spectrum");
    s.terms.push_back({p, q, t[2].get<double>(), t[3].get<double>()});
  }
  return s;
}

std::string number_tag(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

void save_fourier_table(const FourierTableModel& m, const std::string& path) {
  json j = {
      {"format", kTableFormat},
      {"version", kTableFormatVersion},
      {"model", "truncated 2D DFT of the overlap database (thesis Eq. 7.11-7.14)"},
      {"shape_i", shape_json(m.shapes.i)},
      {"shape_j", shape_json(m.shapes.j)},
      {"lambda", m.lambda},
      {"grid", m.n},
      {"reference_overlap_ratio", kReferenceOverlapRatio},
      {"angles",
       "theta = direction of x_j - x_i in the body frame of i, phi = angle_j - angle_i; index k -> k*360/grid deg"},
      {"series",
       {{"h_max", series_json(m.h_max)},
        {"n0x", series_json(m.n0x)},
        {"n0y", series_json(m.n0y)},
        {"n1x", series_json(m.n1x)},
        {"n1y", series_json(m.n1y)},
        {"c0x", series_json(m.c0x)},
        {"c0y", series_json(m.c0y)}}}};
  write_file_atomic(path, j.dump(1) + "\n");
}

FourierTableModel load_fourier_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  const json& format = require(j, "format", path, "");
  if (!format.is_string() || format.get<std::string>() != kTableFormat)
    fail(path, "format", std::string("expected \"") + kTableFormat + "\"");
  const json& version = require(j, "version", path, "");
  if (!version.is_number_integer() || version.get<int>() != kTableFormatVersion)
    fail(path, "version", "expected " + std::to_string(kTableFormatVersion));
  FourierTableModel m;
  m.shapes.i = shape_from(require(j, "shape_i", path, ""), path, "shape_i.");
  m.shapes.j = shape_from(require(j, "shape_j", path, ""), path, "shape_j.");
  m.lambda = require_number(j, "lambda", path, "");
  if (!(m.lambda > 0.0 && m.lambda < 1.0)) fail(path, "lambda", "expected a number in (0, 1)");
  const json& grid = require(j, "grid", path, "");
  if (!grid.is_number_integer() || grid.get<int>() < 4) fail(path, "grid", "expected an integer >= 4");
  m.n = grid.get<int>();
  const json& series = require(j, "series", path, "");
  m.h_max = series_from(require(series, "h_max", path, "series."), m.n, path, "series.h_max.");
  m.n0x = series_from(require(series, "n0x", path, "series."), m.n, path, "series.n0x.");
  m.n0y = series_from(require(series, "n0y", path, "series."), m.n, path, "series.n0y.");
  m.n1x = series_from(require(series, "n1x", path, "series."), m.n, path, "series.n1x.");
  m.n1y = series_from(require(series, "n1y", path, "series."), m.n, path, "series.n1y.");
  m.c0x = series_from(require(series, "c0x", path, "series."), m.n, path, "series.c0x.");
  m.c0y = series_from(require(series, "c0y", path, "series."), m.n, path, "series.c0y.");
  return m;
}

std::string table_cache_name(const ShapePair& s, double lambda, int n) {
  auto tag = [](const Shape& sh) {
    return "eta" + number_tag(sh.eta) + "-a" + number_tag(sh.a) + "-b" + number_tag(sh.b);
  };
  return "se-table_i-" + tag(s.i) + "_j-" + tag(s.j) + "_lambda" + number_tag(lambda) + "_n" + std::to_string(n) +
         "_v" + std::to_string(kTableFormatVersion) + ".json";
}

FourierTableModel load_or_build_fourier_table(const std::string& directory, const ShapePair& shapes, double lambda,
                                              int n) {
  const std::filesystem::path file = std::filesystem::path(directory) / table_cache_name(shapes, lambda, n);
  auto same = [](const Shape& x, const Shape& y) {
    return std::fabs(x.a - y.a) <= 1e-12 * x.a && std::fabs(x.b - y.b) <= 1e-12 * x.b &&
           std::fabs(x.eta - y.eta) <= 1e-12 * x.eta;
  };
  if (std::filesystem::exists(file)) {
    FourierTableModel cached = load_fourier_table(file.string());
    if (cached.n == n && same(cached.shapes.i, shapes.i) && same(cached.shapes.j, shapes.j) &&
        std::fabs(cached.lambda - lambda) <= 1e-12 * lambda)
      return cached;  // a name collision (parameters equal to 6 digits only) falls through and rebuilds
  }
  std::filesystem::create_directories(directory);
  FourierTableModel m = make_fourier_table(shapes, build_overlap_database(shapes, n), lambda);
  save_fourier_table(m, file.string());
  return m;
}

}  // namespace sievelab::superellipse
