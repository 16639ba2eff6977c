// `sievelab batch BASE.toml --cases FILE --out DIR [--set key=value ...]`: runs many variants of one scene
// batched in one world (core/run/batch_world.hpp), so that small scenes together fill a GPU. FILE holds
// one case per line, its overrides separated by spaces, or by tabs when a value holds spaces
// (dotted.key=value, as --set); blank lines and
// lines starting with # are skipped. Case k (counting the cases from 0) runs into DIR/case_<k>, an
// ordinary run directory, or into the directory a token out=PATH on its line names (a sweep places its
// cases so). A batch stopped by Ctrl-C keeps a checkpoint (in its first case's directory); --resume
// continues it. A case that fails (its overlap limit, a blow-up, or before the start: particles that
// cannot fit their insertion region) is taken out and its error written to its error.json; the others run
// on, and the command exits with 1.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/run/scene_run.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab::cli {

namespace {

struct BatchArgs {
  std::string scene, cases, out;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool profile = false;
  bool resume = false;
};

extern "C" void on_batch_interrupt(int) {
  stop_requested().store(true);
  std::signal(SIGINT, SIG_DFL);
}

std::vector<std::vector<std::string>> read_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the case list");
  std::vector<std::vector<std::string>> cases;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::string w;
    if (line.find('\t') != std::string::npos) {  // tab-separated: values may hold spaces
      std::istringstream fields(line);
      while (std::getline(fields, w, '\t'))
        if (!w.empty()) c.push_back(w);
    } else {
      std::istringstream words(line);
      while (words >> w) c.push_back(w);
    }
    if (c.empty() || c.front()[0] == '#') continue;
    for (const auto& o : c)
      if (o.find('=') == std::string::npos)
        throw InputError(path + ": case " + std::to_string(cases.size()) + ": '" + o + "' is not dotted.key=value");
    cases.push_back(c);
  }
  if (cases.empty()) throw InputError(path + ": no cases");
  return cases;
}

int batch(const BatchArgs& a) {
  const auto cases = read_cases(a.cases);
  std::vector<SceneSpec> scenes;
  std::vector<RunOptions> options;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::vector<std::string> o = a.overrides;
    char name[32];
    std::snprintf(name, sizeof name, "/case_%04zu", k);
    std::string dir = a.out + name;
    for (const auto& token : cases[k]) {
      if (token.rfind("out=", 0) == 0) dir = token.substr(4);
      else o.push_back(token);
    }
    try {
      scenes.push_back(load_scene(a.scene, o));
    } catch (const InputError& e) {  // say which line of the case list
      throw InputError(a.cases + ": case " + std::to_string(k) + ": " + e.what());
    }
    RunOptions r;
    r.out_dir = dir;
    r.progress = !a.quiet && k == 0;
    r.profile = a.profile;
    r.scene_source = a.scene;
    r.resume = a.resume;
    options.push_back(r);
  }
  std::vector<const SceneSpec*> ptrs;
  for (const auto& s : scenes) ptrs.push_back(&s);
  Kokkos::ScopeGuard kokkos;
  std::signal(SIGINT, on_batch_interrupt);
  const auto out = run_batch(ptrs, options);
  std::signal(SIGINT, SIG_DFL);
  std::vector<std::size_t> failed;
  const RunOutcome* done = nullptr;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!out[k].error.empty()) failed.push_back(k);
    else if (!out[k].completed) {
      std::cerr << "sievelab batch: interrupted; its checkpoint is in " << options.front().out_dir
                << "/checkpoint.svl: the same command with --resume continues it\n";
      return 130;
    } else if (!done) done = &out[k];
  }
  for (const std::size_t k : failed)
    std::cerr << "sievelab batch: case " << k << " failed (" << options[k].out_dir << "/error.json): " << out[k].error << "\n";
  std::cerr << "sievelab batch: " << out.size() - failed.size() << " of " << out.size() << " scenes done";
  if (done) std::cerr << " in " << done->summary["wall_time_s"].get<double>() << " s";
  std::cerr << "; results in their run directories (" << a.out << "/case_*/summary.json unless out= moved them)\n";
  return failed.empty() ? 0 : 1;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand("batch", "Run many variants of a scene batched in one world (fills a GPU)");
  cmd->add_option("scene", a->scene, "base scene file (TOML)")->required();
  cmd->add_option("--cases", a->cases, "case list: one case per line, overrides dotted.key=value separated by spaces")
      ->required();
  cmd->add_option("--out", a->out, "directory of the cases' run directories (case_0000, case_0001, ...; out=PATH on a case's line instead)")
      ->required();
  cmd->add_option("--set", a->overrides, "override for every case: dotted.key=value, repeatable");
  cmd->add_flag("--resume", a->resume, "continue an interrupted batch from its checkpoint (in the first case's directory)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_flag("--profile", a->profile, "time each phase of the batch (fences the device between phases)");
  cmd->callback([a]() {
    const int rc = batch(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sievelab::cli
