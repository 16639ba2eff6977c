#include "core/format_number.hpp"
#include "core/system.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab {

namespace {
std::string num(double v) { return format_number(v, 10); }
Vec3 to_vec(std::array<double, 3> a) { return {a[0], a[1], a[2]}; }
Vec3 unit(std::array<double, 3> a, const char* what) {
  const Vec3 v = to_vec(a);
  const double l = std::sqrt(dot(v, v));
  if (!(l > 0) || !std::isfinite(l)) throw InputError(std::string(what) + " must be a non-zero finite vector");
  return (1.0 / l) * v;
}
bool finite3(std::array<double, 3> a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }
}  // namespace

void SystemSpec::set_box(std::array<double, 3> lo, std::array<double, 3> hi, std::array<bool, 3> periodic) {
  for (int a = 0; a < 3; ++a) {
    if (!(hi[a] > lo[a]) || !std::isfinite(lo[a]) || !std::isfinite(hi[a]))
      throw InputError("box: axis " + std::string(1, "xyz"[a]) + " needs hi > lo (got lo = " + num(lo[a]) +
                       ", hi = " + num(hi[a]) + ")");
    box.lo[a] = lo[a];
    box.hi[a] = hi[a];
    box.periodic[a] = periodic[a] ? 1 : 0;
  }
}

void validate_particle(const ParticleSpec& p, const MaterialTable& materials, const std::string& who) {
  if (!std::isfinite(p.radius) || p.radius <= 0)
    throw InputError(who + "radius = " + num(p.radius) + " must be > 0 (m)");
  if (p.material < 0 || p.material >= materials.size())
    throw InputError(who + "material index " + std::to_string(p.material) + " is not defined");
  if (!finite3(p.x) || !finite3(p.v) || !finite3(p.w)) throw InputError(who + "position and velocities must be finite");
  if (p.scene_id < 0) throw InputError(who + "scene_id must be >= 0");
  if (p.class_id < 0 || p.class_id >= kMaxClasses)
    throw InputError(who + "class_id = " + std::to_string(p.class_id) + " must be in [0, " +
                     std::to_string(kMaxClasses) + ")");
}

int SystemSpec::add_particle(const ParticleSpec& p) {
  validate_particle(p, materials, "particle " + std::to_string(particles.size()) + ": ");
  particles.push_back(p);
  return static_cast<int>(particles.size()) - 1;
}

int SystemSpec::add_wall(const Wall& w) {
  const std::string who = "wall " + std::to_string(walls.size()) + ": ";
  if (w.material < 0 || w.material >= materials.size())
    throw InputError(who + "material index " + std::to_string(w.material) + " is not defined");
  if (w.type == static_cast<int>(WallType::Rectangle) && !(w.half_u > 0 && w.half_w > 0))
    throw InputError(who + "rectangle half-lengths must be > 0");
  if (w.type == static_cast<int>(WallType::CylinderInside) && !(w.radius > 0))
    throw InputError(who + "cylinder radius = " + num(w.radius) + " must be > 0");
  if (w.type == static_cast<int>(WallType::Deck)) {
    const DeckGeometry& g = w.deck;
    if (!(g.length > 0 && g.thickness > 0 && g.aperture_a > 0 && g.aperture_s > 0 && g.bar > 0))
      throw InputError(who + "deck length, thickness, apertures and bar must be > 0");
  }
  if (!(w.amplitude >= 0) || !(w.frequency >= 0) || !std::isfinite(w.amplitude) || !std::isfinite(w.frequency) ||
      !(w.amplitude2 >= 0) || !std::isfinite(w.amplitude2) || !std::isfinite(w.phase2))
    throw InputError(who + "vibration amplitudes, frequency and phase must be finite, amplitudes and frequency >= 0");
  walls.push_back(w);
  return static_cast<int>(walls.size()) - 1;
}

Wall plane_wall(std::array<double, 3> point, std::array<double, 3> normal, int material) {
  Wall w;
  w.type = static_cast<int>(WallType::Plane);
  w.p = to_vec(point);
  w.n = unit(normal, "plane normal");
  w.material = material;
  return w;
}

Wall rectangle_wall(std::array<double, 3> centre, std::array<double, 3> u, double half_u, std::array<double, 3> w_axis,
                    double half_w, int material) {
  Wall w;
  w.type = static_cast<int>(WallType::Rectangle);
  w.p = to_vec(centre);
  w.u = unit(u, "rectangle axis u");
  w.w = unit(w_axis, "rectangle axis w");
  if (std::fabs(dot(w.u, w.w)) > 1e-9) throw InputError("rectangle axes u and w must be perpendicular");
  w.n = cross(w.u, w.w);
  w.half_u = half_u;
  w.half_w = half_w;
  w.material = material;
  return w;
}

Wall cylinder_inside_wall(std::array<double, 3> axis_point, std::array<double, 3> axis, double radius, int material) {
  Wall w;
  w.type = static_cast<int>(WallType::CylinderInside);
  w.p = to_vec(axis_point);
  w.n = unit(axis, "cylinder axis");
  w.radius = radius;
  w.material = material;
  return w;
}

Wall deck_wall(const DeckGeometry& g, int material) {
  Wall w;
  w.type = static_cast<int>(WallType::Deck);
  w.deck = g;
  w.p = {g.origin[0], g.origin[1], g.origin[2]};
  w.u = {1, 0, 0};
  w.w = {0, g.cos_t, -g.sin_t};
  w.n = {0, g.sin_t, g.cos_t};
  w.material = material;
  return w;
}

void set_vibration(Wall& wall, double amplitude, double frequency, std::array<double, 3> dir, double start_time) {
  wall.amplitude = amplitude;
  wall.frequency = frequency;
  wall.dir = unit(dir, "vibration direction");
  wall.start_time = start_time;
}

void set_second_vibration(Wall& wall, double amplitude, std::array<double, 3> dir, double phase) {
  wall.amplitude2 = amplitude;
  wall.dir2 = unit(dir, "second vibration direction");
  wall.phase2 = phase;
}

}  // namespace sievelab
