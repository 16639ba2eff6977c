#include "core/run/batch_world.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace sievelab {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require_same(bool same, const SceneSpec& s, const SceneSpec& first, const std::string& what) {
  if (!same)
    throw InputError("scene '" + s.name + "' (" + s.file + ") cannot share a batch with '" + first.name + "' (" +
                     first.file + "): its " + what + " differs (scenes of a batch share it)");
}

}  // namespace

BatchWorld make_batch_world(const std::vector<const SceneSpec*>& scenes) {
  if (scenes.empty()) throw InputError("a batch needs at least one scene");
  BatchWorld b;
  const SceneSpec& first = *scenes.front();
  const bool alone = scenes.size() == 1;
  double dt = 0, skin = 0;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const SceneSpec& s = *scenes[k];
    require_same(s.lo == first.lo && s.hi == first.hi && s.periodic == first.periodic, s, first, "domain");
    require_same(s.gravity == first.gravity, s, first, "gravity");
    require_same(s.lock_rotation == first.lock_rotation, s, first, "rotation lock");
    require_same(s.outputs.observer_interval == first.outputs.observer_interval, s, first, "observer interval");
    require_same(s.duration == first.duration, s, first, "duration");
    b.built.push_back(build_scene(s));
    const BuiltScene& one = b.built.back();
    if (k == 0) {
      b.system.set_box(s.lo, s.hi, s.periodic);
      b.system.gravity = s.gravity;
      b.options = one.options;
    }
    // materials: scene k's block, its pair laws inside the block (other blocks never meet it)
    const int offset = b.system.materials.size();
    b.material_offset.push_back(offset);
    const MaterialTable& m = one.system.materials;
    for (int a = 0; a < m.size(); ++a) b.system.materials.add(m.material(a));
    for (int a = 0; a < m.size(); ++a)
      for (int c = 0; c < m.size(); ++c) b.system.materials.set_pair(offset + a, offset + c, m.law(a, c));
    for (Wall w : one.system.walls) {
      w.material += offset;
      if (!alone) w.scene_id = static_cast<int>(k);
      b.system.add_wall(w);
    }
    b.sink_offset.push_back(static_cast<int>(b.sinks.size()));
    for (Sink sk : one.sinks) {
      if (!alone) sk.scene_id = static_cast<int>(k);
      b.sinks.push_back(sk);
    }
    const SimOptions& o = one.options;
    const double own_dt = o.dt > 0 ? o.dt : o.dt_rule;
    dt = k == 0 ? own_dt : std::min(dt, own_dt);
    skin = std::max(skin, o.skin);
    b.options.r_max = std::max(b.options.r_max, o.r_max);
    b.options.dt_rule = std::min(b.options.dt_rule, o.dt_rule);
    b.options.force_dt = b.options.force_dt || o.force_dt;
    if (o.precision == Precision::Double) b.options.precision = Precision::Double;  // one kernel: FP64 if any asks
    b.options.max_overlap_ratio = std::max(b.options.max_overlap_ratio, o.max_overlap_ratio);
    if (o.rebuild_join >= 0)  // the smallest one a scene sets; the backend's default where none does
      b.options.rebuild_join = b.options.rebuild_join < 0 ? o.rebuild_join : std::min(b.options.rebuild_join, o.rebuild_join);
  }
  if (!alone) {
    b.options.dt = dt;
    b.options.skin = skin;
  }
  return b;
}

int SceneTags::add(int global_tag) {
  const int local = static_cast<int>(global_.size());
  global_.push_back(global_tag);
  local_[global_tag] = local;
  return local;
}

void SceneTags::truncate(int n) {
  while (static_cast<int>(global_.size()) > n) {
    local_.erase(global_.back());
    global_.pop_back();
  }
}

int SceneTags::local(int global_tag) const {
  const auto it = local_.find(global_tag);
  return it == local_.end() ? -1 : it->second;
}

std::vector<HostSnapshot> split_by_scene(const HostSnapshot& world, const std::vector<const SceneTags*>& tags) {
  std::vector<HostSnapshot> views(tags.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const int k = world.scene_id[i];
    if (k < 0 || k >= static_cast<int>(views.size())) continue;
    HostSnapshot& v = views[k];
    v.x.push_back(world.x[i]);
    v.v.push_back(world.v[i]);
    v.w.push_back(world.w[i]);
    v.force.push_back(world.force[i]);
    v.torque.push_back(world.torque[i]);
    v.radius.push_back(world.radius[i]);
    v.mass.push_back(world.mass[i]);
    v.class_id.push_back(world.class_id[i]);
    v.scene_id.push_back(0);
    v.tag.push_back(tags[k]->local(world.tag[i]));
  }
  return views;
}

void append_pending(HostSnapshot& view, const std::vector<ParticleSpec>& ps, int first_local_tag, const Box& box,
                    const MaterialTable& materials) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const ParticleSpec& p = ps[i];
    std::array<double, 3> x;
    for (int a = 0; a < 3; ++a) x[a] = box.wrap(a, p.x[a]);  // as Simulation::add_particles stores it
    view.x.push_back(x);
    view.v.push_back(p.v);
    view.w.push_back(p.w);
    view.force.push_back({0, 0, 0});
    view.torque.push_back({0, 0, 0});
    view.radius.push_back(p.radius);
    view.mass.push_back(materials.material(p.material).density * 4.0 / 3.0 * kPi * p.radius * p.radius * p.radius);
    view.class_id.push_back(p.class_id);
    view.scene_id.push_back(0);
    view.tag.push_back(first_local_tag + static_cast<int>(i));
  }
}

double kinetic_energy(const HostSnapshot& h) {
  double e = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec3 v{h.v[i][0], h.v[i][1], h.v[i][2]}, w{h.w[i][0], h.w[i][1], h.w[i][2]};
    e += sphere_kinetic_energy(h.mass[i], sphere_inertia(h.mass[i], h.radius[i]), v, w);
  }
  return e;
}

}  // namespace sievelab
