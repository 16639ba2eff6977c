#include "core/run/scene_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>
#include <sstream>

#include "core/analyses/percolation.hpp"
#include "core/analyses/segregation.hpp"
#include "core/errors.hpp"
#include "core/format_number.hpp"
#include "core/io/archive.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/paths.hpp"
#include "core/progress.hpp"
#include "core/run/feeder.hpp"
#include "core/run/percolation_tracker.hpp"
#include "core/run/screen_tracker.hpp"
#include "core/run/run_directory.hpp"
#include "core/run/batch_world.hpp"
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

// error.json of a run that failed: a sweep over thousands of runs needs to know which failed and why.
void write_error(const RunPaths& paths, const std::string& kind, const std::string& message, const SceneSpec& scene,
                 const RunOptions& opt, int nscenes) {
  nlohmann::json j;
  j["error"] = message;
  j["kind"] = kind;
  j["scene"] = scene.name;
  j["scene_file"] = opt.scene_source;
  if (nscenes > 1) j["batch_scenes"] = nscenes;
  write_file_atomic(paths.error(), j.dump(2) + "\n");
}

// One scene's part of a run: its trackers, feeders, insertions, time series and run directory, on a
// world it may share with other scenes (batch_world.hpp). `view` is the scene's particles as they are
// during a tick (local tags), kept current through sinks and additions.
struct SceneDriver {
  const SceneSpec& scene;
  RunOptions opt;
  RunPaths paths;
  int index = 0;
  const BuiltScene& built;
  int material_offset = 0;
  int sink_offset = 0;
  std::optional<PercolationTracker> perc;
  std::optional<ScreenTracker> screen;
  std::vector<Feeder> feeders;
  std::vector<long> insert_step;
  DriverState st;
  SceneTags tags;
  HostSnapshot view;
  std::string failed;  // why the world took this scene out (RetiredScene); empty while it runs
  bool failed_at_start = false;  // taken out before the start (take_out): no particles, no snapshots
  bool failed_as_input = false;   // taken out because its particles could not be placed (insertions_due)

  SceneDriver(const SceneSpec& s, const RunOptions& o, int k, const BatchWorld& w, long tick, double dt)
      : scene(s), opt(o), paths{o.out_dir}, index(k), built(w.built[k]), material_offset(w.material_offset[k]),
        sink_offset(w.sink_offset[k]) {
    if (scene.percolation.enabled) perc.emplace(scene);
    if (scene.screen.enabled) screen.emplace(scene, built);
    for (std::size_t f = 0; f < scene.feeds.size(); ++f) feeders.emplace_back(scene, static_cast<int>(f));
    // insertions happen at the first observer sample at or after their time
    for (const auto& ins : scene.inserts)
      insert_step.push_back(static_cast<long>(std::ceil(ins.time / dt / tick - 1e-9)) * tick);
  }

  // Later insertions are tried once now, into an empty domain, so that particles that cannot fit their
  // region are reported before the run rather than when their time comes. A batched scene tries its first
  // insertions too (`with_first`): one that cannot fit is taken out before the start (take_out), whereas
  // in the world's first insertion it would stop the whole batch.
  void check_insertions(bool with_first) const {
    for (std::size_t k = 0; k < scene.inserts.size(); ++k)
      if (with_first || insert_step[k] > 0) insertion_particles(scene, static_cast<int>(k), HostSnapshot{});
    for (const Feeder& f : feeders) f.check();
  }

