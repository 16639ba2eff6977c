#include "core/run/scene_build.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/errors.hpp"

namespace sievelab {

namespace {

DampingLaw damping_law(const PairSpec& p) {
  if (p.damping == "tsuji") return DampingLaw::Tsuji;
  if (p.damping == "viscous") return DampingLaw::Brilliantov;  // Eq. 4.3, γn in s
  throw InputError(p.where.str() + ": damping '" + p.damping + "' is not tsuji or viscous");
}

PairLaw pair_law(const PairSpec& p) { return {damping_law(p), p.gamma_n, p.mu_s, p.mu_r}; }

unsigned class_mask(const SceneSpec& scene, const std::vector<std::string>& classes, const SourceRef& where) {
  if (classes.empty()) return ~0u;
  unsigned mask = 0;
  for (const auto& c : classes) {
    const int id = scene.class_index(c);
    if (id < 0) throw InputError(where.str() + ": unknown class '" + c + "'");
    mask |= 1u << id;
  }
  return mask;
}

Wall make_wall(const SceneSpec& scene, const WallSpec& w, int material) {
  Wall wall;
  if (w.type == "plane") {
    wall = plane_wall(w.point, w.normal, material);
  } else if (w.type == "rectangle") {
    wall = rectangle_wall(w.centre, w.u, w.half_u, w.w, w.half_w, material);
  } else if (w.type == "cylinder") {
    wall = cylinder_inside_wall(w.axis_point, w.axis, w.radius, material);
    wall.axial_min = w.axial_min;
    wall.axial_max = w.axial_max;
  } else {
    throw InputError(w.where.str() + ": wall type '" + w.type + "' is not plane, rectangle or cylinder");
  }
  if (w.vibration.amplitude > 0)
    set_vibration(wall, w.vibration.amplitude, w.vibration.frequency, w.vibration.axis, w.vibration.start);
  wall.class_mask = class_mask(scene, w.classes, w.where);
  return wall;
}

// The deck of chapter 4.2.1.2 as a wall; its vibration along e_s and e_n (DeckVibrationSpec).
Wall make_deck(const DeckSpec& d, int material) {
  const double origin[3] = {d.origin[0], d.origin[1], d.origin[2]};
  const DeckGeometry g =
      make_deck_geometry(origin, d.inclination, d.length, d.thickness, d.aperture[0], d.aperture[1], d.bar);
  Wall wall = deck_wall(g, material);
  const DeckVibrationSpec& v = d.vibration;
  if (v.frequency > 0 && (v.amplitude_along > 0 || v.amplitude_normal > 0)) {
    set_vibration(wall, v.amplitude_along, v.frequency, {0, g.cos_t, -g.sin_t}, v.start);
    set_second_vibration(wall, v.amplitude_normal, {0, g.sin_t, g.cos_t}, v.phase);
  }
  return wall;
}

}  // namespace

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<double> draw_radii(const ClassSpec& cls, int n, std::mt19937_64& rng) {
  std::vector<double> radii(n, 0.5 * cls.diameter_min);
  if (cls.diameter_max > cls.diameter_min)
    for (auto& r : radii) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // uniform [0, 1), portable
      r = 0.5 * (cls.diameter_min + u * (cls.diameter_max - cls.diameter_min));
    }
  return radii;
}

double class_time_step_rule(const SceneSpec& scene, const MaterialTable& materials) {
  SystemSpec probe;  // one particle of the smallest diameter of every class
  probe.materials = materials;
  for (const auto& c : scene.classes) {
    ParticleSpec p;
    p.radius = 0.5 * c.diameter_min;
    p.material = scene.material_index(c.material);
    probe.particles.push_back(p);
  }
  return time_step_rule(probe);
}

