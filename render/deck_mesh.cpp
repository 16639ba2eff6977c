#include "render/deck_mesh.hpp"

#ifdef SIEVELAB_RENDER_HAS_DECK
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace sievelab::render {
namespace {

struct Frame {
  const DeckGeometry& g;
  Vec3d offset;
  Vec3d world(double a, double s, double h) const {
    double dx, dy, dz;
    g.to_world(a, s, h, dx, dy, dz);
    return {g.origin[0] + dx + offset[0], g.origin[1] + dy + offset[1], g.origin[2] + dz + offset[2]};
  }
  Vec3d dir(double a, double s, double h) const {
    double dx, dy, dz;
    g.to_world(a, s, h, dx, dy, dz);
    return {dx, dy, dz};
  }
};

std::array<float, 3> f3(const Vec3d& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// A rectangle in the (a, s) plane at height h, front face towards +h (up = true) or -h.
void face(std::vector<Vertex>& out, const Frame& f, double a0, double a1, double s0, double s1, double h, bool up,
          const Rgb& c) {
  if (a1 <= a0 || s1 <= s0) return;
  const Vec3d n = f.dir(0, 0, up ? 1 : -1);
  Vec3d p[4] = {f.world(a0, s0, h), f.world(a1, s0, h), f.world(a1, s1, h), f.world(a0, s1, h)};
  // (a, s, h) is right-handed, so a then s winds counter-clockwise seen from +h.
  const int up_order[6] = {0, 1, 2, 0, 2, 3}, down_order[6] = {0, 2, 1, 0, 3, 2};
  for (int k : up ? up_order : down_order) out.push_back({f3(p[k]), f3(n), c});
}

// A wall of an aperture: the quad between two (a, s) points from h = -thickness to 0, front face `n`.
void side(std::vector<Vertex>& out, const Frame& f, double a0, double s0, double a1, double s1, const Vec3d& n_local,
          const Rgb& c) {
  const double t = f.g.thickness;
  const Vec3d p[4] = {f.world(a0, s0, -t), f.world(a1, s1, -t), f.world(a1, s1, 0), f.world(a0, s0, 0)};
  const Vec3d n = f.dir(n_local[0], n_local[1], n_local[2]);
  // Wind counter-clockwise as seen from the side n points to.
  const Vec3d e1{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]}, e2{p[3][0] - p[0][0], p[3][1] - p[0][1], p[3][2] - p[0][2]};
  const Vec3d cr{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const bool ccw = cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2] > 0;
  const int a[6] = {0, 1, 2, 0, 2, 3}, b[6] = {0, 2, 1, 0, 3, 2};
  for (int k : ccw ? a : b) out.push_back({f3(p[k]), f3(n), c});
}

double num(const std::string& name, const nlohmann::json& d, const char* key, double fallback, bool required) {
  if (!d.contains(key)) {
    if (required) throw InputError("deck '" + name + "': no " + key);
    return fallback;
  }
  if (!d[key].is_number()) throw InputError("deck '" + name + "': " + key + " is not a number");
  return d[key].get<double>();
}

}  // namespace

void add_deck(std::vector<Vertex>& out, const DeckGeometry& g, double a_lo, double a_hi, const Vec3d& offset,
              const Rgb& c) {
  const Frame f{g, offset};
  const double t = g.thickness, ps = g.pitch_s(), pa = g.pitch_a();
  // Along s: solid bands before, between and after the rows of apertures, full width.
  double s = 0;
  for (int row = 0; row <= g.rows; ++row) {
    const double s_end = row < g.rows ? g.first_s + row * ps : g.length;
    for (double h : {0.0, -t}) face(out, f, a_lo, a_hi, s, s_end, h, h == 0.0, c);
    if (row == g.rows) break;
    const double r0 = s_end, r1 = s_end + g.aperture_s;
    // Across a row: the bars between apertures (holes at [bar/2, bar/2 + aperture_a] + k pitch_a).
    const long k0 = static_cast<long>(std::floor((a_lo - 0.5 * g.bar) / pa)) - 1;
    const long k1 = static_cast<long>(std::ceil((a_hi - 0.5 * g.bar) / pa)) + 1;
    double a = a_lo;
    for (long k = k0; k <= k1; ++k) {
      const double h0 = 0.5 * g.bar + k * pa, h1 = h0 + g.aperture_a;
      if (h1 <= a_lo || h0 >= a_hi) continue;
      const double c0 = std::max(h0, a_lo), c1 = std::min(h1, a_hi);
      for (double h : {0.0, -t}) face(out, f, a, c0, r0, r1, h, h == 0.0, c);
      // The aperture's walls, facing into the hole.
      side(out, f, c0, r0, c1, r0, {0, 1, 0}, c);
      side(out, f, c0, r1, c1, r1, {0, -1, 0}, c);
      if (h0 >= a_lo) side(out, f, h0, r0, h0, r1, {1, 0, 0}, c);
      if (h1 <= a_hi) side(out, f, h1, r0, h1, r1, {-1, 0, 0}, c);
      a = c1;
    }
    for (double h : {0.0, -t}) face(out, f, a, a_hi, r0, r1, h, h == 0.0, c);
    s = r1;
  }
}

DeckGeometry deck_from_json(const std::string& name, const nlohmann::json& d) {
  if (!d.contains("origin") || !d["origin"].is_array() || d["origin"].size() != 3)
    throw InputError("deck '" + name + "': origin is not a vector of 3 numbers");
  if (!d.contains("aperture") || !d["aperture"].is_array() || d["aperture"].size() != 2)
    throw InputError("deck '" + name + "': aperture is not 2 numbers (across, along)");
  const double origin[3] = {d["origin"][0].get<double>(), d["origin"][1].get<double>(), d["origin"][2].get<double>()};
  const double incl = num(name, d, "inclination_deg", 0, false) * M_PI / 180;
  return make_deck_geometry(origin, incl, num(name, d, "length", 0, true), num(name, d, "thickness", 0, true),
                            d["aperture"][0].get<double>(), d["aperture"][1].get<double>(), num(name, d, "bar", 0, true));
}

Vec3d deck_offset(const DeckGeometry& g, const nlohmann::json& d, double t) {
  if (!d.contains("vibration")) return {0, 0, 0};
  const nlohmann::json& v = d["vibration"];
  const double start = v.value("start", 0.0), f = v.value("frequency", 0.0), a = v.value("amplitude", 0.0);
  if (t < start || f <= 0) return {0, 0, 0};
  const double along = v.value("amplitude_along", a), normal = v.value("amplitude_normal", a);
  const double ph = 2 * M_PI * f * (t - start), lead = v.value("phase_deg", 0.0) * M_PI / 180;
  const double ua = along * std::sin(ph), un = normal * std::sin(ph + lead);
  // e_s = (0, cos, -sin), e_n = (0, sin, cos) (deck_geometry.hpp)
  return {0, ua * g.cos_t + un * g.sin_t, -ua * g.sin_t + un * g.cos_t};
}

}  // namespace sievelab::render
#endif
