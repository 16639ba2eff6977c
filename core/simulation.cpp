#include "core/format_number.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "kokkos_kernels/contact_history.hpp"
#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/pair_forces_chunked.hpp"
#include "kokkos_kernels/reduce_to_device.hpp"
#include "kokkos_kernels/walls.hpp"

namespace sievelab {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) { return format_number(v, 6); }

// Calls run(Tag<a, b>{}) for the run-time flags a and b (LAMMPS-style dispatch to a compile-time variant).
template <template <bool, bool> class Tag, class Run>
void with_tag_2(bool a, bool b, const Run& run) {
  if (a && b) run(Tag<true, true>{});
  else if (a) run(Tag<true, false>{});
  else if (b) run(Tag<false, true>{});
  else run(Tag<false, false>{});
}

// Launches `kernel` over [0, np) with the tag chosen from two run-time flags (LAMMPS-style dispatch).
// The largest overlap ratio goes into `out`, a scalar in device memory, so that the launch does not wait
// for the kernel (the step reads it back with its one host synchronisation).
// On CUDA, min_blocks > 0 launches with Kokkos::LaunchBounds<256, min_blocks> (SimOptions::pair_min_blocks:
// ncu finds the FP64 pair kernel register-bound at one 256-thread block per SM, docs/precision.md).
// as_for_above ≥ 0: a parallel_for that puts into `out` only a value above it (max_to_device;
// SimOptions::reductions_as_for).
template <class Kernel, template <bool, bool> class Tag>
void reduce_max_2(const char* name, const Kernel& k, int np, bool a, bool b, const DeviceScalar& out,
                  int min_blocks = 0, double as_for_above = -1) {
  auto run = [&](auto tag) {
    using T = decltype(tag);
    // Host threads: a static schedule. Contributions to partners go into per-thread copies of the force
    // arrays (the duplicated ScatterView), so a row's contributions must land in the same thread's copy in
    // every run for the copies to sum to the same bits: a dynamic schedule hands the rows to whichever
    // thread is free and made OpenMP runs differ in the last bits from 4 threads on (tests/dem/
    // test_kick_drift.cpp). The static split balances less well (the rows are sorted by cell, the dense bed at
    // one end), but this path is the fallback for lists that allow neither regions nor blocks
    // (Simulation::use_pair_blocks), where it costs little (SimOptions::pair_blocks). GPUs ignore it.
    using Schedule = Kokkos::Schedule<Kokkos::Static>;
    (void)min_blocks;  // host backends: no launch bounds
#ifdef KOKKOS_ENABLE_CUDA
    if (min_blocks == 2) {
      max_to_device(name, Kokkos::RangePolicy<ExecSpace, T, Schedule, Kokkos::LaunchBounds<256, 2>>(0, np), k, out, as_for_above);
      return;
    }
    if (min_blocks == 4) {
      max_to_device(name, Kokkos::RangePolicy<ExecSpace, T, Schedule, Kokkos::LaunchBounds<256, 4>>(0, np), k, out, as_for_above);
      return;
    }
#endif
    max_to_device(name, Kokkos::RangePolicy<ExecSpace, T, Schedule>(0, np), k, out, as_for_above);
  };
  with_tag_2<Tag>(a, b, run);
}

template <class Kernel>
void reduce_max_walls(const Kernel& k, int np, bool f, bool r, bool m, const DeviceScalar& out, double as_for_above) {
  auto run = [&](auto tag) {
    using T = decltype(tag);
    max_to_device("sievelab::wall_forces", Kokkos::RangePolicy<ExecSpace, T>(0, np), k, out, as_for_above);
  };
  if (m) {
    if (f && r) run(TagWall<true, true, true>{});
    else if (f) run(TagWall<true, false, true>{});
    else if (r) run(TagWall<false, true, true>{});
    else run(TagWall<false, false, true>{});
  } else {
    if (f && r) run(TagWall<true, true, false>{});
    else if (f) run(TagWall<true, false, false>{});
    else if (r) run(TagWall<false, true, false>{});
    else run(TagWall<false, false, false>{});
  }
}

// Zeroes the step's flags on the device (a free function: CUDA lambdas cannot live in private member
// functions).
void zero_step_flags(const View<StepFlags>& flags) {
  Kokkos::parallel_for(
      "sievelab::zero_step_flags", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(int) {
        flags().mon = StepMonitor();
        flags().ratio[0] = 0;
        flags().ratio[1] = 0;
      });
}

// rows(i) = i for i in [0, n) (a free function: CUDA lambdas cannot live in private member functions).
void list_every_row(const IntView& rows, int n) {
  Kokkos::parallel_for("sievelab::all_wall_rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) { rows(i) = i; });
}

// Copies rows [0, n) of `t` into rows [first_row, first_row + n) of `d`, zeroing their forces and wall
// history (a free function: CUDA lambdas cannot live in private member functions).
void copy_rows(const ParticleState& d, const ParticleState& t, int first_row, int n) {
  Kokkos::parallel_for(
      "sievelab::set_particle_rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        const int r = first_row + i;
        copy_row(d.x, t.x, r, i);
        copy_row(d.x_build, t.x, r, i);
        copy_row(d.v, t.v, r, i);
        copy_row(d.w, t.w, r, i);
        copy_row(d.radius, t.radius, r, i);
        copy_row(d.mass, t.mass, r, i);
        copy_row(d.inv_mass, t.inv_mass, r, i);
        copy_row(d.inv_inertia, t.inv_inertia, r, i);
        copy_row(d.w_inv_norm, t.w_inv_norm, r, i);
        copy_row(d.material, t.material, r, i);
        copy_row(d.class_id, t.class_id, r, i);
        copy_row(d.scene_id, t.scene_id, r, i);
        copy_row(d.tag, t.tag, r, i);
        for (int a = 0; a < 3; ++a) d.force(r, a) = d.torque(r, a) = 0.0;
        for (std::size_t k = 0; k < d.wall_hist.extent(1); ++k)
          for (int a = 0; a < 3; ++a) d.wall_hist(r, k, a) = 0.0;
      });
}

int max_scene(const IntView& scene, int np) {
  int top = 0;
  Kokkos::parallel_reduce(
      "sievelab::max_scene", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int i, int& m) {
        if (scene(i) > m) m = scene(i);
      },
      Kokkos::Max<int>(top));
  return top;
}

// For the particles of the scenes rebuilt (rb(scene) != 0): wrap periodic coordinates into the box and
// take them as the build positions.
void wrap_rebuilt(const Box& box, const VecView& x, const VecView& xb, const IntView& scene, const IntView& rb, int np) {
  Kokkos::parallel_for(
      "sievelab::wrap_rebuilt", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        if (rb(scene(i)) == 0) return;
        for (int a = 0; a < 3; ++a) {
          x(i, a) = box.wrap(a, x(i, a));
          xb(i, a) = x(i, a);
        }
      });
}

}  // namespace

