// Where the exact common-normal solver fails: random pairs with eta in [1.2, 10] and aspect ratio in [1, 5]
// (identical and different shapes, sizes 0.5-1.5), delta_h in [-5 %, 30 %], any position and orientation, plus the
// corners of that range in aligned orientations. Counts reported failures, and disagreements with the
// independent derivative-free reference (tests/superellipse/support_reference.hpp) on a subset.
// Usage: superellipse_solver_robustness OUT_PREFIX [pairs] [reference_pairs]   (writes OUT_PREFIX.json)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

#include "bench_common.hpp"
#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "support_reference.hpp"

namespace se = sievelab::superellipse;
namespace ref = sievelab::superellipse::reference;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUT_PREFIX [pairs] [reference_pairs]\n";
    return 2;
  }
  const std::string prefix = argv[1];
  const int npairs = argc > 2 ? std::atoi(argv[2]) : 50000;
  const int nref = argc > 3 ? std::atoi(argv[3]) : 2000;
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  long onset_failures = 0, contact_failures = 0, ref_checked = 0, ref_depth_mismatch = 0, ref_onset_mismatch = 0;
  double worst_depth_diff = 0.0, worst_onset_diff = 0.0;
  long evaluations = 0;
  nlohmann::json failure_examples = nlohmann::json::array();
  const auto t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < npairs; ++c) {
    const bool corner = c % 10 == 0;  // 10 % of the pairs at the range's corners, axis-aligned
    auto pick_eta = [&] { return corner ? (U(rng) < 0.5 ? 1.2 : 10.0) : 1.2 + 8.8 * U(rng); };
    auto pick_alpha = [&] { return corner ? (U(rng) < 0.5 ? 1.0 : 5.0) : 1.0 + 4.0 * U(rng); };
    const bool same = c % 2 == 0;
    const se::Shape si = se::make_shape(pick_eta(), pick_alpha());
    const se::Shape sj = same ? si : se::make_shape(pick_eta(), pick_alpha(), 0.5 + U(rng));
    const double quarter = 0.5 * M_PI;
    const double theta = corner ? quarter * std::floor(4 * U(rng)) : 2 * M_PI * U(rng);
    const double phi = corner ? quarter * std::floor(4 * U(rng)) : 2 * M_PI * U(rng);
    const double ai = corner ? 0.0 : 2 * M_PI * U(rng);
    const se::OnsetResult on = se::onset_contact(si, sj, theta, phi);
    evaluations += on.evaluations;
    if (!on.ok()) {
      ++onset_failures;
      if (failure_examples.size() < 20)
        failure_examples.push_back({{"kind", "onset"},
                                    {"eta_i", si.eta},
                                    {"b_i", si.b},
                                    {"eta_j", sj.eta},
                                    {"a_j", sj.a},
                                    {"b_j", sj.b},
                                    {"theta", theta},
                                    {"phi", phi}});
      continue;
    }
    const double dh = -0.05 + 0.35 * U(rng);
    const double L = (1.0 - dh) * on.h_max;
    const se::Vec2 u = se::unit_from_angle(theta + ai);
    const se::Body bi{si, {0.0, 0.0}, ai}, bj{sj, L * u, ai + phi};
    const se::ContactGeometry g = se::solve_common_normal(bi, bj);
    evaluations += g.evaluations;
    if (!g.ok()) {
      ++contact_failures;
      if (failure_examples.size() < 20)
        failure_examples.push_back({{"kind", "contact"},
                                    {"eta_i", si.eta},
                                    {"b_i", si.b},
                                    {"eta_j", sj.eta},
                                    {"a_j", sj.a},
                                    {"b_j", sj.b},
                                    {"theta", theta},
                                    {"phi", phi},
                                    {"delta_h", dh}});
      continue;
    }
    if (c < nref) {
      ++ref_checked;
      const ref::RefShape ri{si.a, si.b, si.eta}, rj{sj.a, sj.b, sj.eta};
      const double d_on = std::fabs(ref::onset(ri, rj, theta, phi).value - on.h_max);
      const double d_pen = std::fabs(ref::penetration(ri, ai, rj, ai + phi, L * u.x, L * u.y).value - g.depth);
      worst_onset_diff = std::max(worst_onset_diff, d_on);
      worst_depth_diff = std::max(worst_depth_diff, d_pen);
      if (d_on > 1e-9) ++ref_onset_mismatch;
      if (d_pen > 1e-9) ++ref_depth_mismatch;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json out = {
      {"benchmark", "superellipse_solver_robustness (issue 5, section 4: exact solver failures)"},
      {"machine", sievelab::bench::machine_json()},
      {"command", sievelab::bench::command_line(argc, argv)},
      {"range", {{"eta", {1.2, 10.0}}, {"aspect_ratio", {1.0, 5.0}}, {"delta_h", {-0.05, 0.30}}}},
      {"pairs", npairs},
      {"onset_failures", onset_failures},
      {"contact_failures", contact_failures},
      {"reference_checked", ref_checked},
      {"reference_onset_mismatches_above_1e-9", ref_onset_mismatch},
      {"reference_depth_mismatches_above_1e-9", ref_depth_mismatch},
      {"worst_onset_difference", worst_onset_diff},
      {"worst_depth_difference", worst_depth_diff},
      {"mean_support_evaluations_per_pair", static_cast<double>(evaluations) / npairs},
      {"seconds", seconds},
      {"failure_examples", failure_examples}};
  sievelab::write_file_atomic(prefix + ".json", out.dump(1) + "\n");
  std::cout << out.dump(1) << "\n";
  return 0;
}
