// Table against exact solver in one run (issue 5, section 4): the whole-packing speed-up and the per-contact
// speed-up on the contacts of the settled bed.
//
// Per case (eta, alpha): the same reduced packing (packing_reduced.toml settings, bed of 12 D, mu = 0.3) is run
// for the same simulated time with the Fourier table (its contacts in vector loops, the default on a CPU), with the
// exact solver, and with the table one contact at a time inside the pair kernel (generation, settling; CPU time of
// the simulation phase, same number of steps). Then, on the table run's final bed, every pair whose circumscribed
// circles overlap (the pairs the DEM's pair kernel evaluates) is timed with the table lookup (thesis 7.2.3,
// Eq. 7.14 then Eq. 7.7; one contact at a time, and all in one vector loop with the gather of the bodies) and with the exact common-normal solver (Eq. 7.9), warm-started from the exact normal of
// the same pair one DEM step earlier (as in the DEM) and cold.
// Usage: superellipse_packing_speed OUT_PREFIX [max_time_s] [eta,alpha ...]  (writes OUT_PREFIX.json, .csv)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "bench_common.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/packing.hpp"
#include "core/superellipse/table_file.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace se = sievelab::superellipse;

namespace {

struct Pair {
  se::OrientedBody i, j;  // with the cosine and sine of the orientation, as the DEM keeps them per particle
  double previous_angle;  // exact normal angle one DEM step earlier
  bool touching;          // exact d_n > 0 now
};

// Best of `repeats` passes over the pairs, in ns per pair.
template <class F>
double ns_per_pair(const std::vector<Pair>& pairs, F f, double& sink, int repeats = 7) {
  return sievelab::bench::best_ns_per_item(pairs, f, sink, repeats);
}

se::PackSpec reduced_spec(double eta, double alpha, const std::string& model, double max_time,
                          bool vector_table_contacts = true) {
  se::PackSpec s;
  s.name = "packing_speed";
  s.species = {se::PackSpecies{eta, alpha, 1.0}};
  s.model = model;
  s.width = 16.0;
  s.fill_height = 50.0;
  s.target_height = 12.0;
  s.mu = 0.3;
  s.max_time = max_time;
  s.min_time = max_time;  // never stop early: both models run the same steps
  s.vector_table_contacts = vector_table_contacts;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUT_PREFIX [max_time_s] [eta,alpha ...]\n";
    return 2;
  }
  const std::string prefix = argv[1];
  const double max_time = argc > 2 ? std::atof(argv[2]) : 0.4;
  std::vector<std::pair<double, double>> cases;
  for (int k = 3; k < argc; ++k) {
    double e = 0, a = 0;
    if (std::sscanf(argv[k], "%lf,%lf", &e, &a) == 2) cases.push_back({e, a});
  }
  if (cases.empty()) cases = {{2.0, 1.5}, {3.0, 1.0}, {2.0, 2.5}, {1.5, 3.0}};
  const std::string table_dir = (std::filesystem::temp_directory_path() / "sievelab_packing_speed_tables").string();

  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream csv;
  csv << "eta,alpha,particles,steps,table_ms_per_step,exact_ms_per_step,whole_packing_speedup,pairs,touching,"
         "table_ns_per_pair,exact_warm_ns_per_pair,exact_cold_ns_per_pair,per_contact_speedup_vs_warm,"
         "per_contact_speedup_vs_cold,phi_table,phi_exact,table_batched_ns_per_pair,"
         "batched_per_contact_speedup_vs_warm,table_one_at_a_time_ms_per_step,whole_packing_speedup_one_at_a_time\n";
  double sink = 0.0;
  for (const auto& [eta, alpha] : cases) {
    nlohmann::json whole;
    se::PackResult table_run;
    double cpu_per_step[3] = {0, 0, 0};
    long steps[3] = {0, 0, 0};
    double phi[3] = {0, 0, 0};
    for (int m = 0; m < 3; ++m) {
      const std::string model = m == 1 ? "exact" : "table";
      se::PackResult r =
          se::run_packing(reduced_spec(eta, alpha, model, max_time, m == 0), table_dir, nullptr);
      steps[m] = r.summary["steps"];
      cpu_per_step[m] = r.summary["cpu_time_s"]["simulation"].get<double>() / steps[m];
      phi[m] = r.summary["packing_fraction"];
      whole[m == 2 ? "table_one_at_a_time" : model] = {{"particles", r.summary["particles"]},
                      {"steps", steps[m]},
                      {"neighbour_rebuilds", r.summary["neighbour_rebuilds"]},
                      {"cpu_s", r.summary["cpu_time_s"]["simulation"]},
                      {"wall_s", r.summary["wall_time_s"]["simulation"]},
                      {"cpu_ms_per_step", 1e3 * cpu_per_step[m]},
                      {"packing_fraction", phi[m]},
                      {"coordination_number", r.summary["coordination_number"]},
                      {"coordination_number_exact_geometry", r.summary["coordination_number_exact_geometry"]},
                      {"solver_failures", r.summary["solver_failures"]}};
      if (m == 0) table_run = std::move(r);
    }

    // The table run's final bed, and the same bed one DEM step later.
    const se::PackSpec spec = reduced_spec(eta, alpha, "table", max_time);
    const se::Shape shape = table_run.shapes[0];
    const se::Shape ref = se::make_shape(eta, alpha);
    const se::Shape unit = {ref.a / se::circumscribed_radius(ref), ref.b / se::circumscribed_radius(ref), eta};
    const se::FourierTableModel model = se::load_or_build_fourier_table(table_dir, {unit, unit}, spec.lambda);
    const se::FourierTableGrids grids = se::evaluate_fourier_table(model);
    const se::FourierTableView tv = grids.view(0.5 * spec.diameter);
    se::Dem2DSetup setup;
    setup.shapes = {shape};
    setup.material = {spec.youngs_modulus, spec.poisson_ratio, spec.youngs_modulus, spec.poisson_ratio,
                      spec.gamma_n,        spec.gamma_t,       spec.mu,             spec.mu_r};
    setup.density = spec.density;
    setup.thickness = spec.thickness * spec.diameter;
    setup.width = spec.width * spec.diameter;
    setup.dt = spec.dt;
    setup.method = se::ContactMethod::table;
    setup.tables[0] = {grids.values.n, grids.interleaved, 0.5 * spec.diameter};
    se::SuperellipseDem2D sim(setup, table_run.particles);
    const std::vector<se::Particle2D> before = sim.particles();
    sim.step(1);
    const std::vector<se::Particle2D> after = sim.particles();
    const double R = se::circumscribed_radius(shape);
    std::vector<Pair> pairs;
    int touching = 0;
    for (std::size_t a = 0; a < after.size(); ++a)
      for (std::size_t b = a + 1; b < after.size(); ++b) {
        const double dx = after[b].x - after[a].x, dy = after[b].y - after[a].y;
        if (dx * dx + dy * dy >= 4.0 * R * R) continue;
        const se::Body i0{shape, {before[a].x, before[a].y}, before[a].theta};
        const se::Body j0{shape, {before[b].x, before[b].y}, before[b].theta};
        const se::Body i1{shape, {after[a].x, after[a].y}, after[a].theta};
        const se::Body j1{shape, {after[b].x, after[b].y}, after[b].theta};
        const se::ContactGeometry g0 = se::solve_common_normal(i0, j0);
        const se::ContactGeometry g1 = se::solve_common_normal(i1, j1, true, g0.normal_angle);
        if (!g0.ok() || !g1.ok()) continue;
        pairs.push_back({se::oriented(i1), se::oriented(j1), g0.normal_angle, g1.depth > 0.0});
        touching += g1.depth > 0.0;
      }
    const double ns_table = ns_per_pair(pairs, [&tv](const Pair& p) { return se::table_contact(tv, p.i, p.j).depth; },
                                        sink);
    sievelab::bench::BatchedTable<Pair, &Pair::i, &Pair::j> batched(pairs.size());
    const double ns_batched = batched.best_ns_per_contact(tv, shape, pairs, sink, 7);
    const double ns_warm = ns_per_pair(
        pairs, [](const Pair& p) { return se::solve_common_normal(p.i, p.j, true, p.previous_angle).depth; }, sink);
    const double ns_cold =
        ns_per_pair(pairs, [](const Pair& p) { return se::solve_common_normal(p.i, p.j).depth; }, sink, 3);
    const double whole_speedup = cpu_per_step[1] / cpu_per_step[0];
    const double whole_speedup_one = cpu_per_step[1] / cpu_per_step[2];
    rows.push_back({{"eta", eta},
                    {"alpha", alpha},
                    {"whole_packing", whole},
                    {"whole_packing_speedup_cpu_per_step", whole_speedup},
                    {"whole_packing_speedup_one_at_a_time", whole_speedup_one},
                    {"per_contact",
                     {{"pairs", pairs.size()},
                      {"touching", touching},
                      {"table_ns", ns_table},
                      {"table_batched_ns", ns_batched},
                      {"batched_speedup_vs_warm", ns_warm / ns_batched},
                      {"batched_speedup_vs_cold", ns_cold / ns_batched},
                      {"exact_warm_ns", ns_warm},
                      {"exact_cold_ns", ns_cold},
                      {"speedup_vs_warm", ns_warm / ns_table},
                      {"speedup_vs_cold", ns_cold / ns_table}}}});
    char line[512];
    std::snprintf(line, sizeof line,
                  "%g,%g,%d,%ld,%.4f,%.4f,%.3f,%zu,%d,%.2f,%.2f,%.2f,%.3f,%.3f,%.5f,%.5f,%.2f,%.3f,%.4f,%.3f\n", eta,
                  alpha, sim.size(), steps[0], 1e3 * cpu_per_step[0], 1e3 * cpu_per_step[1], whole_speedup,
                  pairs.size(), touching, ns_table, ns_warm, ns_cold, ns_warm / ns_table, ns_cold / ns_table,
                  phi[0], phi[1], ns_batched, ns_warm / ns_batched, 1e3 * cpu_per_step[2], whole_speedup_one);
    csv << line;
    std::cerr << line;
  }
  const nlohmann::json out = {
      {"benchmark", "superellipse_packing_speed (issue 5, section 4: table against exact, per contact and whole "
                    "packing, one run)"},
      {"machine", sievelab::bench::machine_json()},
      {"command", sievelab::bench::command_line(argc, argv)},
      {"build", "Release, Kokkos Serial, one thread"},
      {"scene", "16 D wide, generated in 50 D, bed of 12 D, mu = 0.3, Table 7-3 material, dt = 1e-5 s, lambda = 0.02"},
      {"units", "whole packing: CPU ms per step of the simulation phase (same steps for both models); per contact: "
                "ns per pair (geometry: d_n, normal, contact point) over the pairs of the final bed whose "
                "circumscribed circles overlap"},
      {"checksum", sink},
      {"rows", rows}};
  sievelab::write_file_atomic(prefix + ".json", out.dump(1) + "\n");
  sievelab::write_file_atomic(prefix + ".csv", csv.str());
  std::cout << out.dump(1) << "\n";
  return 0;
}