double time_step_rule(const SystemSpec& spec) {
  std::map<int, double> rmin;  // smallest radius per material: dt ∝ r, so it sets the minimum
  for (const auto& p : spec.particles) {
    auto it = rmin.find(p.material);
    if (it == rmin.end() || p.radius < it->second) rmin[p.material] = p.radius;
  }
  double dt = 0;
  for (const auto& [mat, r] : rmin) {
    const PairCoeffs c = spec.materials.coeffs(mat, mat);
    const double m = spec.materials.material(mat).density * 4.0 / 3.0 * kPi * r * r * r;
    const double k = hertz_constant(c, 0.5 * r) * std::sqrt(0.1 * 2.0 * r);  // secant K·δ^½ at δ = 0.1 d
    const double d = 0.1 * std::sqrt(m / k);
    if (dt == 0 || d < dt) dt = d;
  }
  return dt;
}

Simulation::Simulation(const SystemSpec& spec, const SimOptions& options) : Simulation(SystemSpec(spec), options) {}

Simulation::Simulation(SystemSpec&& spec, const SimOptions& options) : spec_(std::move(spec)), opt_(options) {
  if (spec_.particles.empty() && !(opt_.r_max > 0 && (opt_.dt_rule > 0 || opt_.dt > 0)))
    throw InputError("the system has no particles (a system filled later needs SimOptions::r_max and dt_rule)");
  if (!(opt_.r_max >= 0) || !(opt_.dt_rule >= 0)) throw InputError("SimOptions r_max and dt_rule must be >= 0");
  box_ = spec_.box;
  np_ = static_cast<int>(spec_.particles.size());
  next_tag_ = np_;
  nwalls_ = static_cast<int>(spec_.walls.size());
  dt_rule_ = spec_.particles.empty() ? opt_.dt_rule : time_step_rule(spec_);
  if (opt_.dt_rule > 0) dt_rule_ = std::min(dt_rule_, opt_.dt_rule);
  if (!(opt_.dt >= 0) || !std::isfinite(opt_.dt)) throw InputError("dt = " + num(opt_.dt) + " must be >= 0 (0: the rule)");
  dt_ = opt_.dt > 0 ? opt_.dt : dt_rule_;
  if (dt_rule_ > 0 && dt_ > 3.0 * dt_rule_ && !opt_.force_dt)
    throw InputError("dt = " + num(dt_) + " s exceeds the stability limit 3 x dt_rule = " + num(3.0 * dt_rule_) +
                     " s (dt_rule = 0.1*sqrt(m/k) = " + num(dt_rule_) + " s, chapter 3.2.1); force it with --force-dt (SimOptions::force_dt)");
  if (dt_ > dt_rule_ && opt_.warn)
    std::cerr << "sievelab: warning: dt = " << dt_ << " s is above the rule dt_rule = " << dt_rule_ << " s\n";
  r_max_ = opt_.r_max;
  keep_spares_ = opt_.keep_spare_buffers < 0 ? kKeepSpareRowsByDefault : opt_.keep_spare_buffers > 0;
  if (opt_.rebuild_join >= 0 && !(opt_.rebuild_join > 0 && opt_.rebuild_join <= 1))
    throw InputError("rebuild_join = " + num(opt_.rebuild_join) + " must be in (0, 1]");
  rebuild_join_ = opt_.rebuild_join < 0 ? kRebuildJoinByDefault : opt_.rebuild_join;
  for (const auto& p : spec_.particles) r_max_ = std::max(r_max_, p.radius);
  skin_ = opt_.skin > 0 ? opt_.skin : 0.2 * r_max_;
  if (!(opt_.skin >= 0)) throw InputError("skin = " + num(opt_.skin) + " must be >= 0");
  const double cutoff = 2.0 * r_max_ + skin_;
  for (int a = 0; a < 3; ++a)
    if (box_.periodic[a] && box_.length(a) < 2.0 * cutoff)
      throw InputError(std::string("periodic axis ") + "xyz"[a] + " is " + num(box_.length(a)) +
                       " m long; it must be at least two cut-offs (2 x (2 r_max + skin) = " + num(2 * cutoff) + " m)");
  const int nm = spec_.materials.size();
  for (int a = 0; a < nm; ++a)
    for (int b = 0; b < nm; ++b) {
      const PairLaw l = spec_.materials.law(a, b);
      friction_ = friction_ || l.mu_s > 0;
      rolling_ = rolling_ || l.mu_r > 0;
    }
  // History columns: one per wall, five per deck (kokkos_kernels/walls.hpp); the walls shared by every
  // scene first, then each scene's own from the same column on (a particle meets only its scene's walls).
  int shared_slots = 0;
  for (auto& w : spec_.walls) {
    if (w.scene_id >= 0) continue;
    w.slot = shared_slots;
    shared_slots += w.nslots();
  }
  std::map<int, int> scene_slots;
  wall_slots_ = shared_slots;
  for (auto& w : spec_.walls) {
    moving_ = moving_ || w.vibrates();
    if (w.scene_id < 0) continue;
    w.slot = shared_slots + scene_slots[w.scene_id];
    scene_slots[w.scene_id] += w.nslots();
    wall_slots_ = std::max(wall_slots_, shared_slots + scene_slots[w.scene_id]);
  }
  upload(spec_);
  update_scenes();
  std::vector<ParticleSpec>().swap(spec_.particles);  // the state lives in the Views from here on (freed, not just cleared)
  // the neighbour list only now, after the particle specs are freed: the set-up never holds both (the
  // peak of the memory per particle of a run whose rebuilds allocate nothing)
  list_.make_empty(np_, opt_.compressed_list < 0 ? kDefaultListLayout
                        : opt_.compressed_list ? ListLayout::Compressed : ListLayout::Padded);
  flags_ = View<StepFlags>("step_flags");
  flags_host_ = Kokkos::create_mirror_view(flags_);
  rebuild_neighbors();
  compute_forces(dt_);
  check_forces();
}

void Simulation::upload(const SystemSpec& spec) {
  s_.x = VecView("x", np_);
  s_.v = VecView("v", np_);
  s_.w = VecView("omega", np_);
  s_.force = VecView("force", np_);
  s_.torque = VecView("torque", np_);
  s_.x_build = VecView("x_build", np_);
  s_.radius = ScalarView("radius", np_);
  s_.mass = ScalarView("mass", np_);
  s_.inv_mass = ScalarView("inv_mass", np_);
  s_.inv_inertia = ScalarView("inv_inertia", np_);
  s_.w_inv_norm = ScalarView("w_inv_norm", np_);
  s_.material = IntView("material", np_);
  s_.class_id = IntView("class_id", np_);
  s_.scene_id = IntView("scene_id", np_);
  s_.tag = IntView("tag", np_);
  s_.wall_hist = HistoryView("wall_hist", np_, std::max(wall_slots_, 1));
  set_particle_rows(spec.particles, 0, 0);

  const int nm = spec.materials.size();
  coeffs_ = View<PairCoeffs**>("pair_coeffs", nm, nm);
  auto hcoef = Kokkos::create_mirror_view(coeffs_);
  for (int a = 0; a < nm; ++a)
    for (int b = 0; b < nm; ++b) hcoef(a, b) = spec.materials.coeffs(a, b);
  Kokkos::deep_copy(coeffs_, hcoef);
  uniform_coeffs_ = true;
  for (int a = 0; a < nm; ++a)
    for (int b = 0; b < nm; ++b) {
      uniform_coeffs_ = uniform_coeffs_ && hcoef(a, b) == hcoef(0, 0);
    }
  walls_ = View<Wall*>("walls", std::max(nwalls_, 1));
  auto hwalls = Kokkos::create_mirror_view(walls_);
  for (int k = 0; k < nwalls_; ++k) hwalls(k) = spec.walls[k];
  Kokkos::deep_copy(walls_, hwalls);
  motion_ = View<WallMotion*>("wall_motion", std::max(nwalls_, 1));
}

