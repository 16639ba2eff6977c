#include "core/format_number.hpp"
#include "core/scene/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace sievelab {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGap = 1e-9;  // relative gap kept between spheres: |xi − xj| >= (ri + rj)(1 + kGap)
const char* const kAxis = "xyz";

std::string num(double v) { return format_number(v, 10); }

// Millimetres, 4 significant digits (0.0117 m -> "11.7").
std::string mm(double metres) {
  std::ostringstream s;
  s.precision(4);
  s << metres * 1e3;
  return s.str();
}

std::string fixed2(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}

// "file:line: key" of the region (SourceRef::str), naming a region built without a source "<scene>: region".
std::string where_str(SourceRef w) {
  if (w.file.empty()) w.file = "<scene>";
  if (w.key.empty()) w.key = "region";
  return w.str();
}

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// The region as placed: its bounding box (z shifted for above_top), the cylinder, and the axes along which
// centres wrap (a box spanning a periodic axis of the domain).
struct Geometry {
  bool cylinder = false;
  std::array<double, 3> lo{}, hi{};  // bounding box
  double cx = 0, cy = 0, radius = 0;
  std::array<bool, 3> wrap{false, false, false};
  double volume = 0;
};

Geometry make_geometry(const RegionSpec& region, const DomainBounds& d, double top_base, const std::string& at) {
  Geometry g;
  if (region.shape != "box" && region.shape != "cylinder")
    throw InputError(at + ": shape = \"" + region.shape + "\" (expected \"box\" or \"cylinder\")");
  g.cylinder = region.shape == "cylinder";
  auto finite = [&](double v, const char* name) {
    if (!std::isfinite(v)) throw InputError(at + ": " + name + " = " + num(v) + " must be finite");
  };
  finite(region.z_lo, "z_lo");
  finite(region.z_hi, "z_hi");
  if (!(region.z_hi > region.z_lo))
    throw InputError(at + ": z_hi = " + num(region.z_hi) + " must be above z_lo = " + num(region.z_lo) + " (m)");
  double base = 0;
  if (region.above_top) {
    if (!std::isfinite(top_base))
      throw InputError(at + ": the top of the particles present, " + num(top_base) + ", is not finite");
    base = top_base;
  }
  g.lo[2] = base + region.z_lo;
  g.hi[2] = base + region.z_hi;
  if (g.cylinder) {
    finite(region.cx, "cx");
    finite(region.cy, "cy");
    finite(region.radius, "radius");
    if (!(region.radius > 0)) throw InputError(at + ": radius = " + num(region.radius) + " must be > 0 (m)");
    g.cx = region.cx;
    g.cy = region.cy;
    g.radius = region.radius;
    g.lo[0] = g.cx - g.radius;
    g.hi[0] = g.cx + g.radius;
    g.lo[1] = g.cy - g.radius;
    g.hi[1] = g.cy + g.radius;
    g.volume = kPi * g.radius * g.radius * (g.hi[2] - g.lo[2]);
  } else {
    finite(region.x_lo, "x_lo");
    finite(region.x_hi, "x_hi");
    finite(region.y_lo, "y_lo");
    finite(region.y_hi, "y_hi");
    if (!(region.x_hi > region.x_lo))
      throw InputError(at + ": x_hi = " + num(region.x_hi) + " must be above x_lo = " + num(region.x_lo) + " (m)");
    if (!(region.y_hi > region.y_lo))
      throw InputError(at + ": y_hi = " + num(region.y_hi) + " must be above y_lo = " + num(region.y_lo) + " (m)");
    g.lo[0] = region.x_lo;
    g.hi[0] = region.x_hi;
    g.lo[1] = region.y_lo;
    g.hi[1] = region.y_hi;
  }
  // Inside the domain (to a relative 1e-9 of the domain's length), and which axes wrap.
  for (int a = 0; a < 3; ++a) {
    const double L = d.hi[a] - d.lo[a];
    const double tol = 1e-9 * L;
    const std::string ax(1, kAxis[a]);
    if (g.lo[a] < d.lo[a] - tol || g.hi[a] > d.hi[a] + tol) {
      std::string what;
      if (g.cylinder && a < 2)
        what = std::string("the cylinder (c") + ax + " = " + num(a == 0 ? g.cx : g.cy) + ", radius = " +
               num(g.radius) + ") spans " + ax + " from " + num(g.lo[a]) + " to " + num(g.hi[a]);
      else if (a == 2 && region.above_top)
        what = "z_lo = " + num(region.z_lo) + " and z_hi = " + num(region.z_hi) +
               " above the top of the particles present (z = " + num(base) + ") put the region at z from " +
               num(g.lo[2]) + " to " + num(g.hi[2]);
      else
        what = ax + "_lo = " + num(g.lo[a]) + ", " + ax + "_hi = " + num(g.hi[a]);
      throw InputError(at + ": " + what + " m: the region must lie inside the domain (" + ax + " from " +
                       num(d.lo[a]) + " to " + num(d.hi[a]) + " m)");
    }
    g.lo[a] = std::max(g.lo[a], d.lo[a]);
    g.hi[a] = std::min(g.hi[a], d.hi[a]);
    if (!g.cylinder && d.periodic[a] && std::fabs(g.lo[a] - d.lo[a]) <= tol && std::fabs(g.hi[a] - d.hi[a]) <= tol) {
      g.wrap[a] = true;
      g.lo[a] = d.lo[a];
      g.hi[a] = d.hi[a];
    }
  }
  if (!g.cylinder) g.volume = (g.hi[0] - g.lo[0]) * (g.hi[1] - g.lo[1]) * (g.hi[2] - g.lo[2]);
  return g;
}

