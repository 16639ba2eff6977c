#include "render/snapshot_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "render/colormap.hpp"
#include "render/deck_mesh.hpp"
#include "render/wall_mesh.hpp"

namespace sievelab::render {
namespace {

const Rgb kWallColor{0.72f, 0.74f, 0.78f};
const Rgb kBoxColor{0.45f, 0.45f, 0.45f};
const Rgb kDeckColor{0.50f, 0.53f, 0.58f};

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// The per-particle values of a field, and its unit.
std::vector<double> field_values(const ParticleFrame& f, const std::string& by, std::string& unit) {
  std::vector<double> v(f.size());
  const auto need = [&](const std::vector<std::array<double, 3>>& data, const char* what) {
    if (data.size() != f.size()) throw InputError(std::string("cannot colour by ") + by + ": the snapshot stores no " + what);
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (by == "speed") {
      need(f.velocity, "velocity");
      v[i] = norm(f.velocity[i]);
      unit = "m/s";
    } else if (by == "radius") {
      v[i] = f.radius[i];
      unit = "m";
    } else if (by == "height") {
      v[i] = f.position[i][2];
      unit = "m";
    } else if (by == "force") {
      need(f.force, "force");
      v[i] = norm(f.force[i]);
      unit = "N";
    } else if (by == "spin") {
      need(f.omega, "angular velocity");
      v[i] = norm(f.omega[i]);
      unit = "1/s";
    } else if (by == "id") {
      v[i] = f.id[i];
      unit = "";
    } else {
      throw InputError("cannot colour by '" + by + "' (known: class, speed, radius, height, force, spin, id)");
    }
  }
  return v;
}

Vec3d vec3(const nlohmann::json& j, const std::string& wall, const char* key) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3)
    throw InputError("wall '" + wall + "': " + key + " is not a vector of 3 numbers");
  return {j[key][0].get<double>(), j[key][1].get<double>(), j[key][2].get<double>()};
}

double number(const nlohmann::json& j, const std::string& wall, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) throw InputError("wall '" + wall + "': " + key + " is not a number");
  return j[key].get<double>();
}

// Displacement of a vibrating wall at time t: A sin(2 pi f (t - start)) along its axis, from `start` on
// (docs/scene-format.md).
Vec3d vibration_offset(const nlohmann::json& wall, double t) {
  if (!wall.contains("vibration")) return {0, 0, 0};
  const nlohmann::json& v = wall["vibration"];
  const double start = v.value("start", 0.0);
  if (t < start) return {0, 0, 0};
  const double s = v.value("amplitude", 0.0) * std::sin(2 * M_PI * v.value("frequency", 0.0) * (t - start));
  Vec3d axis{0, 0, 1};
  if (v.contains("axis")) axis = vec3(v, "vibration", "axis");
  const double n = norm(axis);
  return {s * axis[0] / n, s * axis[1] / n, s * axis[2] / n};
}

Vec3d shifted(const Vec3d& p, const Vec3d& d) { return {p[0] + d[0], p[1] + d[1], p[2] + d[2]}; }

void add_walls(DrawList& list, const nlohmann::json& walls, const Bounds& box, double t) {
  for (const auto& [name, w] : walls.items()) {
    const std::string type = w.value("type", "");
    const Vec3d d = vibration_offset(w, t);
    if (type == "plane") {
      add_plane(list.triangles, shifted(vec3(w, name, "point"), d), vec3(w, name, "normal"), box, kWallColor);
    } else if (type == "rectangle") {
      add_rectangle(list.triangles, shifted(vec3(w, name, "centre"), d), vec3(w, name, "u"), vec3(w, name, "w"),
                    number(w, name, "half_u"), number(w, name, "half_w"), kWallColor);
    } else if (type == "cylinder") {
      const Vec3d p = shifted(vec3(w, name, "axis_point"), d), axis = vec3(w, name, "axis");
      const double n = norm(axis);
      double t0 = 1e300, t1 = -1e300;
      if (w.contains("axial_range")) {
        t0 = w["axial_range"][0].get<double>();
        t1 = w["axial_range"][1].get<double>();
      } else {  // unbounded: the extent of the box along the axis
        for (int i = 0; i < 8; ++i) {
          const Vec3d c{(i & 1) ? box.hi[0] : box.lo[0], (i & 2) ? box.hi[1] : box.lo[1], (i & 4) ? box.hi[2] : box.lo[2]};
          const double s = ((c[0] - p[0]) * axis[0] + (c[1] - p[1]) * axis[1] + (c[2] - p[2]) * axis[2]) / n;
          t0 = std::min(t0, s);
          t1 = std::max(t1, s);
        }
      }
      add_cylinder(list.triangles, p, axis, number(w, name, "radius"), t0, t1, kWallColor);
    } else {
      throw InputError("wall '" + name + "': unknown type '" + type + "'");
    }
  }
}

}  // namespace

std::vector<std::string> color_fields() { return {"class", "speed", "radius", "height", "force", "spin", "id"}; }

SnapshotDrawing draw_snapshot(const ParticleFrame& f, const nlohmann::json& parameters, const ColorSpec& color,
                              bool box_lines) {
  SnapshotDrawing d;
  d.bounds = {f.box_lo, f.box_hi};
  d.list.spheres.resize(f.size());
  if (color.range && !(color.range->second > color.range->first))
    throw InputError("colour range: the upper end must exceed the lower");
  const ColorMap map = ColorMap::named(color.map);
  std::vector<double> values;
  if (color.by != "class") {
    values = field_values(f, color.by, d.unit);
    double lo = 0, hi = 1;
    if (color.range) {
      std::tie(lo, hi) = *color.range;
    } else if (!values.empty()) {
      lo = color.by == "speed" ? 0.0 : *std::min_element(values.begin(), values.end());
      hi = *std::max_element(values.begin(), values.end());
      if (!(hi > lo)) hi = lo + 1;
    }
    d.range = {lo, hi};
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    SphereItem& s = d.list.spheres[i];
    for (int a = 0; a < 3; ++a) s.centre[a] = static_cast<float>(f.position[i][a]);
    s.radius = static_cast<float>(f.radius[i]);
    s.color = values.empty() ? class_color(f.class_id[i]) : map((values[i] - d.range.first) / (d.range.second - d.range.first));
  }
  d.particle_bounds = d.bounds;
  if (f.size() > 0) {
    d.particle_bounds = {{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
    for (std::size_t i = 0; i < f.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        d.particle_bounds.lo[a] = std::min(d.particle_bounds.lo[a], f.position[i][a] - f.radius[i]);
        d.particle_bounds.hi[a] = std::max(d.particle_bounds.hi[a], f.position[i][a] + f.radius[i]);
      }
  }
  if (parameters.is_object() && parameters.contains("walls")) add_walls(d.list, parameters["walls"], d.bounds, f.time);
  if (parameters.is_object() && parameters.contains("deck")) {
#ifdef SIEVELAB_RENDER_HAS_DECK
    for (const auto& [name, deck] : parameters["deck"].items()) {
      const DeckGeometry g = deck_from_json(name, deck);
      add_deck(d.list.triangles, g, d.bounds.lo[0], d.bounds.hi[0], deck_offset(g, deck, f.time), kDeckColor);
    }
#else
    d.warnings.push_back("this build has no deck geometry (core/screen/deck_geometry.hpp): decks not drawn");
#endif
  }
  if (box_lines) add_box_lines(d.list.lines, d.bounds, kBoxColor);
  return d;
}

}  // namespace sievelab::render