  // Queues the particles of the insertions and feeds due at `step` (world tags from `next_global` on),
  // and tells the trackers (local tags) as a run of the scene alone would.
  // In a batch (`batched`), particles that cannot be placed among those already there (an insertion
  // into a full region, a feed onto a choked deck) do not stop the batch: what this scene queued in this
  // call is taken back and the reason is left in insertion_failure, for run_world to take the scene out.
  void insertions_due(long step, double t, int& next_global, std::vector<ParticleSpec>& pending, const Box& box,
                      const MaterialTable& materials, bool batched) {
    if (!failed.empty()) return;
    const std::size_t pending_before = pending.size();
    const int next_global_before = next_global, local_before = tags.next_local();
    try {
      queue_due(step, t, next_global, pending, box, materials);
    } catch (const InputError& e) {
      if (!batched) throw;
      pending.resize(pending_before);
      next_global = next_global_before;
      tags.truncate(local_before);  // the view is rebuilt from the world at the next sample
      std::ostringstream why;
      why << "at t = " << t << " s (step " << step << "): " << e.what();
      insertion_failure = why.str();
    }
  }
  std::string insertion_failure;  // set by insertions_due in a batch; run_world takes the scene out

 private:
  void queue_due(long step, double t, int& next_global, std::vector<ParticleSpec>& pending, const Box& box,
                 const MaterialTable& materials) {
    auto queue = [&](std::vector<ParticleSpec> ps) {
      const int first_local = tags.next_local();
      for (auto& p : ps) {
        p.material += material_offset;
        p.scene_id = index;
        tags.add(next_global++);
      }
      append_pending(view, ps, first_local, box, materials);
      pending.insert(pending.end(), ps.begin(), ps.end());
      std::vector<int> local(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) local[i] = first_local + static_cast<int>(i);
      return local;
    };
    while (st.next_insert < static_cast<int>(scene.inserts.size()) && insert_step[st.next_insert] <= step) {
      const InsertSpec& ins = scene.inserts[st.next_insert];
      const std::vector<int> local = queue(insertion_particles(scene, st.next_insert, view));
      if (perc && ins.class_name == scene.percolation.percolating_class) perc->on_release(view, local, t);
      ++st.next_insert;
    }
    for (Feeder& f : feeders) {
      std::vector<ParticleSpec> ps = f.due(t, view);
      if (ps.empty()) continue;
      std::vector<int> cls(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) cls[i] = ps[i].class_id;
      const std::vector<int> local = queue(std::move(ps));
      if (screen) screen->on_fed(local, cls);
    }
  }

 public:

  // Taken out of the batch: error.json says when and why; the rest of the batch runs on.
  void retire(const RetiredScene& r, int nscenes) {
    failed = "taken out of its batch of " + std::to_string(nscenes) + " scenes: " + r.reason +
             " (particle tags are the batch world's)";
    write_failure(nscenes);
  }
  void write_failure(int nscenes) const {
    write_error(paths, failed_at_start || failed_as_input ? "input" : "simulation", failed, scene, opt, nscenes);
  }
  // Taken out of the batch before the start (its scene cannot be set up: check_insertions); it never has
  // particles in the world.
  void take_out(const std::string& why, int nscenes) {
    failed_at_start = true;
    failed = "taken out of its batch of " + std::to_string(nscenes) + " scenes before the start: " + why;
    write_failure(nscenes);
  }

  void on_sample(double t) {
    if (!failed.empty()) return;
    if (perc && perc->released()) perc->on_sample(view, t);
    if (screen) screen->on_sample(view, t);
  }

  // The world's removed particles of this scene, with local tags and sinks.
  void on_removed(const std::vector<RemovedParticle>& world_removed, double t) {
    std::vector<RemovedParticle> mine;
    for (RemovedParticle r : world_removed) {
      if (r.scene_id != index) continue;
      r.tag = tags.local(r.tag);
      r.scene_id = 0;
      r.sink -= sink_offset;
      mine.push_back(r);
    }
    if (perc) perc->on_removed(mine, t);
    if (screen) screen->on_removed(mine, t);
    st.removed.insert(st.removed.end(), mine.begin(), mine.end());
  }

  void snapshot(const Simulation& sim) {
    if (!scene.outputs.snapshots || failed_at_start) return;
    if (!st.frames.empty() && st.frames.back().time == sim.time()) return;
    st.frames.push_back(write_snapshot(paths, view, sim.box(), sim.steps(), sim.time(), scene.name));
    write_xdmf_series(paths.xdmf(), st.frames);
  }

