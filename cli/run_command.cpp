// `sievelab run [SCENE.toml] --out DIR [--resume] [--set key=value ...]`: runs a scene file (or, with no
// argument, the built-in default scene, scenarios/default.toml compiled in) into a run directory.
// Ctrl-C stops at the next observer sample with a checkpoint; --resume continues it exactly.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <csignal>
#include <ctime>
#include <iostream>

#include "cli/builtin_scenes.hpp"
#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/run/scene_run.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab::cli {

namespace {

struct RunArgs {
  std::string scene;
  std::string out;
  bool resume = false;
  bool quiet = false;
  std::vector<std::string> overrides;
  long stop_after = 0;
  bool profile = false;
};

std::string default_run_dir(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + name + "-" + stamp;
}

extern "C" void on_interrupt(int) {
  stop_requested().store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

int run(const RunArgs& a) {
  SceneSpec scene;
  std::string source;
  if (a.scene.empty()) {
    scene = parse_scene(kDefaultSceneToml, "built-in:default", a.overrides);
    source = "built-in:default (scenarios/default.toml)";
  } else {
    scene = load_scene(a.scene, a.overrides);
    source = a.scene;
  }
  if (a.resume && a.out.empty()) throw InputError("--resume needs --out DIR (the run directory to continue)");
  RunOptions opt;
  opt.out_dir = a.out.empty() ? default_run_dir(scene.name) : a.out;
  opt.resume = a.resume;
  opt.progress = !a.quiet;
  opt.scene_source = source;
  opt.stop_after_steps = a.stop_after;
  opt.profile = a.profile;

  Kokkos::ScopeGuard kokkos;
  std::signal(SIGINT, on_interrupt);
  const RunOutcome out = run_scene(scene, opt);
  std::signal(SIGINT, SIG_DFL);
  if (!out.completed) {
    std::cerr << "sievelab run: interrupted; resume with: sievelab run " << (a.scene.empty() ? "" : a.scene + " ")
              << "--out " << opt.out_dir << " --resume\n";
    return 130;
  }
  std::cerr << "sievelab run: done in " << out.summary["wall_time_s"].get<double>() << " s; results in " << opt.out_dir
            << "/summary.json\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scene file (default: the built-in small vibrated percolation bed) into a run directory");
  cmd->add_option("scene", a->scene, "scene file (TOML, see docs/scene-format.md); none: the built-in default");
  cmd->add_option("--out", a->out, "run directory (default runs/<scene name>-<time>)");
  cmd->add_flag("--resume", a->resume, "continue the interrupted run in --out from its checkpoint");
  cmd->add_option("--set", a->overrides, "override a scene value: dotted.key=value (TOML value), repeatable");
  cmd->add_option("--stop-after-steps", a->stop_after, "stop with a checkpoint after this many steps (as Ctrl-C)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_flag("--profile", a->profile, "time each phase (fences the device between phases); a table at the end, \"profile_s\" in summary.json");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sievelab::cli