// x wrapped into [lo, hi) along the periodic axes.
std::array<double, 3> wrap_into(std::array<double, 3> x, const DomainBounds& d) {
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const double L = d.hi[a] - d.lo[a];
    x[a] -= L * std::floor((x[a] - d.lo[a]) / L);
    if (x[a] >= d.hi[a]) x[a] = d.lo[a];  // rounding just below lo
  }
  return x;
}

bool centre_in_region(const std::array<double, 3>& x, const Geometry& g) {
  for (int a = 0; a < 3; ++a)
    if (!g.wrap[a] && (x[a] < g.lo[a] || x[a] > g.hi[a])) return false;
  if (g.cylinder) {
    const double dx = x[0] - g.cx, dy = x[1] - g.cy;
    if (dx * dx + dy * dy > g.radius * g.radius) return false;
  }
  return true;
}

// Uniform hash grid over the region's bounding box grown by one cell (whole domain length along wrapping
// axes); cells at least `cell` wide, so two spheres that can touch are in the same or adjacent cells.
class Grid {
 public:
  Grid(const Geometry& g, const DomainBounds& d, double cell, std::size_t max_cells) : wrap_(g.wrap) {
    double h = cell;
    for (;;) {
      std::size_t total = 1;
      for (int a = 0; a < 3; ++a) {
        if (wrap_[a]) {
          origin_[a] = d.lo[a];
          extent_[a] = d.hi[a] - d.lo[a];
        } else {
          origin_[a] = g.lo[a] - h;
          extent_[a] = g.hi[a] - g.lo[a] + 2 * h;
        }
        const double n = std::floor(extent_[a] / h);
        n_[a] = n < 1 ? 1 : (n > 1e6 ? 1000000 : static_cast<int>(n));
        size_[a] = extent_[a] / n_[a];
        total *= static_cast<std::size_t>(n_[a]);
      }
      if (total <= max_cells) {
        head_.assign(total, -1);
        break;
      }
      h *= std::max(1.05, std::cbrt(static_cast<double>(total) / static_cast<double>(max_cells)));
    }
  }

  int index(const std::array<double, 3>& x, int a) const {
    const double f = std::floor((x[a] - origin_[a]) / size_[a]);
    if (!(f >= 0)) return 0;
    if (f >= n_[a] - 1) return n_[a] - 1;
    return static_cast<int>(f);
  }
  std::size_t flat(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(i);
  }

  void insert(int entry, const std::array<double, 3>& x) {
    if (static_cast<std::size_t>(entry) >= next_.size()) next_.resize(static_cast<std::size_t>(entry) + 1, -1);
    const std::size_t c = flat(index(x, 0), index(x, 1), index(x, 2));
    next_[static_cast<std::size_t>(entry)] = head_[c];
    head_[c] = entry;
  }

  // Calls f(entry) for the entries in the cells around x; stops and returns true when f returns true.
  template <class F>
  bool any_near(const std::array<double, 3>& x, F&& f) const {
    int cells[3][3];
    int count[3];
    for (int a = 0; a < 3; ++a) {
      const int i = index(x, a);
      count[a] = 0;
      if (wrap_[a] && n_[a] < 3) {
        for (int c = 0; c < n_[a]; ++c) cells[a][count[a]++] = c;
      } else {
        for (int o = -1; o <= 1; ++o) {
          int c = i + o;
          if (wrap_[a]) c = (c + n_[a]) % n_[a];
          else if (c < 0 || c >= n_[a]) continue;
          cells[a][count[a]++] = c;
        }
      }
    }
    for (int k = 0; k < count[2]; ++k)
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i)
          for (int e = head_[flat(cells[0][i], cells[1][j], cells[2][k])]; e >= 0; e = next_[static_cast<std::size_t>(e)])
            if (f(e)) return true;
    return false;
  }

 private:
  std::array<bool, 3> wrap_;
  std::array<double, 3> origin_{}, extent_{}, size_{};
  std::array<int, 3> n_{1, 1, 1};
  std::vector<int> head_, next_;
};

}  // namespace