  void write_series_files() const { write_series(paths, st, perc ? &*perc : nullptr, screen ? &*screen : nullptr); }

  nlohmann::json summary(const Simulation& sim, double wall, double world_particle_steps, int nscenes) const;
};

nlohmann::json SceneDriver::summary(const Simulation& sim, double wall, double world_particle_steps, int nscenes) const {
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
  j["dt_s"] = sim.dt();
  j["dt_rule_s"] = sim.dt_rule();
  j["n_particles"] = view.size();
  j["n_inserted"] = tags.next_local();
  j["n_removed"] = st.removed.size();
  j["neighbor_rebuilds"] = sim.rebuilds();
  j["kinetic_energy_J"] = kinetic_energy(view);
  if (sim.profile().on()) {  // the batch's, when batched
    j["profile_s"] = sim.profile().to_json();
    const Simulation::ListStats ls = sim.list_stats();
    j["neighbor_list"] = {{"capacity", ls.capacity}, {"max_partners", ls.max_partners}, {"mean_partners", ls.mean_partners}};
  }
  if (nscenes > 1)
    j["batch"] = {{"scenes", nscenes},
                  {"index", index},
                  {"particle_steps_per_s", wall > 0 ? world_particle_steps / wall : 0.0},
                  {"note", "wall_time_s and neighbor_rebuilds are the batch's"}};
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
    const HostSnapshot& h = view;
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
  return j;
}