// Writes particles into rows [first_row, first_row + n) of the state (allocated), tags from first_tag.
void Simulation::set_particle_rows(const std::vector<ParticleSpec>& particles, int first_row, int first_tag) {
  const int n = static_cast<int>(particles.size());
  if (n == 0) return;
  ParticleState t;  // the new rows, filled on the host, then copied into place on the device
  t.x = VecView("x", n);
  t.v = VecView("v", n);
  t.w = VecView("omega", n);
  t.radius = ScalarView("radius", n);
  t.mass = ScalarView("mass", n);
  t.inv_mass = ScalarView("inv_mass", n);
  t.inv_inertia = ScalarView("inv_inertia", n);
  t.w_inv_norm = ScalarView("w_inv_norm", n);
  t.material = IntView("material", n);
  t.class_id = IntView("class_id", n);
  t.scene_id = IntView("scene_id", n);
  t.tag = IntView("tag", n);
  auto hx = Kokkos::create_mirror_view(t.x);
  auto hv = Kokkos::create_mirror_view(t.v);
  auto hw = Kokkos::create_mirror_view(t.w);
  auto hr = Kokkos::create_mirror_view(t.radius);
  auto hm = Kokkos::create_mirror_view(t.mass);
  auto him = Kokkos::create_mirror_view(t.inv_mass);
  auto hii = Kokkos::create_mirror_view(t.inv_inertia);
  auto hwn = Kokkos::create_mirror_view(t.w_inv_norm);
  auto hmat = Kokkos::create_mirror_view(t.material);
  auto hc = Kokkos::create_mirror_view(t.class_id);
  auto hs = Kokkos::create_mirror_view(t.scene_id);
  auto ht = Kokkos::create_mirror_view(t.tag);
  for (int i = 0; i < n; ++i) {
    const auto& p = particles[i];
    for (int a = 0; a < 3; ++a) {
      hx(i, a) = box_.wrap(a, p.x[a]);
      hv(i, a) = p.v[a];
      hw(i, a) = p.w[a];
    }
    const double wl = std::sqrt(p.w[0] * p.w[0] + p.w[1] * p.w[1] + p.w[2] * p.w[2]);
    hwn(i) = wl > 0 ? 1.0 / wl : 0.0;
    const double m = spec_.materials.material(p.material).density * 4.0 / 3.0 * kPi * p.radius * p.radius * p.radius;
    hr(i) = p.radius;
    hm(i) = m;
    him(i) = 1.0 / m;
    hii(i) = 1.0 / sphere_inertia(m, p.radius);
    hmat(i) = p.material;
    hc(i) = p.class_id;
    hs(i) = p.scene_id;
    ht(i) = first_tag + i;
  }
  Kokkos::deep_copy(t.x, hx);
  Kokkos::deep_copy(t.v, hv);
  Kokkos::deep_copy(t.w, hw);
  Kokkos::deep_copy(t.radius, hr);
  Kokkos::deep_copy(t.mass, hm);
  Kokkos::deep_copy(t.inv_mass, him);
  Kokkos::deep_copy(t.inv_inertia, hii);
  Kokkos::deep_copy(t.w_inv_norm, hwn);
  Kokkos::deep_copy(t.material, hmat);
  Kokkos::deep_copy(t.class_id, hc);
  Kokkos::deep_copy(t.scene_id, hs);
  Kokkos::deep_copy(t.tag, ht);
  copy_rows(s_, t, first_row, n);
}

int Simulation::add_particles(const std::vector<ParticleSpec>& particles) {
  const int n = static_cast<int>(particles.size());
  const int first_tag = next_tag_;
  if (n == 0) return first_tag;
  for (int i = 0; i < n; ++i) {
    const std::string who = "particle " + std::to_string(next_tag_ + i) + ": ";
    validate_particle(particles[i], spec_.materials, who);
    if (particles[i].radius > r_max_ * (1.0 + 1e-12))
      throw InputError(who + "radius " + num(particles[i].radius) + " m exceeds the largest radius " + num(r_max_) +
                       " m the simulation was set up for (SimOptions::r_max)");
  }
  const int old = np_;
  np_ += n;
  // Kokkos::resize keeps the rows present and zero-fills the new ones (an empty neighbour row each)
  Kokkos::resize(s_.x, np_);
  Kokkos::resize(s_.v, np_);
  Kokkos::resize(s_.w, np_);
  Kokkos::resize(s_.force, np_);
  Kokkos::resize(s_.torque, np_);
  Kokkos::resize(s_.x_build, np_);
  Kokkos::resize(s_.radius, np_);
  Kokkos::resize(s_.mass, np_);
  Kokkos::resize(s_.inv_mass, np_);
  Kokkos::resize(s_.inv_inertia, np_);
  Kokkos::resize(s_.w_inv_norm, np_);
  Kokkos::resize(s_.material, np_);
  Kokkos::resize(s_.class_id, np_);
  Kokkos::resize(s_.scene_id, np_);
  Kokkos::resize(s_.tag, np_);
  Kokkos::resize(s_.wall_hist, np_, s_.wall_hist.extent(1));
  list_.add_empty_rows(np_);
  set_particle_rows(particles, old, first_tag);
  next_tag_ += n;
  int top = nscenes_ - 1;  // scenes only grow here: no reduction over the rows already present
  for (const auto& p : particles) top = std::max(top, p.scene_id);
  update_scenes(top);
  std::vector<int> rebuild(nscenes_, 0);
  for (const auto& p : particles) rebuild[p.scene_id] = 1;
  rebuild_scenes(IntView(), 0, rebuild);
  return first_tag;
}

