// `sievelab run`: runs a scene and writes its results to a run directory.
// Until scene files exist (issue 3), the scenes are built in: "settle" (a poured, settled bed).
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/analysis.hpp"
#include "core/errors.hpp"
#include "core/io/atomic_write.hpp"
#include "core/progress.hpp"
#include "core/scenes/settle.hpp"
#include "core/simulation.hpp"
#include "core/version.hpp"

namespace sievelab::cli {

namespace {

struct RunArgs {
  std::string scene = "settle";
  std::string out;
  int n = 2000;
  double side_mm = 20.0;
  double duration = 0.4;
  double dt = 0;
  bool force_dt = false;
  bool quiet = false;
};

std::string default_run_dir(const std::string& scene) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + scene + "-" + stamp;
}

int run(const RunArgs& a) {
  if (a.scene != "settle")
    throw InputError("unknown scene '" + a.scene + "': the built-in scenes are: settle (scene files come with issue 3)");
  if (!(a.duration > 0)) throw InputError("--time must be > 0 (s)");
  const std::string dir = a.out.empty() ? default_run_dir(a.scene) : a.out;

  Kokkos::ScopeGuard kokkos;
  SettleParams sp;
  sp.n = a.n;
  sp.side = a.side_mm * 1e-3;
  SystemSpec spec = settle_scene(sp);
  SimOptions opt;
  opt.dt = a.dt;
  opt.force_dt = a.force_dt;
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(spec, opt);
  const long nsteps = static_cast<long>(std::ceil(a.duration / sim.dt()));
  std::cerr << "sievelab run: scene '" << a.scene << "', " << sim.size() << " particles, dt = " << sim.dt()
            << " s, " << nsteps << " steps on " << ExecSpace::name() << "\n";
  Progress progress(nsteps * sim.dt(), !a.quiet);
  const long chunk = 500;
  for (long done = 0; done < nsteps; done += chunk) {
    sim.step(std::min(chunk, nsteps - done));
    progress.update(sim.time(), sim.steps());
  }
  Kokkos::fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const HostSnapshot h = sim.snapshot();
  std::vector<int> contacts, wall_contacts;
  sim.contact_counts(contacts, wall_contacts);
  const double top = bed_top(h);
  const double d = sp.diameter;
  const double lo = 2 * d, hi = top - 2 * d;
  nlohmann::json j;
  j["scene"] = a.scene;
  j["version"] = SIEVELAB_VERSION_STRING;
  j["backend"] = ExecSpace::name();
  j["n_particles"] = sim.size();
  j["steps"] = sim.steps();
  j["dt_s"] = sim.dt();
  j["dt_rule_s"] = sim.dt_rule();
  j["simulated_time_s"] = sim.time();
  j["wall_time_s"] = wall;
  j["particle_steps_per_s"] = sim.size() * static_cast<double>(sim.steps()) / wall;
  j["neighbor_rebuilds"] = sim.rebuilds();
  j["kinetic_energy_J"] = sim.kinetic_energy();
  j["bed_top_m"] = top;
  if (hi > lo) {
    j["packing_fraction"] = slab_solid_fraction(h, spec.box.length(0) * spec.box.length(1), lo, hi);
    j["coordination_number"] = mean_coordination(h, contacts, lo, hi);
    j["bulk_region_m"] = {lo, hi};
  }
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
  std::cout << j.dump(2) << "\n";
  std::cerr << "sievelab run: results in " << dir << "/summary.json\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene (default: the built-in settling bed) and write summary.json");
  cmd->add_option("scene", a->scene, "built-in scene name (settle)");
  cmd->add_option("--out", a->out, "run directory (default runs/<scene>-<time>)");
  cmd->add_option("--n", a->n, "number of particles")->check(CLI::PositiveNumber);
  cmd->add_option("--side-mm", a->side_mm, "box side in x and y (mm)")->check(CLI::PositiveNumber);
  cmd->add_option("--time", a->duration, "simulated time (s)");
  cmd->add_option("--dt", a->dt, "time step (s); default: the rule 0.1*sqrt(m/k)");
  cmd->add_flag("--force-dt", a->force_dt, "accept a dt above 3x the rule");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sievelab::cli