// Runs the scenes of `drivers` in one world. A world of one scene checkpoints (Ctrl-C, the checkpoint
// interval) and resumes; a batch stops without a checkpoint and is run again.
std::vector<RunOutcome> run_world(const std::vector<const SceneSpec*>& scenes, const std::vector<RunOptions>& options,
                                  const BatchWorld& world, bool progress_on) {
  const auto t_start = Clock::now();
  const bool alone = scenes.size() == 1;
  const SceneSpec& first = *scenes.front();
  SimOptions sim_options = world.options;
  sim_options.retire_failed_scenes = !alone;  // one scene that blows up must not stop a batch
  Simulation sim(world.system, sim_options);
  const double dt = sim.dt();
  const long total = static_cast<long>(std::ceil(first.duration / dt - 1e-9));
  const long tick = std::max(1L, std::lround(first.outputs.observer_interval / dt));
  std::vector<SceneDriver> drivers;
  drivers.reserve(scenes.size());
  for (std::size_t k = 0; k < scenes.size(); ++k)
    drivers.emplace_back(*scenes[k], options[k], static_cast<int>(k), world, tick, dt);
  const MaterialTable& materials = world.system.materials;
  double world_particle_steps = 0;

  // every scene's view from one host copy of the world
  std::vector<const SceneTags*> all_tags;
  for (const SceneDriver& d : drivers) all_tags.push_back(&d.tags);
  auto refresh_views = [&]() {
    if (alone) {
      drivers.front().view = sim.snapshot();
      return;
    }
    std::vector<HostSnapshot> views = split_by_scene(sim.snapshot(), all_tags);
    for (std::size_t k = 0; k < drivers.size(); ++k) drivers[k].view = std::move(views[k]);
  };
  std::size_t retired_seen = 0;  // of the world's retired scenes, those the drivers were told of
  auto tell_retired = [&]() {
    for (; retired_seen < sim.retired_scenes().size(); ++retired_seen) {
      const RetiredScene& r = sim.retired_scenes()[retired_seen];
      drivers[r.scene].retire(r, static_cast<int>(drivers.size()));
    }
  };
  auto add_due = [&]() {
    std::vector<ParticleSpec> pending;
    int next_global = sim.next_tag();
    for (SceneDriver& d : drivers)
      d.insertions_due(sim.steps(), sim.time(), next_global, pending, sim.box(), materials, !alone);
    for (SceneDriver& d : drivers) {
      if (d.insertion_failure.empty()) continue;
      const std::string why = std::exchange(d.insertion_failure, {});
      d.failed_as_input = true;
      try {
        sim.retire_scene(d.index, why);
      } catch (const SimulationError&) {  // no other scene runs on: the batch fails as the scene alone would
        throw InputError("scene " + std::to_string(d.index) + " of the batch: " + why);
      }
    }
    tell_retired();
    if (!pending.empty()) sim.add_particles(pending);  // one rebuild, of the scenes that got particles
  };
  SceneDriver& one = drivers.front();
  // The checkpoint (in the first scene's directory) holds the world and every scene's driver, so that a
  // batch resumes as a scene alone does. A batch's keys of scene k start with "scene<k>." (a scene alone
  // keeps the unprefixed keys of earlier versions) and "batch" lists the scenes' directories, tags and
  // failures; batch_checkpoint.json beside it lists the directories for a sweep (core/sweep).
  auto prefix = [&](std::size_t k) { return alone ? std::string() : "scene" + std::to_string(k) + "."; };
  auto checkpoint = [&]() {
    ArchiveWriter w;
    sim.save_state(w);
    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    nlohmann::json batch = nlohmann::json::array();  // a batch's scenes: directory, failure, tags
    for (std::size_t k = 0; k < drivers.size(); ++k) {
      const SceneDriver& d = drivers[k];
      const std::string pre = prefix(k);
      DriverState copy = d.st;
      copy.wall_before = d.st.wall_before + wall;
      w.put_string(pre + "driver", copy.to_json().dump());
      w.put_string(pre + "scene", d.scene.resolved_json);
      if (d.perc) w.put_string(pre + "percolation", d.perc->state().dump());
      if (d.screen) w.put_string(pre + "screen", d.screen->state().dump());
      nlohmann::json fs = nlohmann::json::array();
      for (const Feeder& f : d.feeders) fs.push_back(f.state());
      w.put_string(pre + "feeders", fs.dump());
      if (!alone)
        batch.push_back({{"out", absolute_normal_path(d.paths.dir)},
                         {"failed", d.failed},
                         {"failed_at_start", d.failed_at_start},
                         {"failed_as_input", d.failed_as_input},
                         {"tags", d.tags.globals()}});
    }
    if (!alone) w.put_string("batch", batch.dump());
    // the list first: killed between the two writes, a list without a checkpoint is ignored (the case is
    // pending), while a batch checkpoint without its list would be taken for a single run's
    if (!alone) {
      nlohmann::json dirs = nlohmann::json::array();
      for (const auto& b : batch) dirs.push_back(b["out"]);
      write_file_atomic(one.paths.batch_checkpoint_list(), nlohmann::json{{"scenes", dirs}}.dump(1) + "\n");
    }
    write_file_atomic(one.paths.checkpoint(), w.bytes());
    for (const SceneDriver& d : drivers)
      if (d.failed.empty()) d.write_series_files();
  };

  if (one.opt.resume) {
    const std::string what = one.paths.checkpoint();
    const ArchiveReader r = ArchiveReader::from_file(what);
    const nlohmann::json batch = r.has("batch") ? nlohmann::json::parse(r.string("batch")) : nlohmann::json();
    const std::size_t saved = batch.is_null() ? 1 : batch.size();
    if (saved != drivers.size())
      throw InputError(what + ": was written by a run of " + std::to_string(saved) + " scene(s), not of the " +
                       std::to_string(drivers.size()) + " given");
    for (std::size_t k = 0; k < drivers.size(); ++k) {
      const SceneDriver& d = drivers[k];
      if (r.string(prefix(k) + "scene") != d.scene.resolved_json)
        throw InputError(what + ": was written for a different scene (or different overrides) than " +
                         (alone ? d.opt.scene_source : "case " + std::to_string(k) + " of the batch"));
      if (!alone && batch[k]["out"].get<std::string>() != absolute_normal_path(d.paths.dir))
        throw InputError(what + ": case " + std::to_string(k) + " of the batch wrote to " +
                         batch[k]["out"].get<std::string>() + ", not " + d.paths.dir);
    }
    sim.load_state(r);
    for (std::size_t k = 0; k < drivers.size(); ++k) {
      SceneDriver& d = drivers[k];
      const std::string pre = prefix(k);
      d.st.from_json(nlohmann::json::parse(r.string(pre + "driver")));
      if (alone)
        for (int t = 0; t < sim.next_tag(); ++t) d.tags.add(t);
      else
        for (const int t : batch[k]["tags"]) d.tags.add(t);
      if (!alone) {
        d.failed = batch[k]["failed"].get<std::string>();
        d.failed_at_start = batch[k].value("failed_at_start", false);
        d.failed_as_input = batch[k].value("failed_as_input", false);
      }
      if (!d.failed.empty()) d.write_failure(static_cast<int>(drivers.size()));  // run_batch cleared error.json
      if (d.perc) d.perc->restore(nlohmann::json::parse(r.string(pre + "percolation")));
      if (d.screen) d.screen->restore(nlohmann::json::parse(r.string(pre + "screen")));
      const nlohmann::json fs = nlohmann::json::parse(r.string(pre + "feeders"));
      for (std::size_t f = 0; f < d.feeders.size(); ++f) d.feeders[f].restore(fs.at(f));
    }
    if (progress_on)
      std::cerr << "sievelab " << (alone ? "run" : "batch") << ": resuming at t = " << sim.time() << " s (step "
                << sim.steps() << ")\n";
    refresh_views();
  } else {
    if (alone) {
      one.check_insertions(false);  // the first insertion's own error stops the run
    } else {
      std::string first_error;
      for (SceneDriver& d : drivers) try {
          d.check_insertions(true);
        } catch (const InputError& e) {
          if (first_error.empty()) first_error = "scene " + std::to_string(d.index) + " of the batch: " + e.what();
          d.take_out(e.what(), static_cast<int>(drivers.size()));
        }
      const bool any_left = std::any_of(drivers.begin(), drivers.end(), [](const SceneDriver& d) { return d.failed.empty(); });
      if (!any_left) throw InputError(first_error);
    }
    refresh_views();
    add_due();
    for (SceneDriver& d : drivers) d.snapshot(sim);
  }
  if (progress_on) {
    std::cerr << "sievelab run: " << (alone ? "scene '" + first.name + "'" : std::to_string(drivers.size()) + " scenes in one batch")
              << ", dt = " << dt << " s (rule " << sim.dt_rule() << " s), " << total << " steps, " << ExecSpace::name()
              << ", output in " << (alone ? one.paths.dir : "the scenes' directories") << "\n";
  }

  if (one.opt.profile) sim.profile().enable();
  Progress progress(total * dt, progress_on, sim.time());
  auto last_checkpoint = Clock::now();
  const long steps_at_start = sim.steps();
  retired_seen = sim.retired_scenes().size();  // a resumed batch's drivers know theirs from the checkpoint
  while (sim.steps() < total) {
    const long n = std::min(tick - sim.steps() % tick, total - sim.steps());
    for (SceneDriver& d : drivers) d.st.particle_steps += static_cast<double>(n) * d.view.size();
    world_particle_steps += static_cast<double>(n) * sim.size();
    sim.step(n);
    tell_retired();
    if (sim.steps() % tick != 0 && sim.steps() != total) continue;
    const double t = sim.time();
    refresh_views();
    for (SceneDriver& d : drivers) {
      ++d.st.ticks;
      d.on_sample(t);
    }
    const auto removed = sim.apply_sinks(world.sinks);
    if (!removed.empty()) refresh_views();
    for (SceneDriver& d : drivers) d.on_removed(removed, t);
    add_due();
    for (SceneDriver& d : drivers) {
      if (!d.failed.empty()) continue;
      d.st.series.push_back({t, static_cast<int>(d.view.size()), kinetic_energy(d.view),
                             static_cast<long>(d.st.removed.size()), d.perc ? d.perc->passed() : 0});
      const long snap_ticks =
          d.scene.outputs.snapshot_interval > 0
              ? std::max(1L, std::lround(d.scene.outputs.snapshot_interval / (tick * dt)))
              : 0;
      if (snap_ticks > 0 && d.st.ticks % snap_ticks == 0) d.snapshot(sim);
    }
    progress.update(t, sim.steps() - steps_at_start);
    const bool stop = stop_requested().load() ||
                      (one.opt.stop_after_steps > 0 && sim.steps() >= one.opt.stop_after_steps && sim.steps() < total);
    const bool due = first.outputs.checkpoint_interval > 0 &&
                     std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= first.outputs.checkpoint_interval;
    if (stop || due) {
      checkpoint();
      last_checkpoint = Clock::now();
    }
    if (stop) {
      if (progress_on)
        std::cerr << "sievelab " << (alone ? "run" : "batch") << ": stopped at t = " << t << " s (step " << sim.steps()
                  << "); checkpoint in " << one.paths.checkpoint() << "; continue with --resume\n";
      std::vector<RunOutcome> out(drivers.size());
      for (auto& o : out) o.steps = sim.steps(), o.time = t;
      return out;
    }
  }
  Kokkos::fence();
  sim.profile().mark(StepProfile::Host);
  if (sim.profile().on() && progress_on) std::cerr << "sievelab run: time by phase\n" << sim.profile().table();
  std::vector<RunOutcome> outcomes;
  for (SceneDriver& d : drivers) {
    RunOutcome out;
    out.steps = sim.steps();
    out.time = sim.time();
    if (!d.failed.empty()) {
      out.error = d.failed;
      outcomes.push_back(out);
      continue;
    }
    d.snapshot(sim);
    d.write_series_files();
    const double wall = d.st.wall_before + std::chrono::duration<double>(Clock::now() - t_start).count();
    out.completed = true;
    out.summary = d.summary(sim, wall, world_particle_steps, static_cast<int>(drivers.size()));
    write_file_atomic(d.paths.summary(), out.summary.dump(2) + "\n");
    outcomes.push_back(out);
  }
  fs::remove(one.paths.checkpoint());  // every scene is finished or failed
  fs::remove(one.paths.batch_checkpoint_list());
  return outcomes;
}

}  // namespace