std::vector<RemovedParticle> Simulation::apply_sinks(const std::vector<Sink>& sinks) {
  std::vector<RemovedParticle> out;
  if (sinks.empty() || np_ == 0) return out;
  View<Sink*> dsinks("sinks", sinks.size());
  auto hsinks = Kokkos::create_mirror_view(dsinks);
  for (std::size_t k = 0; k < sinks.size(); ++k) hsinks(k) = sinks[k];
  Kokkos::deep_copy(dsinks, hsinks);
  IntView hit("sink_hit", np_);  // sink index + 1, 0: kept
  auto x = s_.x;
  auto cls = s_.class_id;
  auto scene = s_.scene_id;
  const int nsinks = static_cast<int>(sinks.size());
  const Box box = box_;
  int nhit = 0;
  Kokkos::parallel_reduce(
      "sievelab::apply_sinks", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, int& count) {
        for (int k = 0; k < nsinks; ++k) {
          const Sink& sk = dsinks(k);
          if (((sk.class_mask >> cls(i)) & 1u) == 0u || (sk.scene_id >= 0 && sk.scene_id != scene(i))) continue;
          const double c = !sk.in_deck_frame && box.periodic[sk.axis] ? box.wrap(sk.axis, x(i, sk.axis))
                                                                      : sk.coordinate(x(i, 0), x(i, 1), x(i, 2));
          if (c < sk.below || c > sk.above) {
            hit(i) = k + 1;
            ++count;
            return;
          }
        }
      },
      nhit);
  if (nhit == 0) return out;
  auto hhit = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), hit);
  const HostSnapshot h = snapshot();  // tag order
  auto htag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.tag);
  std::map<int, int> sink_of_tag;
  for (int i = 0; i < np_; ++i)
    if (hhit(i) != 0) sink_of_tag[htag(i)] = hhit(i) - 1;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const auto it = sink_of_tag.find(h.tag[k]);
    if (it == sink_of_tag.end()) continue;
    RemovedParticle r;
    r.tag = h.tag[k];
    r.class_id = h.class_id[k];
    r.scene_id = h.scene_id[k];
    r.sink = it->second;
    r.time = time_;
    r.radius = h.radius[k];
    r.x = h.x[k];
    r.v = h.v[k];
    out.push_back(r);
  }
  std::vector<int> rebuild(nscenes_, 0);  // the scenes that lost particles
  for (const RemovedParticle& r : out) rebuild[r.scene_id] = 1;
  rebuild_scenes(hit, nhit, rebuild);
  return out;
}

void Simulation::update_scenes(int top) {
  if (top < 0) top = max_scene(s_.scene_id, np_);  // else the caller knows the largest scene id
  for (const auto& w : spec_.walls) top = std::max(top, w.scene_id);
  const bool grew = top + 1 != nscenes_ || moved_.extent(0) == 0;
  nscenes_ = top + 1;
  if (!grew) return;
  moved_ = IntView("scene_moved", nscenes_);
  scene_ratio_ = ScalarView("scene_overlap_ratio", nscenes_);
  // the walls acting on each scene, in index order (shared ones in every scene's list)
  std::vector<int> start(nscenes_ + 1, 0), list;
  for (int s = 0; s < nscenes_; ++s) {
    for (int k = 0; k < nwalls_; ++k)
      if (spec_.walls[k].scene_id < 0 || spec_.walls[k].scene_id == s) list.push_back(k);
    start[s + 1] = static_cast<int>(list.size());
  }
  scene_walls_.start = View<int*>("scene_wall_start", start.size());
  scene_walls_.walls = View<int*>("scene_walls", std::max<std::size_t>(list.size(), 1));
  auto hs = Kokkos::create_mirror_view(scene_walls_.start);
  auto hw = Kokkos::create_mirror_view(scene_walls_.walls);
  for (std::size_t k = 0; k < start.size(); ++k) hs(k) = start[k];
  for (std::size_t k = 0; k < list.size(); ++k) hw(k) = list[k];
  Kokkos::deep_copy(scene_walls_.start, hs);
  Kokkos::deep_copy(scene_walls_.walls, hw);
}

void Simulation::rebuild_neighbors() { rebuild_scenes(IntView(), 0, std::vector<int>(nscenes_, 1)); }

void Simulation::rebuild_scenes(const IntView& drop, int ndrop, const std::vector<int>& rebuild, bool forces_zero) {
  // 1. for the scenes rebuilt: wrap periodic coordinates, take the positions as the build positions;
  // 2. sort by (scene, cell) of the build positions (dropped rows last, then cut off); 3. build the half
  // list from the build positions; 4. carry the history over. A scene not rebuilt keeps its build
  // positions, so its cells, its rows' order (the sort is stable) and its list come out as they were.
  profile_.mark(StepProfile::Host);  // the caller's time (a step has marked its kick-drift already)
  if (forces_zero && ndrop == 0 && rebuild_partial(rebuild)) return;
  {
    const IntView rb("scene_rebuild", nscenes_);
    auto hrb = Kokkos::create_mirror_view(rb);
    for (int s = 0; s < nscenes_; ++s) hrb(s) = s < static_cast<int>(rebuild.size()) ? rebuild[s] : 0;
    Kokkos::deep_copy(rb, hrb);
    wrap_rebuilt(box_, s_.x, s_.x_build, s_.scene_id, rb, np_);
  }
  const double cutoff = 2.0 * r_max_ + skin_;
  const CellGrid grid = make_cell_grid(box_, s_.x_build, np_, cutoff, nscenes_);
  profile_.mark(StepProfile::RebuildGrid);
  CellSort sorted = sort_by_cell(grid, s_.x_build, s_.scene_id, np_, drop);
  profile_.mark(StepProfile::RebuildSort);
  np_ -= ndrop;
  record_scene_rows(grid, sorted.cell_start);
  const auto perm = Kokkos::subview(sorted.perm, std::make_pair(0, np_));
  View<const SortIndex*> perm_c = perm;
  ParticleState& o = spare_;  // the rows before the sort end up here, for the next rebuild to reuse
  const bool keep = keep_spares_;
  for_each_sorted_field(s_, o, [&](auto& v, auto& spare) { permute_rows(v, spare, perm, keep); });
  if (s_.force.extent(0) != static_cast<std::size_t>(np_)) {  // particles removed: new force arrays
    s_.force = permuted(s_.force, perm);
    s_.torque = permuted(s_.torque, perm);
  } else if (!forces_zero) {
    // The next half kick uses them (a rebuild between steps). Sorted into a copy and copied back, so the
    // arrays the scatter views were made for stay the ones the kernels use (this path is rare).
    Kokkos::deep_copy(s_.force, permuted(s_.force, perm));
    Kokkos::deep_copy(s_.torque, permuted(s_.torque, perm));
  }  // else zero (a step's kick-drift cleared them): nothing to sort
  profile_.mark(StepProfile::RebuildPermute);

  View<const SortIndex*> start = sorted.cell_start;
  View<const int*> count = sorted.cell_count;
  NeighborList& fresh = spare_list_;  // the list before this one, reused where its shape fits
  const int capacity = std::max(fresh.capacity, list_.capacity);
  // On the host (no spares kept) the new list is built in the old list's arrays (where the shape fits), after
  // the old list's live history is packed (kokkos_kernels/contact_history.hpp): a rebuild neither holds two
  // padded lists nor allocates one.
  const bool compressed = list_.compressed;  // (the layout stays; the spare list may not know it yet)
  const bool reuse = !keep_spares_;
  const bool packed = reuse && friction_;
  PackedHistory old_hist;
  if (packed) old_hist = pack_history(list_, np_ + ndrop);
  if (reuse) {
    std::swap(fresh, list_);
    list_.release();
  }
  fresh.capacity = capacity;
  fresh.compressed = compressed;
  build_half_list(HalfListSearch{grid, box_, s_.x_build, s_.radius, s_.scene_id, skin_, start, count, {}, {}}, np_,
                  fresh);
  profile_.mark(StepProfile::RebuildList);
  if (packed) {
    remap_history(old_hist, perm_c, fresh, np_);
  } else if (friction_) {
    remap_history(list_, perm_c, fresh, np_);
  } else {
    clear_history(fresh);
  }
  std::swap(list_, fresh);
  if (!keep_spares_) fresh.release();
  Kokkos::deep_copy(moved_, 0);
  ++rebuilds_;
  pair_blocks_planned_ = wall_rows_valid_ = false;
  profile_.mark(StepProfile::RebuildHistory);
}