BuiltScene build_scene(const SceneSpec& scene) {
  BuiltScene b;
  SystemSpec& s = b.system;
  s.set_box(scene.lo, scene.hi, scene.periodic);
  s.gravity = scene.gravity;
  for (const auto& m : scene.materials) s.materials.add({m.name, m.density, m.youngs_modulus, m.poisson});
  s.materials.set_default(pair_law(scene.default_pair));
  for (const auto& p : scene.pairs) s.materials.set_pair(scene.material_index(p.a), scene.material_index(p.b), pair_law(p));
  if (static_cast<int>(scene.classes.size()) > kMaxClasses)
    throw InputError(scene.file + ": " + std::to_string(scene.classes.size()) + " classes; at most " +
                     std::to_string(kMaxClasses) + " are supported");
  for (const auto& w : scene.walls) s.add_wall(make_wall(scene, w, scene.material_index(w.material)));
  for (const auto& d : scene.decks) b.deck_walls.push_back(s.add_wall(make_deck(d, scene.material_index(d.material))));
  for (std::size_t k = 0; k < scene.walls.size(); ++k)  // walls that move with a deck take its vibration
    for (std::size_t d = 0; d < scene.decks.size(); ++d)
      if (scene.walls[k].moves_with == scene.decks[d].name) {
        const Wall& deck = s.walls[b.deck_walls[d]];
        Wall& w = s.walls[k];
        w.amplitude = deck.amplitude, w.frequency = deck.frequency, w.start_time = deck.start_time, w.dir = deck.dir;
        w.amplitude2 = deck.amplitude2, w.phase2 = deck.phase2, w.dir2 = deck.dir2;
      }
  for (const auto& k : scene.sinks) {
    Sink sink;
    sink.axis = k.axis;
    sink.below = k.below;
    sink.above = k.above;
    sink.class_mask = class_mask(scene, k.classes, k.where);
    for (std::size_t d = 0; d < scene.decks.size(); ++d)
      if (scene.decks[d].name == k.deck) {
        sink.in_deck_frame = true;
        sink.deck = s.walls[b.deck_walls[d]].deck;
      }
    b.sinks.push_back(sink);
  }
  SimOptions& o = b.options;
  o.dt = scene.dt;
  o.force_dt = scene.force_dt;
  o.skin = scene.skin;
  o.lock_rotation = scene.lock_rotation;
  o.max_overlap_ratio = scene.max_overlap;
  o.rebuild_join = scene.rebuild_join;
  o.reductions_as_for = scene.reductions_as_for;
  o.precision = scene.mixed_precision ? Precision::Mixed : Precision::Double;
  for (const auto& c : scene.classes) o.r_max = std::max(o.r_max, 0.5 * c.diameter_max);
  o.dt_rule = class_time_step_rule(scene, s.materials);
  return b;
}

std::vector<ParticleSpec> insertion_particles(const SceneSpec& scene, int index, const HostSnapshot& present) {
  const InsertSpec& ins = scene.inserts.at(index);
  const int cid = scene.class_index(ins.class_name);
  if (cid < 0) throw InputError(ins.where.str() + ": unknown class '" + ins.class_name + "'");
  const ClassSpec& cls = scene.classes[cid];
  const int count = ins.count > 0 ? ins.count : cls.count;
  std::mt19937_64 rng(derived_seed(scene.seed, static_cast<std::uint64_t>(index)));
  const std::vector<double> radii = draw_radii(cls, count, rng);
  std::vector<Sphere> existing(present.size());
  for (std::size_t i = 0; i < present.size(); ++i) existing[i] = {present.x[i], present.radius[i]};
  DomainBounds domain{scene.lo, scene.hi, scene.periodic};
  const double base = insertion_top_base(existing, domain);
  const auto xs = generate_positions(ins.region, radii, existing, domain, rng(), base);
  std::vector<ParticleSpec> out(count);
  for (int i = 0; i < count; ++i) {
    out[i].x = xs[i];
    out[i].v = ins.velocity;
    out[i].radius = radii[i];
    out[i].material = scene.material_index(cls.material);
    out[i].class_id = cid;
  }
  return out;
}

}  // namespace sievelab
