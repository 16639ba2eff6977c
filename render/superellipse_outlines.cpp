#include "render/superellipse_outlines.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "render/colormap.hpp"

namespace sievelab::render {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t\r"));
    item.erase(item.find_last_not_of(" \t\r") + 1);
    out.push_back(item);
  }
  return out;
}

// Hue wheel (HSV with s = 0.75, v = 0.9): a cyclic map, so theta = 0 and theta = pi look the same.
Rgb hue(double t) {
  const double h = 6 * (t - std::floor(t));
  const double s = 0.75, v = 0.9, c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  if (h < 1) r = c, g = x;
  else if (h < 2) r = x, g = c;
  else if (h < 3) g = c, b = x;
  else if (h < 4) g = x, b = c;
  else if (h < 5) r = x, b = c;
  else r = c, b = x;
  return {static_cast<float>(r + m), static_cast<float>(g + m), static_cast<float>(b + m)};
}

}  // namespace

std::vector<Superellipse2D> read_superellipse_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "': it does not exist or is unreadable");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"x", "y", "a", "b", "eta", "theta"})
    if (!col.count(need)) throw InputError(path + ":1: no column '" + need + "' (needs x, y, a, b, eta, theta)");
  const bool has_contacts = col.count("contacts") > 0;
  std::vector<Superellipse2D> out;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> f = split(line);
    const auto get = [&](const char* name) {
      const std::size_t c = col.at(name);
      try {
        std::size_t used = 0;
        if (c >= f.size()) throw std::invalid_argument("missing");
        const double v = std::stod(f[c], &used);
        if (used != f[c].size() || !std::isfinite(v)) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(lineno) + ": column '" + name + "' is not a number");
      }
    };
    Superellipse2D s{get("x"), get("y"), get("a"), get("b"), get("eta"), get("theta"), -1};
    if (has_contacts) s.contacts = static_cast<int>(std::lround(get("contacts")));
    if (!(s.a > 0 && s.b > 0 && s.eta > 1))
      throw InputError(path + ":" + std::to_string(lineno) + ": a and b must be > 0 and eta > 1");
    out.push_back(s);
  }
  if (out.empty()) throw InputError(path + ": no shapes");
  return out;
}

std::vector<std::array<double, 2>> superellipse_outline(const Superellipse2D& s, int n) {
  std::vector<std::array<double, 2>> pts(static_cast<std::size_t>(n));
  const double c = std::cos(s.theta), sn = std::sin(s.theta), e = 2.0 / s.eta;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, ct = std::cos(t), st = std::sin(t);
    const double bx = s.a * std::copysign(std::pow(std::abs(ct), e), ct);
    const double by = s.b * std::copysign(std::pow(std::abs(st), e), st);
    pts[static_cast<std::size_t>(k)] = {s.x + c * bx - sn * by, s.y + sn * bx + c * by};
  }
  return pts;
}

Bounds draw_superellipses(DrawList& list, const std::vector<Superellipse2D>& shapes, const std::string& by,
                          const std::string& map_name) {
  if (by != "orientation" && by != "contacts")
    throw InputError("superellipses are coloured by orientation or contacts (got '" + by + "')");
  const ColorMap map = ColorMap::named(map_name);
  int max_contacts = 1;
  for (const Superellipse2D& s : shapes) {
    if (by == "contacts" && s.contacts < 0) throw InputError("colouring by contacts needs a 'contacts' column");
    max_contacts = std::max(max_contacts, s.contacts);
  }
  Bounds b{{1e300, 1e300, 0}, {-1e300, -1e300, 0}};
  const Rgb outline{0.1f, 0.1f, 0.1f};
  list.cull_back_faces = false;
  for (const Superellipse2D& s : shapes) {
    const Rgb col = by == "orientation" ? hue(std::fmod(std::fmod(s.theta, M_PI) + M_PI, M_PI) / M_PI)
                                        : map(static_cast<double>(s.contacts) / max_contacts);
    const std::vector<std::array<double, 2>> p = superellipse_outline(s);
    const std::array<float, 3> centre{static_cast<float>(s.x), static_cast<float>(s.y), 0.0f};
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto& p0 = p[k];
      const auto& p1 = p[(k + 1) % p.size()];
      const std::array<float, 3> a{static_cast<float>(p0[0]), static_cast<float>(p0[1]), 0.0f};
      const std::array<float, 3> c{static_cast<float>(p1[0]), static_cast<float>(p1[1]), 0.0f};
      list.triangles.push_back({centre, {0, 0, 0}, col});
      list.triangles.push_back({a, {0, 0, 0}, col});
      list.triangles.push_back({c, {0, 0, 0}, col});
      // The outline a hair above the fill, so that it wins the depth test.
      list.lines.push_back({{a[0], a[1], 1e-6f}, {0, 0, 0}, outline});
      list.lines.push_back({{c[0], c[1], 1e-6f}, {0, 0, 0}, outline});
      for (int ax = 0; ax < 2; ++ax) {
        b.lo[ax] = std::min(b.lo[ax], p0[ax]);
        b.hi[ax] = std::max(b.hi[ax], p0[ax]);
      }
    }
  }
  return b;
}

Camera superellipse_camera(const Bounds& b, double aspect) {
  Camera c;
  c.orthographic = true;
  c.target = {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0};
  c.eye = {c.target[0], c.target[1], 1.0};
  c.up = {0, 1, 0};
  c.ortho_height = 1.05 * std::max(b.hi[1] - b.lo[1], (b.hi[0] - b.lo[0]) / aspect);
  return c;
}

}  // namespace sievelab::render