void Simulation::evaluate_forces() {
  Kokkos::deep_copy(s_.force, 0.0);
  Kokkos::deep_copy(s_.torque, 0.0);
  compute_forces(0.0);
  check_forces();
}

void Simulation::reset_history() {
  clear_history(list_);
  Kokkos::deep_copy(s_.wall_hist, 0.0);
}

namespace {
constexpr bool kScatterDuplicated =
    std::is_same<Kokkos::Impl::Experimental::DefaultDuplication<ExecSpace>::type,
                 Kokkos::Experimental::ScatterDuplicated>::value;
constexpr bool kHostBackend = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;

// The pair kernel of one precision, with the forces added straight into the arrays (Direct), in blocks.
// Host backends only (use_pair_blocks): not even compiled for a GPU.
// chunked: the chunked kernel runs each block's rows (pair_forces_chunked.hpp), else the row kernel.
template <class Real>
void pair_forces_in_blocks(const char* name, const PairForceData& pk, const PairBlocks& blocks, int np,
                           bool friction, bool rolling, bool chunked, const DeviceScalar& out) {
  if constexpr (kHostBackend) {
    auto run = [&](const auto& k) {
      with_tag_2<TagPair>(friction, rolling, [&](auto tag) {
        Kokkos::deep_copy(out, run_pair_blocks<decltype(tag)>(name, k, blocks, np));
      });
    };
    if (chunked) {
      PairForceChunkedKernel<Real, true> k{{pk}};
      k.np = np;
      run(k);
    } else {
      run(PairForceKernelT<Real, true>{pk});
    }
  } else {
    (void)name, (void)pk, (void)blocks, (void)np, (void)friction, (void)rolling, (void)chunked, (void)out;
  }
}

// The chunked kernel over all rows, through the scatter views, in work items of k.rows_per_item rows.
template <class Real>
void pair_forces_chunked(const char* name, const PairForceData& pk, int np, bool friction, bool rolling,
                         const DeviceScalar& out) {
  if constexpr (kHostBackend) {
    PairForceChunkedKernel<Real> k{{pk}};
    k.np = np;
    reduce_max_2<PairForceChunkedKernel<Real>, TagPair>(name, k, (np + k.rows_per_item - 1) / k.rows_per_item,
                                                        friction, rolling, out);
  } else {
    (void)name, (void)pk, (void)np, (void)friction, (void)rolling, (void)out;
  }
}
}  // namespace

// The finest cut use_pair_blocks plans (SimOptions::pair_block_split says why 4).
constexpr int kMaxPairBlockSplit = 4;

bool Simulation::use_pair_blocks() {
  if (!kHostBackend || opt_.pair_blocks == 0 || (opt_.pair_blocks < 0 && !kScatterDuplicated)) {
    pair_blocks_ = PairBlocks{};
    pair_blocks_planned_ = true;
    return false;
  }
  if (!pair_blocks_planned_) {
    const int per_color = opt_.pair_blocks > 0 ? 2 : 4 * ExecSpace::concurrency();
    const int span = max_pair_span(list_, np_);
    const int regions = opt_.pair_regions > 0 ? opt_.pair_regions
                        : opt_.pair_regions < 0 && opt_.pair_block_split == 0 && ExecSpace::concurrency() > 1
                            ? ExecSpace::concurrency()
                            : 0;
    pair_blocks_ = regions > 0 ? plan_pair_regions(list_, np_, span, regions) : PairBlocks{};
    if (pair_blocks_.regions == 0) {
      pair_blocks_ = opt_.pair_block_split > 0 ? split_pair_blocks(span, np_, opt_.pair_block_split)
                                               : plan_pair_blocks(span, np_, per_color, kMaxPairBlockSplit,
                                                                  std::min(per_color, ExecSpace::concurrency()));
      if (pair_blocks_.blocks_of_color(pair_blocks_.colors - 1) < 1) pair_blocks_ = PairBlocks{};
    }
    pair_blocks_planned_ = true;
  }
  return pair_blocks_.blocks > 0;
}

// The for launch is meant to become the GPU default, but no GPU has run it yet (none could be had on
// 2026-12-22): set this to true once bench/gpu/run_device_check_asfor.sh has passed the CUDA DEM suite with
// it and measured it against the reductions.
constexpr bool kReductionsAsForOnGpus = false;

bool Simulation::reductions_as_for() const {
  return opt_.reductions_as_for < 0 ? !kHostBackend && kReductionsAsForOnGpus : opt_.reductions_as_for != 0;
}

void Simulation::zero_flags() { zero_step_flags(flags_); }

