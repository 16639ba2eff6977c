#include "core/run/scene_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/analyses/percolation.hpp"
#include "core/analyses/segregation.hpp"
#include "core/errors.hpp"
#include "core/format_number.hpp"
#include "core/io/archive.hpp"
#include "core/io/atomic_write.hpp"
#include "core/progress.hpp"
#include "core/run/feeder.hpp"
#include "core/run/percolation_tracker.hpp"
#include "core/run/screen_tracker.hpp"
#include "core/run/run_directory.hpp"
#include "core/run/scene_build.hpp"
#include "core/version.hpp"

namespace sievelab {

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SeriesRow {
  double t = 0;
  int particles = 0;
  double kinetic_energy = 0;
  long removed = 0;
  int passed = 0;
};

// Everything of the driver a checkpoint must hold besides the simulation state.
struct DriverState {
  int next_insert = 0;
  long ticks = 0;
  double wall_before = 0;      // wall time of earlier legs of a resumed run
  double particle_steps = 0;   // Σ particles × steps
  std::vector<XdmfFrame> frames;
  std::vector<SeriesRow> series;
  std::vector<RemovedParticle> removed;

  nlohmann::json to_json() const {
    nlohmann::json j;
    j["next_insert"] = next_insert;
    j["ticks"] = ticks;
    j["wall_before"] = wall_before;
    j["particle_steps"] = particle_steps;
    for (const auto& f : frames) j["frames"].push_back({f.h5_file, f.n, f.time});
    for (const auto& r : series) j["series"].push_back({r.t, r.particles, r.kinetic_energy, r.removed, r.passed});
    for (const auto& r : removed)
      j["removed"].push_back({r.tag, r.class_id, r.scene_id, r.sink, r.time, r.radius, r.x, r.v});
    return j;
  }
  void from_json(const nlohmann::json& j) {
    next_insert = j.at("next_insert");
    ticks = j.at("ticks");
    wall_before = j.at("wall_before");
    particle_steps = j.at("particle_steps");
    for (const auto& e : j.value("frames", nlohmann::json::array())) {
      XdmfFrame f;
      f.h5_file = e[0];
      f.n = e[1];
      f.time = e[2];
      frames.push_back(f);
    }
    for (const auto& e : j.value("series", nlohmann::json::array())) series.push_back({e[0], e[1], e[2], e[3], e[4]});
    for (const auto& e : j.value("removed", nlohmann::json::array())) {
      RemovedParticle r;
      r.tag = e[0];
      r.class_id = e[1];
      r.scene_id = e[2];
      r.sink = e[3];
      r.time = e[4];
      r.radius = e[5];
      r.x = e[6];
      r.v = e[7];
      removed.push_back(r);
    }
  }
};

void write_series(const RunPaths& p, const DriverState& st, const PercolationTracker* perc, const ScreenTracker* screen) {
  if (perc) {
    write_file_atomic(p.passes(), perc->passes_csv());
    write_file_atomic(p.dispersion(), perc->dispersion_csv());
  }
  if (screen) {
    write_file_atomic(p.screen_flows(), screen->flows_csv());
    write_file_atomic(p.screen_holdup(), screen->holdup_csv());
  }
  std::ostringstream o;
  o << "# observer samples; units: s, -, J, -, -\nt_s,particles,kinetic_energy_J,removed_total,percolated_total\n";
  for (const auto& r : st.series)
    o << format_number(r.t) << ',' << r.particles << ',' << format_number(r.kinetic_energy) << ',' << r.removed << ','
      << r.passed << '\n';
  write_file_atomic(p.observers(), o.str());
  std::ostringstream q;
  q << "# particles removed by sinks; units: s, -, -, -, m, m, m, m, m/s, m/s, m/s\n"
       "t_s,tag,class_id,sink,radius_m,x_m,y_m,z_m,vx_m_per_s,vy_m_per_s,vz_m_per_s\n";
  for (const auto& r : st.removed)
    q << format_number(r.time) << ',' << r.tag << ',' << r.class_id << ',' << r.sink << ',' << format_number(r.radius) << ','
      << format_number(r.x[0]) << ',' << format_number(r.x[1]) << ',' << format_number(r.x[2]) << ',' << format_number(r.v[0])
      << ',' << format_number(r.v[1]) << ',' << format_number(r.v[2]) << '\n';
  write_file_atomic(p.removed(), q.str());
}

void check_run_directory(const RunPaths& p, bool resume) {
  const bool finished = fs::exists(p.summary()), interrupted = fs::exists(p.checkpoint());
  if (resume) {
    if (!interrupted)
      throw InputError(p.dir + (finished ? ": the run there is finished (summary.json); nothing to resume"
                                         : ": no checkpoint.svl to resume from"));
    return;
  }
  if (finished) throw InputError(p.dir + ": already holds a finished run (summary.json); choose another --out");
  if (interrupted)
    throw InputError(p.dir + ": holds an interrupted run (checkpoint.svl); continue it with --resume or choose another --out");
  fs::create_directories(p.dir);
}

// The vibration the bed feels: the first vibrating wall that touches the bed class (for Vb).
const WallSpec* bed_vibration(const SceneSpec& s) {
  for (const auto& w : s.walls) {
    if (!(w.vibration.amplitude > 0)) continue;
    if (w.classes.empty()) return &w;
    for (const auto& c : w.classes)
      if (c == s.percolation.bed_class) return &w;
  }
  return nullptr;
}

RunOutcome run_checked(const SceneSpec& scene, const RunOptions& opt, const RunPaths& paths) {
  const auto t_start = Clock::now();

  const BuiltScene built = build_scene(scene);
  Simulation sim(built.system, built.options);
  std::optional<PercolationTracker> perc;
  if (scene.percolation.enabled) perc.emplace(scene);
  std::optional<ScreenTracker> screen;
  if (scene.screen.enabled) screen.emplace(scene, built);
  std::vector<Feeder> feeders;
  for (std::size_t k = 0; k < scene.feeds.size(); ++k) feeders.emplace_back(scene, static_cast<int>(k));

  const double dt = sim.dt();
  const long total = static_cast<long>(std::ceil(scene.duration / dt - 1e-9));
  const long tick = std::max(1L, std::lround(scene.outputs.observer_interval / dt));
  const long snap_ticks = scene.outputs.snapshot_interval > 0
                              ? std::max(1L, std::lround(scene.outputs.snapshot_interval / (tick * dt)))
                              : 0;
  std::vector<long> insert_step;  // insertions happen at the first observer sample at or after their time
  for (const auto& ins : scene.inserts)
    insert_step.push_back(static_cast<long>(std::ceil(ins.time / dt / tick - 1e-9)) * tick);

  DriverState st;
  auto insert_due = [&]() {
    while (st.next_insert < static_cast<int>(scene.inserts.size()) && insert_step[st.next_insert] <= sim.steps()) {
      const InsertSpec& ins = scene.inserts[st.next_insert];
      const auto ps = insertion_particles(scene, st.next_insert, sim.snapshot());
      const int first = sim.add_particles(ps);
      if (perc && ins.class_name == scene.percolation.percolating_class) {
        std::vector<int> tags(ps.size());
        for (std::size_t i = 0; i < ps.size(); ++i) tags[i] = first + static_cast<int>(i);
        perc->on_release(sim.snapshot(), tags, sim.time());
      }
      ++st.next_insert;
    }
    for (Feeder& f : feeders) {
      const auto ps = f.due(sim.time(), sim.snapshot());
      if (ps.empty()) continue;
      const int first = sim.add_particles(ps);
      if (!screen) continue;
      std::vector<int> tags(ps.size()), cls(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) tags[i] = first + static_cast<int>(i), cls[i] = ps[i].class_id;
      screen->on_fed(tags, cls);
    }
  };
  auto snapshot = [&]() {
    if (!scene.outputs.snapshots) return;
    if (!st.frames.empty() && st.frames.back().time == sim.time()) return;
    st.frames.push_back(write_snapshot(paths, sim, scene.name));
    write_xdmf_series(paths.xdmf(), st.frames);
  };
  auto checkpoint = [&]() {
    ArchiveWriter w;
    sim.save_state(w);
    DriverState copy = st;
    copy.wall_before = st.wall_before + std::chrono::duration<double>(Clock::now() - t_start).count();
    w.put_string("driver", copy.to_json().dump());
    w.put_string("scene", scene.resolved_json);
    if (perc) w.put_string("percolation", perc->state().dump());
    if (screen) w.put_string("screen", screen->state().dump());
    nlohmann::json fs = nlohmann::json::array();
    for (const Feeder& f : feeders) fs.push_back(f.state());
    w.put_string("feeders", fs.dump());
    write_file_atomic(paths.checkpoint(), w.bytes());
    write_series(paths, st, perc ? &*perc : nullptr, screen ? &*screen : nullptr);
  };

  if (opt.resume) {
    const ArchiveReader r = ArchiveReader::from_file(paths.checkpoint());
    if (r.string("scene") != scene.resolved_json)
      throw InputError(paths.checkpoint() + ": was written for a different scene (or different overrides) than " +
                       opt.scene_source);
    sim.load_state(r);
    st.from_json(nlohmann::json::parse(r.string("driver")));
    if (perc) perc->restore(nlohmann::json::parse(r.string("percolation")));
    if (screen) screen->restore(nlohmann::json::parse(r.string("screen")));
    const nlohmann::json fs = nlohmann::json::parse(r.string("feeders"));
    for (std::size_t k = 0; k < feeders.size(); ++k) feeders[k].restore(fs.at(k));
    if (opt.progress) std::cerr << "sievelab run: resuming at t = " << sim.time() << " s (step " << sim.steps() << ")\n";
  } else {
    // Later insertions are tried once now, into an empty domain, so that particles that cannot fit their
    // region are reported before the run rather than when their time comes.
    for (std::size_t k = 0; k < scene.inserts.size(); ++k)
      if (insert_step[k] > 0) insertion_particles(scene, static_cast<int>(k), HostSnapshot{});
    for (const Feeder& f : feeders) f.check();
    insert_due();
    snapshot();
  }
  if (opt.progress)
    std::cerr << "sievelab run: scene '" << scene.name << "', dt = " << dt << " s (rule " << sim.dt_rule() << " s), "
              << total << " steps, " << ExecSpace::name() << ", output in " << paths.dir << "\n";

  Progress progress(total * dt, opt.progress, sim.time());
  auto last_checkpoint = Clock::now();
  const long steps_at_start = sim.steps();
  while (sim.steps() < total) {
    const long n = std::min(tick - sim.steps() % tick, total - sim.steps());
    st.particle_steps += static_cast<double>(n) * sim.size();
    sim.step(n);
    if (sim.steps() % tick != 0 && sim.steps() != total) continue;
    ++st.ticks;
    const double t = sim.time();
    if ((perc && perc->released()) || screen) {  // one host copy of the state for both observers
      const HostSnapshot h = sim.snapshot();
      if (perc && perc->released()) perc->on_sample(h, t);
      if (screen) screen->on_sample(h, t);
    }
    const auto removed = sim.apply_sinks(built.sinks);
    if (perc) perc->on_removed(removed, t);
    if (screen) screen->on_removed(removed, t);
    st.removed.insert(st.removed.end(), removed.begin(), removed.end());
    insert_due();
    st.series.push_back({t, sim.size(), sim.kinetic_energy(), static_cast<long>(st.removed.size()),
                         perc ? perc->passed() : 0});
    if (snap_ticks > 0 && st.ticks % snap_ticks == 0) snapshot();
    progress.update(t, sim.steps() - steps_at_start);
    const bool stop = stop_requested().load() ||
                      (opt.stop_after_steps > 0 && sim.steps() >= opt.stop_after_steps && sim.steps() < total);
    const bool due = scene.outputs.checkpoint_interval > 0 &&
                     std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= scene.outputs.checkpoint_interval;
    if (stop || due) {
      checkpoint();
      last_checkpoint = Clock::now();
    }
    if (stop) {
      if (opt.progress)
        std::cerr << "sievelab run: stopped at t = " << t << " s (step " << sim.steps() << "); checkpoint in "
                  << paths.checkpoint() << "; continue with --resume\n";
      RunOutcome out;
      out.steps = sim.steps();
      out.time = t;
      return out;
    }
  }
  Kokkos::fence();
  snapshot();
  write_series(paths, st, perc ? &*perc : nullptr, screen ? &*screen : nullptr);
  const double wall = st.wall_before + std::chrono::duration<double>(Clock::now() - t_start).count();

  nlohmann::json j;
  j["scene"] = scene.name;
  j["scene_file"] = opt.scene_source;
  j["description"] = scene.description;
  j["version"] = SIEVELAB_VERSION_STRING;
  j["backend"] = ExecSpace::name();
  j["steps"] = sim.steps();
  j["simulated_time_s"] = sim.time();
  j["wall_time_s"] = wall;
  j["particle_steps_per_s"] = wall > 0 ? st.particle_steps / wall : 0.0;
  j["dt_s"] = dt;
  j["dt_rule_s"] = sim.dt_rule();
  j["n_particles"] = sim.size();
  j["n_inserted"] = sim.next_tag();
  j["n_removed"] = st.removed.size();
  j["neighbor_rebuilds"] = sim.rebuilds();
  j["kinetic_energy_J"] = sim.kinetic_energy();
  for (const auto& c : scene.classes) j["classes"][c.name] = c.id;
  j["parameters"] = nlohmann::json::parse(scene.resolved_json);
  j["outputs"] = {{"snapshots", st.frames.size()}, {"xdmf", "snapshots.xmf"}, {"observers", "observers.csv"},
                  {"removed", "removed.csv"}};
  if (perc) {
    nlohmann::json p = perc->results(sim.time());
    const WallSpec* vib = bed_vibration(scene);
    const double D = p["bed_diameter_m"];
    p["vb"] = vib ? velocity_amplitude_vb(vib->vibration.amplitude, vib->vibration.frequency, D) : 0.0;
    p["amplitude_over_D"] = vib ? vib->vibration.amplitude / D : 0.0;
    p["frequency_hz"] = vib ? vib->vibration.frequency : 0.0;
    const int cp = scene.class_index(scene.percolation.percolating_class);
    p["size_ratio_d_over_D"] = 0.5 * (scene.classes[cp].diameter_min + scene.classes[cp].diameter_max) / D;
    for (auto it = p.begin(); it != p.end(); ++it) j[it.key()] = it.value();  // top-level keys scripts rely on
  }
  if (screen) {
    const nlohmann::json r = screen->results(sim.time());
    for (auto it = r.begin(); it != r.end(); ++it) j[it.key()] = it.value();
    j["outputs"]["screen_flows"] = "screen_flows.csv";
    j["outputs"]["screen_holdup"] = "screen_holdup.csv";
  }
  if (scene.segregation.enabled) {
    const HostSnapshot h = sim.snapshot();
    const int cl = scene.class_index(scene.segregation.large_class), cs = scene.class_index(scene.segregation.small_class);
    std::vector<double> zl, zs;
    double z0 = 1e300;
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h.class_id[i] == cl) zl.push_back(h.x[i][2]);
      if (h.class_id[i] == cs) zs.push_back(h.x[i][2]);
      if (h.class_id[i] == cl || h.class_id[i] == cs) z0 = std::min(z0, h.x[i][2] - h.radius[i]);
    }
    const Segregation s = segregation(zl, zs, z0);
    j["segregation_index"] = s.index;
    j["segregation_top_bottom"] = s.top_bottom;
    j["mean_height_large_m"] = s.mean_height_large;
    j["mean_height_small_m"] = s.mean_height_small;
  }
  write_file_atomic(paths.summary(), j.dump(2) + "\n");
  fs::remove(paths.checkpoint());
  RunOutcome out;
  out.completed = true;
  out.summary = j;
  out.steps = sim.steps();
  out.time = sim.time();
  return out;
}

}  // namespace

RunOutcome run_scene(const SceneSpec& scene, const RunOptions& opt) {
  const RunPaths paths{opt.out_dir};
  check_run_directory(paths, opt.resume);
  fs::remove(paths.error());
  try {
    return run_checked(scene, opt, paths);
  } catch (const std::exception& e) {
    // a sweep over thousands of runs needs to know which failed and why
    nlohmann::json j;
    j["error"] = e.what();
    j["kind"] = dynamic_cast<const InputError*>(&e) ? "input" : "simulation";
    j["scene"] = scene.name;
    j["scene_file"] = opt.scene_source;
    write_file_atomic(paths.error(), j.dump(2) + "\n");
    throw;
  }
}

}  // namespace sievelab
