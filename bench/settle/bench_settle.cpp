// Benchmark: scene "settle" (core/scenes/settle.hpp; bench/liggghts/settle.in mirrors it).
//   bench_settle N STEPS   → one JSON object on stdout
// Reports particle-steps per second over the whole run (lattice → falling → settled bed), the same for the
// last quarter of the steps (dense bed), the bytes per particle of the engine's arrays, and the peak RSS.
#include <Kokkos_Core.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <string>
#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/scenes/settle.hpp"
#include "core/simulation.hpp"

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_settle N STEPS [dense] [mixed] [minblocks=2|4] [pairblocks=-1|0|1] [blocksplit=K] [walls=all] [list=padded|compressed] [chunks=0|1] [regions=-1|0|N] [asfor=0|1] [profile]\n"
                         "  dense: the spheres start touching on a simple-cubic lattice in a cube-shaped block (spacing\n"
                         "  = diameter, no jitter), so every step has ~3 contacts per sphere in a dense bed from the first\n"
                         "  step (the 'touching spheres' benchmark of GPU DEM codes); default: the loose settle lattice\n"
                         "  mixed: FP32 pair-force arithmetic (SimOptions::precision = Mixed); default FP64\n"
                         "  minblocks=2|4: CUDA launch bounds on the pair kernel (SimOptions::pair_min_blocks)\n"
                         "  pairblocks=-1|0|1: host pair forces in blocks of rows or through per-thread copies\n"
                         "    (SimOptions::pair_blocks; -1, the default: the backend's choice)\n"
                         "  blocksplit=K: those blocks span/K rows long, in K + 1 colors (SimOptions::pair_block_split)\n"
                         "  walls=all: the wall kernel visits every row, not only those near a wall\n"
                         "    (SimOptions::walls_visit_every_row; the same forces)\n"
                         "  list=padded|compressed: the neighbour list's layout (SimOptions::compressed_list; default:\n"
                         "    the backend's choice; the same forces)\n"
                         "  chunks=0|1: host pair forces in vectorised chunks of contacts or one contact after the other\n"
                         "    (SimOptions::pair_chunks; default: chunked on the host; the same forces)\n"
                         "  regions=-1|0|N: pair blocks as one region of rows a thread (auto), colors only, or N regions\n"
                         "    (SimOptions::pair_regions; the same forces within round-off)\n"
                         "  asfor=0|1: the step's threshold monitors as parallel_reduce or as parallel_for with atomics\n"
                         "    (SimOptions::reductions_as_for; default: the backend's, reduce until measured; the same forces)\n"
                         "  profile: time each phase of the step (fences between phases: a little slower), in \"profile\"\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const long steps = std::atol(argv[2]);
  bool dense = false, mixed = false;
  int min_blocks = 0, pair_blocks = -1, block_split = 0;
  bool walls_all = false, profile = false;
  int compressed_list = -1, pair_chunks = -1, pair_regions = -1, as_for = -1;
  for (int a = 3; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "dense") dense = true;
    else if (arg == "mixed") mixed = true;
    else if (arg == "minblocks=2" || arg == "minblocks=4") min_blocks = arg.back() - '0';
    else if (arg == "pairblocks=-1" || arg == "pairblocks=0" || arg == "pairblocks=1") pair_blocks = std::stoi(arg.substr(11));
    else if (arg.rfind("blocksplit=", 0) == 0 && std::atoi(arg.c_str() + 11) >= 1 && std::atoi(arg.c_str() + 11) <= 64)
      block_split = std::atoi(arg.c_str() + 11);
    else if (arg == "walls=all") walls_all = true;
    else if (arg == "profile") profile = true;
    else if (arg == "list=padded" || arg == "list=compressed") compressed_list = arg == "list=compressed";
    else if (arg == "chunks=0" || arg == "chunks=1") pair_chunks = arg.back() - '0';
    else if (arg == "asfor=0" || arg == "asfor=1") as_for = arg.back() - '0';
    else if (arg.rfind("regions=", 0) == 0 && std::atoi(arg.c_str() + 8) >= -1 && std::atoi(arg.c_str() + 8) <= 64)
      pair_regions = std::atoi(arg.c_str() + 8);
    else {
      std::fprintf(stderr, "bench_settle: unknown argument '%s' (dense, mixed, minblocks=2, minblocks=4, pairblocks=-1|0|1, blocksplit=1..64, walls=all, list=padded|compressed, chunks=0|1, regions=-1|0|N, asfor=0|1, profile)\n", argv[a]);
      return 2;
    }
  }
  sievelab::SimOptions opt;
  opt.precision = mixed ? sievelab::Precision::Mixed : sievelab::Precision::Double;
  opt.pair_min_blocks = min_blocks;
  opt.pair_blocks = pair_blocks;
  opt.pair_block_split = block_split;
  opt.walls_visit_every_row = walls_all;
  opt.compressed_list = compressed_list;
  opt.pair_chunks = pair_chunks;
  opt.pair_regions = pair_regions;
  opt.reductions_as_for = as_for;
  sievelab::SettleParams sp;
  sp.n = n;
  if (dense) {
    sp.spacing = sp.diameter;
    sp.jitter = 0;
    sp.side = sp.spacing * std::max(3.0, std::round(std::cbrt(static_cast<double>(n))));
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  sievelab::Simulation sim(sievelab::settle_scene(sp), opt);  // the spec moved in: no second copy of the particles
  if (profile) sim.profile().enable();
  Kokkos::fence();
  const auto t1 = clock::now();
  const long first = steps - steps / 4;
  sim.step(first);
  Kokkos::fence();
  const auto t2 = clock::now();
  const long rebuilds_mid = sim.rebuilds();
  sim.step(steps - first);
  Kokkos::fence();
  const auto t3 = clock::now();
  const double loop = std::chrono::duration<double>(t3 - t1).count();
  const double tail = std::chrono::duration<double>(t3 - t2).count();
  std::vector<int> contacts, wall_contacts;
  sim.contact_counts(contacts, wall_contacts);
  long total = 0;
  for (int c : contacts) total += c;
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  nlohmann::json j;
  j["code"] = "sievelab";
  j["backend"] = sievelab::ExecSpace::name();
  j["threads"] = sievelab::ExecSpace::concurrency();
  j["n"] = n;
  j["precision"] = mixed ? "mixed (FP32 pair forces)" : "FP64";
  j["pair_min_blocks"] = min_blocks;
  j["pair_blocks_option"] = pair_blocks;
  j["pair_block_split_option"] = block_split;
  j["pair_chunks_option"] = pair_chunks;
  j["pair_regions_option"] = pair_regions;
  j["reductions_as_for_option"] = as_for;
  j["pair_regions_last"] = sim.pair_block_plan().regions;
  j["pair_block_colors_last"] = sim.pair_block_colors();
  j["start"] = dense ? "dense: touching simple-cubic block" : "loose settle lattice (free fall first)";
  j["box_side_m"] = sp.side;
  j["steps"] = steps;
  j["dt_s"] = sim.dt();
  j["setup_time_s"] = std::chrono::duration<double>(t1 - t0).count();
  j["loop_time_s"] = loop;
  j["particle_steps_per_s"] = n * static_cast<double>(steps) / loop;
  j["particle_steps_per_s_last_quarter"] = n * static_cast<double>(steps - first) / tail;
  j["neighbor_rebuilds"] = sim.rebuilds();
  j["neighbor_rebuilds_last_quarter"] = sim.rebuilds() - rebuilds_mid;
  j["neighbor_capacity"] = sim.neighbors().capacity;  // padded: slots per row; compressed: the widest row
  j["neighbor_list_layout"] = sim.neighbors().compressed ? "compressed" : "padded";
  j["neighbor_entries_per_particle"] = static_cast<double>(sim.neighbors().entries()) / n;
  j["pair_block_rows_last"] = sim.pair_block_rows();  // 0: the last list's pair forces went through scatter views
  j["force_evaluations_in_blocks"] = sim.force_evaluations_in_blocks();
  j["walls_visit_every_row"] = walls_all;
  j["wall_rows_last"] = sim.wall_rows();  // rows the wall kernel visited for the last list
  j["bytes_per_particle_arrays"] = sim.bytes_per_particle();
  if (profile) j["profile_s"] = sim.profile().to_json();
  j["max_rss_mb"] = ru.ru_maxrss / 1024.0;
  j["contacts_per_particle"] = static_cast<double>(total) / n;
  j["final_max_z_mm"] = sievelab::bed_top(sim.snapshot()) * 1e3;
  j["kinetic_energy_J"] = sim.kinetic_energy();
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