void Simulation::compute_forces(double history_dt) {
  // As parallel_for, the kernels below and the next kick-drift leave in flags_ only values past their
  // thresholds: the flags start from zero. (The host read the last ones in this step's kick-drift.)
  const bool as_for = reductions_as_for();
  if (as_for) zero_flags();
  const double as_for_above = as_for ? opt_.max_overlap_ratio : -1;
  // Force and torque arrays are zero here: the kick-drift kernel cleared them after using them (and the
  // constructor allocates them zeroed). Per-thread copies of a duplicated ScatterView are cleared here.
  const bool blocks = use_pair_blocks();
  if (!blocks) {
    bind_scatter();
    if (kScatterDuplicated) {
      force_scatter_.reset_except(s_.force);
      torque_scatter_.reset_except(s_.torque);
    }
  }
  PairForceData pk;
  pk.x = s_.x;
  pk.v = s_.v;
  pk.w = s_.w;
  pk.w_inv_norm = s_.w_inv_norm;
  pk.radius = s_.radius;
  pk.mass = s_.mass;
  pk.material = s_.material;
  pk.list = list_;
  pk.coeffs = coeffs_;
  pk.uniform_coeffs = uniform_coeffs_;
  if (blocks) {
    pk.force_direct = DirectVec(s_.force);
    pk.torque_direct = DirectVec(s_.torque);
  } else {
    pk.force = force_scatter_;
    pk.torque = torque_scatter_;
  }
  pk.box = box_;
  pk.dt = history_dt;
  pk.scene = s_.scene_id;
  pk.scene_ratio = scene_ratio_;
  pk.limit = opt_.max_overlap_ratio;
  const bool chunked = kHostBackend && opt_.pair_chunks != 0;
  if (blocks) {
    ++block_evaluations_;
    if (opt_.precision == Precision::Mixed)
      pair_forces_in_blocks<float>("sievelab::pair_forces_mixed_blocks", pk, pair_blocks_, np_, friction_, rolling_,
                                   chunked, flag_scalar(0));
    else
      pair_forces_in_blocks<double>("sievelab::pair_forces_blocks", pk, pair_blocks_, np_, friction_, rolling_,
                                    chunked, flag_scalar(0));
  } else {
    if (chunked) {
      if (opt_.precision == Precision::Mixed)
        pair_forces_chunked<float>("sievelab::pair_forces_mixed_chunked", pk, np_, friction_, rolling_, flag_scalar(0));
      else
        pair_forces_chunked<double>("sievelab::pair_forces_chunked", pk, np_, friction_, rolling_, flag_scalar(0));
    } else if (opt_.precision == Precision::Mixed)
      reduce_max_2<PairForceKernelT<float>, TagPair>("sievelab::pair_forces_mixed", PairForceKernelT<float>{pk},
                                                     np_, friction_, rolling_, flag_scalar(0), opt_.pair_min_blocks,
                                                     as_for_above);
    else
      reduce_max_2<PairForceKernel, TagPair>("sievelab::pair_forces", PairForceKernel{pk}, np_, friction_, rolling_,
                                             flag_scalar(0), opt_.pair_min_blocks, as_for_above);
    Kokkos::Experimental::contribute(s_.force, force_scatter_);
    Kokkos::Experimental::contribute(s_.torque, torque_scatter_);
  }
  profile_.mark(StepProfile::PairForces);
  if (nwalls_ > 0) {
    update_wall_rows();
    WallForceKernel wk;
    wk.rows = wall_rows_;
    wk.x = s_.x;
    wk.v = s_.v;
    wk.w = s_.w;
    wk.w_inv_norm = s_.w_inv_norm;
    wk.force = s_.force;
    wk.torque = s_.torque;
    wk.radius = s_.radius;
    wk.mass = s_.mass;
    wk.material = s_.material;
    wk.scene = s_.scene_id;
    wk.class_id = s_.class_id;
    wk.walls = walls_;
    wk.motion = motion_;
    wk.scene_walls = scene_walls_;
    wk.hist = s_.wall_hist;
    wk.coeffs = coeffs_;
    wk.dt = history_dt;
    wk.scene_ratio = scene_ratio_;
    wk.limit = opt_.max_overlap_ratio;
    if (moving_) compute_wall_motion(walls_, motion_, nwalls_, time_);
    reduce_max_walls(wk, nwall_rows_, friction_, rolling_, moving_, flag_scalar(1), as_for_above);
    profile_.mark(StepProfile::WallForces);
  }
  forces_step_ = steps_;
  forces_unchecked_ = true;
}

void Simulation::update_wall_rows() {
  if (wall_rows_valid_) return;
  if (wall_rows_.extent(0) < static_cast<std::size_t>(np_))
    wall_rows_ = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "wall_rows"), np_);
  if (opt_.walls_visit_every_row) {
    list_every_row(wall_rows_, np_);
    nwall_rows_ = np_;
  } else {
    // A row's displacement since its build stays within skin/2 until its scene is rebuilt (the step's
    // rebuild check); the factor covers the round-off of that comparison.
    const double margin = 0.5 * skin_ * (1.0 + 1e-9) + 1e-15;
    nwall_rows_ = find_wall_rows(s_.x_build, s_.radius, s_.scene_id, s_.class_id, walls_, scene_walls_, s_.wall_hist,
                                 margin, np_, wall_rows_);
  }
  wall_rows_valid_ = true;
}

std::vector<int> Simulation::wall_row_indices() const {
  if (!wall_rows_valid_) return {};
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), wall_rows_);
  return std::vector<int>(h.data(), h.data() + nwall_rows_);
}

void Simulation::bind_scatter() {
  // The scatter views add into the force arrays they were made for: remade when those were reallocated
  // (particles added or removed, a checkpoint loaded), kept otherwise (remaking one allocates per thread).
  if (scatter_bound_to_ == s_.force.data() && scatter_rows_ == s_.force.extent(0)) return;
  force_scatter_ = ScatterVec(s_.force);
  torque_scatter_ = ScatterVec(s_.torque);
  scatter_bound_to_ = s_.force.data();
  scatter_rows_ = s_.force.extent(0);
}

DeviceScalar Simulation::flag_scalar(int k) const { return DeviceScalar(&flags_.data()->ratio[k]); }

void Simulation::check_ratios() {
  // flags_host_ holds what the last force evaluation found (pair, wall; a run without walls leaves 0)
  forces_unchecked_ = false;
  const double r = std::max(flags_host_().ratio[0], flags_host_().ratio[1]);
  if (r > opt_.max_overlap_ratio) fail_scenes(overlap_failures(forces_step_));
}

void Simulation::check_forces() {
  if (!forces_unchecked_) return;
  Kokkos::deep_copy(flags_host_, flags_);
  check_ratios();
}

namespace {

// drop(i) = 1 for the rows of the scenes flagged in `scenes`, else 0; returns how many are flagged.
int mark_rows_of_scenes(const IntView& scene_id, const IntView& scenes, const IntView& drop, int np) {
  int n = 0;
  Kokkos::parallel_reduce(
      "sievelab::mark_rows_of_scenes", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int i, int& count) {
        drop(i) = scenes(scene_id(i));
        count += drop(i);
      },
      n);
  return n;
}

}  // namespace

