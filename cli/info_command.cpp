// `sievelab info RUNDIR`: what a run directory holds: the scene, whether the run finished, its size and
// speed, its results (percolation and segregation keys when present) and its output files.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/io/archive.hpp"

namespace sievelab::cli {

namespace {

namespace fs = std::filesystem;

void print_if(const nlohmann::json& j, const char* key, const char* label, const char* unit = "") {
  if (!j.contains(key) || j[key].is_null()) return;
  std::cout << "  " << label << ": " << j[key].dump() << (unit[0] ? " " : "") << unit << "\n";
}

int info(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a directory");
  const std::string summary = dir + "/summary.json", ckpt = dir + "/checkpoint.svl";
  if (fs::exists(summary)) {
    std::ifstream in(summary);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(summary + ": not valid JSON (" + e.what() + ")");
    }
    std::cout << dir << ": finished run of scene '" << j.value("scene", "?") << "' (" << j.value("scene_file", "?")
              << ")\n";
    print_if(j, "description", "description");
    print_if(j, "version", "sievelab version");
    print_if(j, "backend", "backend");
    print_if(j, "steps", "steps");
    print_if(j, "dt_s", "time step", "s");
    print_if(j, "simulated_time_s", "simulated time", "s");
    print_if(j, "wall_time_s", "wall time", "s");
    print_if(j, "particle_steps_per_s", "particle-steps per second");
    print_if(j, "n_particles", "particles at the end");
    print_if(j, "n_inserted", "particles inserted");
    print_if(j, "n_removed", "particles removed by sinks");
    if (j.contains("vp")) {
      std::cout << "  percolation (chapter 3):\n";
      print_if(j, "size_ratio_d_over_D", "  d/D");
      print_if(j, "amplitude_over_D", "  A/D");
      print_if(j, "frequency_hz", "  f", "Hz");
      print_if(j, "vb", "  Vb");
      print_if(j, "vp", "  Vp (Eq. 3.6)");
      print_if(j, "vp_sem", "  Vp standard error");
      print_if(j, "er_cm2_per_s", "  Er (Eq. 3.7)", "cm^2/s");
      print_if(j, "er_fit_r_squared", "  Er fit R^2");
      print_if(j, "n0", "  N0");
      print_if(j, "fraction_passed", "  fraction passed");
      print_if(j, "n_jammed", "  jammed in the bed");
    }
    if (j.contains("segregation_index")) {
      std::cout << "  segregation:\n";
      print_if(j, "segregation_index", "  index (> 0: large on top)");
      print_if(j, "segregation_top_bottom", "  top-bottom fraction difference");
    }
  } else if (fs::exists(ckpt)) {
    const ArchiveReader r = ArchiveReader::from_file(ckpt);
    std::cout << dir << ": interrupted run, checkpoint at t = " << r.scalar_double("sim.time") << " s (step "
              << r.scalar_int("sim.steps") << ", " << r.scalar_int("sim.np") << " particles); continue it with "
              << "sievelab run <scene> --out " << dir << " --resume\n";
  } else if (fs::exists(dir + "/error.json")) {
    std::ifstream in(dir + "/error.json");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    std::cout << dir << ": run of scene '" << j.value("scene", "?") << "' stopped with an error:\n  "
              << j.value("error", "(unreadable error.json)") << "\n";
  } else {
    throw InputError(dir + ": neither summary.json nor checkpoint.svl; not a sievelab run directory");
  }
  long snaps = 0;
  if (fs::is_directory(dir + "/snapshots"))
    for (const auto& e : fs::directory_iterator(dir + "/snapshots"))
      if (e.path().extension() == ".h5") ++snaps;
  std::cout << "  files: " << snaps << " HDF5 snapshots in snapshots/ (H5MD)";
  if (fs::exists(dir + "/snapshots.xmf")) std::cout << ", snapshots.xmf (open in ParaView)";
  for (const char* f : {"observers.csv", "removed.csv", "percolation_passes.csv", "percolation_dispersion.csv"})
    if (fs::exists(dir + "/" + f)) std::cout << ", " << f;
  std::cout << "\n";
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Summarise a run directory");
  cmd->add_option("rundir", *dir, "run directory")->required();
  cmd->callback([dir]() { info(*dir); });
}

}  // namespace sievelab::cli