std::vector<RunOutcome> run_batch(const std::vector<const SceneSpec*>& scenes, const std::vector<RunOptions>& options) {
  if (scenes.size() != options.size()) throw InputError("run_batch: one RunOptions per scene");
  if (scenes.empty()) return {};
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    if (options[k].resume != options[0].resume) throw InputError("run_batch: resume all scenes of a batch or none");
    for (std::size_t j = 0; j < k; ++j)
      if (fs::weakly_canonical(options[j].out_dir) == fs::weakly_canonical(options[k].out_dir))
        throw InputError("scenes " + std::to_string(j) + " and " + std::to_string(k) + " of the batch share the run directory " +
                         options[k].out_dir);
    // a batch's checkpoint is in its first scene's directory
    check_run_directory(RunPaths{options[k].out_dir}, options[k].resume && k == 0);
    fs::remove(RunPaths{options[k].out_dir}.error());
  }
  try {
    const BatchWorld world = make_batch_world(scenes);
    bool progress = false;
    for (const auto& o : options) progress = progress || o.progress;
    return run_world(scenes, options, world, progress);
  } catch (const std::exception& e) {
    // the error may be another scene's of the batch (SimulationError names it)
    const std::string kind = dynamic_cast<const InputError*>(&e) ? "input" : "simulation";
    for (std::size_t k = 0; k < scenes.size(); ++k)
      write_error(RunPaths{options[k].out_dir}, kind, e.what(), *scenes[k], options[k], static_cast<int>(scenes.size()));
    throw;
  }
}

RunOutcome run_scene(const SceneSpec& scene, const RunOptions& opt) { return run_batch({&scene}, {opt}).front(); }

}  // namespace sievelab