std::vector<RetiredScene> Simulation::overlap_failures(long step) const {
  // Slow path, only when the monitor tripped: find the worst pair and wall contact of each scene on the
  // host and name them (the state may be one kick-drift past the forces that tripped it, so pairs and walls
  // are compared there). Pairs come from the neighbour list, which holds every touching pair of a scene:
  // O(N), and never a pair of two batched scenes that merely share the space.
  const auto H = Kokkos::HostSpace();
  const auto x = Kokkos::create_mirror_view_and_copy(H, s_.x);
  const auto radius = Kokkos::create_mirror_view_and_copy(H, s_.radius);
  const auto tag = Kokkos::create_mirror_view_and_copy(H, s_.tag);
  const auto scene = Kokkos::create_mirror_view_and_copy(H, s_.scene_id);
  const auto cls = Kokkos::create_mirror_view_and_copy(H, s_.class_id);
  const HostListRows pairs = host_rows(list_, np_);
  struct Worst {
    double pair = 0, wall = 0;
    int i = -1, j = -1, wi = -1, wk = -1;
  };
  std::vector<Worst> worst(static_cast<std::size_t>(nscenes_));
  for (int i = 0; i < np_; ++i)
    for (int e = pairs.start[i]; e < pairs.start[i + 1]; ++e) {
      const int j = pairs.partner[e];
      Vec3 d = box_.min_image_any({x(i, 0) - x(j, 0), x(i, 1) - x(j, 1), x(i, 2) - x(j, 2)});
      const double ratio = (radius(i) + radius(j) - norm(d)) / (2.0 * std::min(radius(i), radius(j)));
      Worst& w = worst[scene(i)];
      if (ratio > w.pair) w.pair = ratio, w.i = i, w.j = j;
    }
  for (int i = 0; i < np_; ++i)
    for (int k = 0; k < nwalls_; ++k) {
      Vec3 n;
      if (!spec_.walls[k].acts_on(scene(i), cls(i))) continue;
      const double ratio = spec_.walls[k].max_overlap({x(i, 0), x(i, 1), x(i, 2)}, radius(i), time_, n) / (2.0 * radius(i));
      Worst& w = worst[scene(i)];
      if (ratio > w.wall) w.wall = ratio, w.wi = i, w.wk = k;
    }
  // which scenes failed, and by how much, the force kernels said at `step` (scene_ratio_); the contacts
  // named are the worst ones now, when they still overlap
  std::vector<double> ratio(static_cast<std::size_t>(nscenes_));
  {
    const auto h = Kokkos::create_mirror_view_and_copy(H, scene_ratio_);  // on the host: the view itself
    for (int s = 0; s < nscenes_; ++s) ratio[s] = h(s);
  }
  Kokkos::deep_copy(scene_ratio_, 0.0);
  std::vector<RetiredScene> out;
  for (int s = 0; s < nscenes_; ++s) {
    const Worst& w = worst[s];
    if (!(ratio[s] > opt_.max_overlap_ratio)) continue;
    std::ostringstream msg;
    msg << "step " << step << " (t = " << step * dt_ << " s): overlap of " << 100.0 * ratio[s]
        << " % of a diameter exceeds the limit of " << 100.0 * opt_.max_overlap_ratio << " %";
    if (w.i >= 0 && w.pair >= w.wall)
      msg << " between particles " << tag(w.i) << " and " << tag(w.j);
    else if (w.wi >= 0)
      msg << " between particle " << tag(w.wi) << " and wall " << w.wk;
    msg << "; the time step (dt = " << dt_ << " s, rule " << dt_rule_ << " s) is too large or the input is wrong";
    out.push_back({s, step, step * dt_, msg.str()});
  }
  if (out.empty())  // the monitor tripped on a ratio no scene holds (not a number): stop the world
    throw SimulationError("step " + std::to_string(step) + ": the overlap monitor read " +
                          format_number(std::max(flags_host_().ratio[0], flags_host_().ratio[1])) +
                          " and no scene holds it; the run is broken");
  return out;
}

std::vector<RetiredScene> Simulation::nonfinite_failures() const {
  const HostSnapshot h = snapshot();
  std::vector<std::vector<int>> bad(static_cast<std::size_t>(nscenes_));
  for (std::size_t i = 0; i < h.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(h.x[i][a]) || !std::isfinite(h.v[i][a]) || std::fabs(h.x[i][a]) > 1e30) {
        bad[h.scene_id[i]].push_back(h.tag[i]);
        break;
      }
  std::vector<RetiredScene> out;
  for (int s = 0; s < nscenes_; ++s) {
    if (bad[s].empty()) continue;
    std::ostringstream msg;
    msg << "step " << steps_ + 1 << ": non-finite position or velocity for particle(s)";
    for (std::size_t k = 0; k < std::min<std::size_t>(bad[s].size(), 10); ++k) msg << " " << bad[s][k];
    msg << "; the run blew up (check dt = " << dt_ << " s against the rule " << dt_rule_ << " s)";
    out.push_back({s, steps_ + 1, (steps_ + 1) * dt_, msg.str()});
  }
  return out;  // empty when the non-finite rows were a scene retired in this step already
}

void Simulation::retire_scene(int scene, const std::string& reason) {
  fail_scenes({RetiredScene{scene, steps_, time_, reason}});
}

void Simulation::fail_scenes(std::vector<RetiredScene> failures) {
  if (failures.empty()) return;
  std::vector<char> live(static_cast<std::size_t>(nscenes_), 1);  // the scenes still running after these fail
  for (const RetiredScene& f : retired_) live[f.scene] = 0;
  for (const RetiredScene& f : failures) live[f.scene] = 0;
  const bool others_run = std::find(live.begin(), live.end(), 1) != live.end();
  if (!opt_.retire_failed_scenes || nscenes_ == 1 || !others_run) {
    const RetiredScene& f = failures.front();
    throw SimulationError(nscenes_ > 1 ? "scene " + std::to_string(f.scene) + " of the batch: " + f.reason : f.reason);
  }
  // every row of the failed scenes goes; the others keep theirs, in order, with their lists and forces
  IntView drop("retired_rows", np_);
  const IntView failed("failed_scenes", nscenes_);
  auto hf = Kokkos::create_mirror_view(failed);
  Kokkos::deep_copy(hf, 0);
  for (const RetiredScene& f : failures) hf(f.scene) = 1;
  Kokkos::deep_copy(failed, hf);
  const int ndrop = mark_rows_of_scenes(s_.scene_id, failed, drop, np_);
  std::vector<int> rebuild(hf.data(), hf.data() + nscenes_);
  rebuild_scenes(drop, ndrop, rebuild);
  // a retired scene has nothing left to rebuild: its displacement flag must not ask for it this step
  auto hm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), moved_);
  for (const RetiredScene& f : failures) hm(f.scene) = 0;
  Kokkos::deep_copy(moved_, hm);
  for (RetiredScene& f : failures) {
    if (opt_.warn) std::cerr << "sievelab: scene " << f.scene << " of the batch failed and was taken out: " << f.reason << "\n";
    retired_.push_back(std::move(f));
  }
}

std::vector<int> Simulation::rows_by_tag() const {
  // tags are distinct and below next_tag_: a bucket per tag instead of a sort (a batch of a million
  // particles is copied to the host at every observer sample)
  const std::vector<int> tags = permutation_tags();
  std::vector<int> row_of_tag(static_cast<std::size_t>(next_tag_), -1);
  for (std::size_t i = 0; i < tags.size(); ++i) row_of_tag[static_cast<std::size_t>(tags[i])] = static_cast<int>(i);
  std::vector<int> rows;
  rows.reserve(tags.size());
  for (const int r : row_of_tag)
    if (r >= 0) rows.push_back(r);
  return rows;
}

HostSnapshot Simulation::snapshot() const {
  HostSnapshot h;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.v);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.w);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.force);
  auto t = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.torque);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.radius);
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.mass);
  auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.class_id);
  auto sc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.scene_id);
  auto tag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.tag);
  const std::vector<int> rows = rows_by_tag();
  h.x.resize(np_), h.v.resize(np_), h.w.resize(np_), h.force.resize(np_), h.torque.resize(np_);
  h.radius.resize(np_), h.mass.resize(np_), h.class_id.resize(np_), h.scene_id.resize(np_), h.tag.resize(np_);
  for (int k = 0; k < np_; ++k) {
    const int i = rows[k];
    for (int a = 0; a < 3; ++a) {
      h.x[k][a] = x(i, a);
      h.v[k][a] = v(i, a);
      h.w[k][a] = w(i, a);
      h.force[k][a] = f(i, a);
      h.torque[k][a] = t(i, a);
    }
    h.radius[k] = r(i);
    h.mass[k] = m(i);
    h.class_id[k] = c(i);
    h.scene_id[k] = sc(i);
    h.tag[k] = tag(i);
  }
  return h;
}

