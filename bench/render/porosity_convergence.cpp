// Voxel-size convergence of the porosity voxelisation (issue 7 section 3): at several voxels per radius,
// the error of a single sphere's volume (5 random centres), of a simple-cubic lattice against pi/6 (on
// and off the voxel grid) and of a random packing against a Monte Carlo estimate (4 million points),
// with OpenVDB's levelSetVolume alongside. Prints JSON (bench/results/porosity_convergence.json).
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include "bench/common/machine_info.hpp"
#include "bench/render/lscpu.hpp"
#include "core/porosity/monte_carlo.hpp"
#include "core/porosity/voxel_porosity.hpp"
#include "tests/porosity/sphere_sets.hpp"

using namespace sievelab;

int main() {
  nlohmann::json out;
  out["machine"] = bench::machine_info();
  out["lscpu"] = bench::lscpu_summary();
  const porosity::SphereSet packing = test::random_packing(0.05, 0.003, 0.006, 3000, 7);
  const porosity::MonteCarloEstimate mc = porosity::monte_carlo_solid_fraction(packing, packing.box, 4'000'000, 3);
  out["random_packing"] = {{"spheres", packing.size()}, {"monte_carlo_solid_fraction", mc.solid_fraction},
                           {"monte_carlo_standard_error", mc.standard_error}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (double vpr : {3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0}) {
    porosity::PorosityOptions o;
    o.voxels_per_radius = vpr;
    nlohmann::json row{{"voxels_per_radius", vpr}};
    double worst = 0, worst_lsv = 0;
    for (int k = 0; k < 5; ++k) {
      const double r = 0.005;
      porosity::SphereSet s;
      s.centre = {{u(rng) * 0.001, u(rng) * 0.001, u(rng) * 0.001}};
      s.radius = {r};
      s.box = {{-2 * r, -2 * r, -2 * r}, {2 * r, 2 * r, 2 * r}};
      s.has_box = true;
      const porosity::PorosityResult res = porosity::compute_porosity(s, o);
      const double exact = 4.0 / 3.0 * M_PI * r * r * r;
      worst = std::max(worst, std::abs(res.solid_volume / exact - 1));
      worst_lsv = std::max(worst_lsv, std::abs(res.levelset_volume_solid_fraction * s.box.volume() / exact - 1));
    }
    row["single_sphere_max_rel_error"] = worst;
    row["single_sphere_levelset_volume_max_rel_error"] = worst_lsv;
    for (const auto& [name, lo] : {std::pair<const char*, porosity::Vec3>{"on_grid", {0, 0, 0}}, {"off_grid", {0.00137, -0.0021, 0.0005}}}) {
      const porosity::PorosityResult res = porosity::compute_porosity(test::simple_cubic(4, 0.01, lo), o);
      row[std::string("simple_cubic_") + name + "_rel_error"] = res.solid_fraction / (M_PI / 6) - 1;
      row[std::string("simple_cubic_") + name + "_levelset_volume_rel_error"] = res.levelset_volume_solid_fraction / (M_PI / 6) - 1;
    }
    porosity::PorosityOptions po = o;
    po.levelset_cross_check = false;
    const auto t0 = std::chrono::steady_clock::now();
    const porosity::PorosityResult res = porosity::compute_porosity(packing, po);
    row["random_packing_rel_error_vs_monte_carlo"] = res.solid_fraction / mc.solid_fraction - 1;
    row["random_packing_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row["random_packing_active_voxels"] = res.active_voxels;
    out["rows"].push_back(row);
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}