double insertion_top_base(const std::vector<Sphere>& existing, const DomainBounds& domain) {
  if (existing.empty()) return domain.lo[2];
  double top = -1e300;
  for (const Sphere& s : existing) top = std::max(top, s.x[2] + s.r);
  return top;
}

std::vector<std::array<double, 3>> generate_positions(const RegionSpec& region, const std::vector<double>& radii,
                                                      const std::vector<Sphere>& existing,
                                                      const DomainBounds& domain, std::uint64_t seed,
                                                      double region_top_base) {
  const std::string at = where_str(region.where);
  for (int a = 0; a < 3; ++a)
    if (!(std::isfinite(domain.lo[a]) && std::isfinite(domain.hi[a]) && domain.hi[a] > domain.lo[a]))
      throw InputError(at + ": the domain needs finite hi > lo along " + kAxis[a] + " (got lo = " + num(domain.lo[a]) +
                       ", hi = " + num(domain.hi[a]) + ")");
  const Geometry g = make_geometry(region, domain, region_top_base, at);

  double rmax = 0, rmin = 1e300, new_volume = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(std::isfinite(radii[i]) && radii[i] > 0))
      throw InputError(at + ": particle " + std::to_string(i) + " has radius " + num(radii[i]) + " (expected > 0 m)");
    rmax = std::max(rmax, radii[i]);
    rmin = std::min(rmin, radii[i]);
    new_volume += sphere_volume(radii[i]);
  }
  for (std::size_t j = 0; j < existing.size(); ++j) {
    const Sphere& s = existing[j];
    if (!(std::isfinite(s.x[0]) && std::isfinite(s.x[1]) && std::isfinite(s.x[2]) && std::isfinite(s.r) && s.r > 0))
      throw InputError(at + ": existing particle " + std::to_string(j) + " at (" + num(s.x[0]) + ", " + num(s.x[1]) +
                       ", " + num(s.x[2]) + ") with radius " + num(s.r) +
                       " (expected a finite centre and a radius > 0 m)");
  }
  if (radii.empty()) return {};

  // (a) What cannot fit, before trying.
  const double dmax = 2 * rmax;
  const std::string sizes = rmin == rmax ? mm(dmax) + " mm" : mm(2 * rmin) + "–" + mm(dmax) + " mm";
  auto too_big = [&](const std::string& dimension, double length) {
    throw InputError(at + ": a particle of diameter " + mm(dmax) + " mm does not fit the region's " + dimension +
                     " of " + mm(length) + " mm");
  };
  if (g.cylinder) {
    if (dmax > 2 * g.radius) too_big("diameter (2 × radius)", 2 * g.radius);
  } else {
    const char* names[2] = {"width in x (x_hi − x_lo)", "depth in y (y_hi − y_lo)"};
    for (int a = 0; a < 2; ++a)
      if (dmax > g.hi[a] - g.lo[a])
        too_big(g.wrap[a] ? std::string("periodic length in ") + kAxis[a] : std::string(names[a]), g.hi[a] - g.lo[a]);
  }
  if (dmax > g.hi[2] - g.lo[2]) too_big("height (z_hi − z_lo)", g.hi[2] - g.lo[2]);

  double existing_inside = 0;
  int n_existing_inside = 0;
  for (const Sphere& s : existing)
    if (centre_in_region(wrap_into(s.x, domain), g)) {
      existing_inside += sphere_volume(s.r);
      ++n_existing_inside;
    }
  const double free_volume = g.volume - existing_inside;
  const double phi = free_volume > 0 ? new_volume / free_volume : 1e300;
  if (phi > kInsertionMaxPackingFraction) {
    std::string msg = at + ": " + std::to_string(radii.size()) + " particles of " + sizes +
                      " need a packing fraction of " + (phi < 100 ? fixed2(phi) : std::string("more than 1")) +
                      " in this region";
    if (n_existing_inside > 0)
      msg += " (besides the " + std::to_string(n_existing_inside) + " particles already in it)";
    msg += "; random insertion reaches about 0.38 — make the region taller or insert fewer particles";
    throw InputError(msg);
  }

  // Entries of the grid: the existing spheres (and their periodic images) that can touch a new one, then
  // the new spheres as they are placed.
  std::vector<std::array<double, 3>> px;
  std::vector<double> pr;
  double rmax_existing = 0;
  for (const Sphere& s : existing) {
    const std::array<double, 3> w = wrap_into(s.x, domain);
    int range[3];
    for (int a = 0; a < 3; ++a) range[a] = domain.periodic[a] && !g.wrap[a] ? 1 : 0;
    for (int kz = -range[2]; kz <= range[2]; ++kz)
      for (int ky = -range[1]; ky <= range[1]; ++ky)
        for (int kx = -range[0]; kx <= range[0]; ++kx) {
          const int k[3] = {kx, ky, kz};
          std::array<double, 3> x = w;
          bool near = true;
          for (int a = 0; a < 3 && near; ++a) {
            x[a] += k[a] * (domain.hi[a] - domain.lo[a]);
            const double reach = s.r + rmax;
            if (!g.wrap[a] && (x[a] < g.lo[a] - reach || x[a] > g.hi[a] + reach)) near = false;
          }
          if (!near) continue;
          px.push_back(x);
          pr.push_back(s.r);
          rmax_existing = std::max(rmax_existing, s.r);
        }
  }
  const std::size_t n_fixed = px.size();
  const std::size_t n_total = n_fixed + radii.size();
  const double cell = std::max(2 * rmax, rmax + rmax_existing) * (1 + 4 * kGap);  // touching, gap included
  const std::size_t max_cells = std::min<std::size_t>(std::size_t(1) << 26, std::max<std::size_t>(32768, 16 * n_total));
  Grid grid(g, domain, cell, max_cells);
  px.reserve(n_total);
  pr.reserve(n_total);
  for (std::size_t e = 0; e < n_fixed; ++e) grid.insert(static_cast<int>(e), px[e]);

  std::array<double, 3> length{};
  for (int a = 0; a < 3; ++a) length[a] = domain.hi[a] - domain.lo[a];
  auto overlaps = [&](const std::array<double, 3>& x, double r) {
    return grid.any_near(x, [&](int e) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        double d = x[a] - px[static_cast<std::size_t>(e)][a];
        if (g.wrap[a]) d -= length[a] * std::round(d / length[a]);
        d2 += d * d;
      }
      const double contact = (r + pr[static_cast<std::size_t>(e)]) * (1 + kGap);
      return d2 < contact * contact;
    });
  };

  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return radii[i] > radii[j]; });

  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
  auto along = [&](int a, double r) {
    if (g.wrap[a]) {
      const double x = g.lo[a] + uniform() * length[a];
      return x < g.hi[a] ? x : g.lo[a];
    }
    return g.lo[a] + r + uniform() * (g.hi[a] - g.lo[a] - 2 * r);
  };

  std::vector<std::array<double, 3>> out(radii.size());
  double placed_volume = 0;
  for (std::size_t n = 0; n < order.size(); ++n) {
    const std::size_t i = order[n];
    const double r = radii[i];
    bool placed = false;
    std::array<double, 3> x{};
    for (int attempt = 0; attempt < kInsertionMaxAttempts && !placed; ++attempt) {
      if (g.cylinder) {
        const double rho = (g.radius - r) * std::sqrt(uniform());
        const double th = 2 * kPi * uniform();
        x[0] = g.cx + rho * std::cos(th);
        x[1] = g.cy + rho * std::sin(th);
      } else {
        x[0] = along(0, r);
        x[1] = along(1, r);
      }
      x[2] = along(2, r);
      placed = !overlaps(x, r);
    }
    if (!placed)
      throw InputError(at + ": placed " + std::to_string(n) + " of " + std::to_string(radii.size()) + " particles of " +
                       sizes + "; the next (diameter " + mm(2 * r) + " mm) found no free place in " +
                       std::to_string(kInsertionMaxAttempts) + " random tries (packing fraction reached " +
                       fixed2(placed_volume / free_volume) + " of the " + fixed2(phi) +
                       " asked; random insertion jams near 0.38 and in practice stalls around 0.3) — make the "
                       "region taller or insert fewer particles");
    out[i] = x;
    px.push_back(x);
    pr.push_back(r);
    grid.insert(static_cast<int>(px.size() - 1), x);
    placed_volume += sphere_volume(r);
  }
  return out;
}

}  // namespace sievelab