Simulation::ListStats Simulation::list_stats() const {
  ListStats st;
  st.capacity = list_.capacity;
  auto nnum = list_.nnum;
  long sum = 0;
  int mx = 0;
  Kokkos::parallel_reduce(
      "sievelab::list_stats", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, long& s, int& m) {
        s += nnum(i);
        if (nnum(i) > m) m = nnum(i);
      },
      sum, Kokkos::Max<int>(mx));
  st.max_partners = mx;
  st.mean_partners = np_ > 0 ? static_cast<double>(sum) / np_ : 0.0;
  return st;
}

double Simulation::kinetic_energy() const {
  auto v = s_.v;
  auto w = s_.w;
  auto m = s_.mass;
  auto ii = s_.inv_inertia;
  double e = 0;
  Kokkos::parallel_reduce(
      "sievelab::kinetic_energy", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, double& sum) {
        const Vec3 vi = load(v, i), wi = load(w, i);
        sum += sphere_kinetic_energy(m(i), 1.0 / ii(i), vi, wi);
      },
      e);
  return e;
}

double Simulation::elastic_energy() const {
  auto x = s_.x;
  auto r = s_.radius;
  auto mat = s_.material;
  auto scene = s_.scene_id;
  auto cls = s_.class_id;
  const NeighborList list = list_;
  auto coeffs = coeffs_;
  auto walls = walls_;
  const int nwalls = nwalls_;
  const double t = time_;
  const Box box = box_;
  double e = 0;
  Kokkos::parallel_reduce(
      "sievelab::elastic_energy", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, double& sum) {
        const Vec3 xi = load(x, i);
        for (int s = 0; s < list.nnum(i); ++s) {
          const int j = list.neigh(list.entry(i, s));
          const double delta = r(i) + r(j) - norm(box.min_image(xi - load(x, j)));
          if (delta > 0) sum += hertz_energy(coeffs(mat(i), mat(j)), r(i) * r(j) / (r(i) + r(j)), delta);
        }
        for (int k = 0; k < nwalls; ++k) {
          if (!walls(k).acts_on(scene(i), cls(i))) continue;
          double delta[kMaxWallSlots];
          Vec3 n[kMaxWallSlots];
          walls(k).contacts(xi, r(i), t, delta, n);
          for (int slot = 0; slot < walls(k).nslots(); ++slot)
            if (delta[slot] > 0) sum += hertz_energy(coeffs(mat(i), walls(k).material), r(i), delta[slot]);
        }
      },
      e);
  return e;
}

void Simulation::contact_counts(std::vector<int>& particle_contacts, std::vector<int>& wall_contacts) const {
  IntView pc("contacts", np_), wc("wall_contacts", np_);
  auto x = s_.x;
  auto scene = s_.scene_id;
  auto cls = s_.class_id;
  auto r = s_.radius;
  const NeighborList list = list_;
  auto walls = walls_;
  const int nwalls = nwalls_;
  const double t = time_;
  const Box box = box_;
  Kokkos::parallel_for(
      "sievelab::contact_counts", Kokkos::RangePolicy<ExecSpace>(0, np_), KOKKOS_LAMBDA(int i) {
        const Vec3 xi = load(x, i);
        for (int s = 0; s < list.nnum(i); ++s) {
          const int j = list.neigh(list.entry(i, s));
          if (r(i) + r(j) - norm(box.min_image(xi - load(x, j))) > 0) {
            Kokkos::atomic_increment(&pc(i));
            Kokkos::atomic_increment(&pc(j));
          }
        }
        for (int k = 0; k < nwalls; ++k) {
          if (!walls(k).acts_on(scene(i), cls(i))) continue;
          double delta[kMaxWallSlots];
          Vec3 n[kMaxWallSlots];
          walls(k).contacts(xi, r(i), t, delta, n);
          for (int slot = 0; slot < walls(k).nslots(); ++slot) wc(i) += delta[slot] > 0 ? 1 : 0;
        }
      });
  auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), pc);
  auto hw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), wc);
  const std::vector<int> rows = rows_by_tag();
  particle_contacts.assign(np_, 0);
  wall_contacts.assign(np_, 0);
  for (int k = 0; k < np_; ++k) {
    particle_contacts[k] = hp(rows[k]);
    wall_contacts[k] = hw(rows[k]);
  }
}

std::vector<int> Simulation::permutation_tags() const {
  auto tag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s_.tag);
  return std::vector<int>(tag.data(), tag.data() + np_);
}

void Simulation::set_velocity(int tag, std::array<double, 3> vel) {
  auto tags = permutation_tags();
  const auto it = std::find(tags.begin(), tags.end(), tag);
  if (it == tags.end()) throw InputError("set_velocity: no particle with tag " + std::to_string(tag));
  const int row = static_cast<int>(it - tags.begin());
  auto v = s_.v;
  const double a = vel[0], b = vel[1], c = vel[2];
  Kokkos::parallel_for(
      "sievelab::set_velocity", Kokkos::RangePolicy<ExecSpace>(row, row + 1), KOKKOS_LAMBDA(int i) {
        v(i, 0) = a;
        v(i, 1) = b;
        v(i, 2) = c;
      });
}

std::size_t Simulation::bytes_per_particle() const {
  // state (6 vectors, 4 scalars, 4 ints), wall history, neighbour list and pair history
  const std::size_t state = 6 * 3 * sizeof(double) + 5 * sizeof(double) + 4 * sizeof(int);
  // (and the wall kernel's row list, allocated for every row)
  const std::size_t walls = static_cast<std::size_t>(s_.wall_hist.extent(1)) * 3 * sizeof(double) +
                            (nwalls_ > 0 ? sizeof(int) : 0);
  const std::size_t entry = sizeof(int) + 3 * sizeof(double);  // partner + ξ
  const std::size_t list =
      list_.compressed
          ? (np_ > 0 ? (static_cast<std::size_t>(list_.entries()) * entry + (np_ + 1) * sizeof(int)) / np_ : 0) +
                (1 + kListAside) * sizeof(int)  // (counts, and the partners a build keeps aside)
          : static_cast<std::size_t>(list_.capacity) * entry + sizeof(int);
  // (the per-thread force copies of OpenMP, unless the pair forces of the current list run in blocks)
  const bool duplicated = kScatterDuplicated && !(pair_blocks_planned_ && pair_blocks_.blocks > 0);
  const std::size_t scatter = duplicated ? 2 * 3 * sizeof(double) * ExecSpace::concurrency() : 0;
  return state + walls + list + scatter;
}

}  // namespace sievelab
