// Speed against accuracy of the Fourier table and the exact common-normal solver, and where the table breaks.
// For eta in {1.5, 2, 3, 5, 8} x alpha in {1, 2, 3, 4, 5}: one 360 x 360 database; random overlapping pairs at any
// position and orientation (delta_h uniform in (0, 10 %)); time per contact of the exact solver (cold, and warm
// started from the previous step's normal after a small motion) and of the table at lambda in
// {0.005, 0.01, 0.02, 0.05, 0.1} (thesis lookup one contact at a time and in one vector loop over the pairs, and the linearised lookup); errors of the table against the exact
// solver (depth, normal, contact point, h_max, n1).
// Usage: superellipse_speed_accuracy OUT_PREFIX [pairs [ETA:ALPHA,...]]   (writes OUT_PREFIX.json and .csv; the
// optional list restricts the run to those shapes, for profiling one of them)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <vector>

#include "bench_common.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/table_contact_batch.hpp"
#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace se = sievelab::superellipse;

namespace {
struct Pair {
  se::Body i, j;            // this step
  se::OrientedBody oi, oj;  // the same with cos, sin of the orientation (as the DEM keeps them per particle)
  double previous_angle;    // exact normal angle one step earlier (warm start)
};

// Best of `repeats` timings of f over all pairs, in nanoseconds per contact. `sink` keeps the work observable.
template <class F>
double time_per_contact(const std::vector<Pair>& pairs, F f, double& sink, int repeats = 5) {
  return sievelab::bench::best_ns_per_item(pairs, f, sink, repeats);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUT_PREFIX [pairs]\n";
    return 2;
  }
  const std::string prefix = argv[1];
  const int npairs = argc > 2 ? std::atoi(argv[2]) : 4000;
  const std::string only = argc > 3 ? "," + std::string(argv[3]) + "," : "";
  auto selected = [&only](double eta, double alpha) {
    std::ostringstream key;
    key << "," << eta << ":" << alpha << ",";
    return only.empty() || only.find(key.str()) != std::string::npos;
  };
  const double lambdas[] = {0.005, 0.01, 0.02, 0.05, 0.1};
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream csv;
  csv << "eta,alpha,model,lambda,terms,ns_per_contact,mean_depth_err_over_D,mean_normal_err_deg,max_normal_err_deg,"
         "mean_h_max_err_over_D,mean_n1_err_deg,max_n1_err_deg,failures,speedup_vs_cold,speedup_vs_warm,"
         "depth_err_over_mean_depth,mean_point_err_over_D\n";
  double sink = 0.0;
  for (double eta : {1.5, 2.0, 3.0, 5.0, 8.0}) {
    for (double alpha : {1.0, 2.0, 3.0, 4.0, 5.0}) {
      if (!selected(eta, alpha)) continue;
      const se::Shape s = se::make_shape(eta, alpha);
      const se::ShapePair shapes{s, s};
      const double D = 2.0 * se::circumscribed_radius(s);
      const se::OverlapGrids db = se::build_overlap_database(shapes, 360);

      // Random overlapping pairs, and the exact solution one small step earlier for the warm start.
      std::mt19937_64 rng(1000 * eta + alpha);
      std::uniform_real_distribution<double> U(0.0, 1.0);
      std::vector<Pair> pairs;
      std::vector<se::ContactGeometry> exact;
      int failures = 0;
      while (static_cast<int>(pairs.size()) < npairs) {
        const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
        const se::OnsetResult on = se::onset_contact(s, s, theta, phi);
        if (!on.ok()) {
          ++failures;
          continue;
        }
        const double L = (1.0 - 0.1 * U(rng)) * on.h_max;
        const se::Vec2 xi{10 * U(rng), 10 * U(rng)};
        const se::Body bi{s, xi, ai}, bj{s, xi + L * se::unit_from_angle(theta + ai), ai + phi};
        // One DEM step earlier: j rotated back by 2 mrad and 0.1 % of D further away.
        const se::Body bj_prev{s, xi + (L + 0.001 * D) * se::unit_from_angle(theta + ai), ai + phi - 0.002};
        const se::ContactGeometry prev = se::solve_common_normal(bi, bj_prev);
        const se::ContactGeometry now = se::solve_common_normal(bi, bj);
        if (!prev.ok() || !now.ok()) {
          ++failures;
          continue;
        }
        pairs.push_back({bi, bj, se::oriented(bi), se::oriented(bj), prev.normal_angle});
        exact.push_back(now);
      }

      int warm_failures = 0, warm_mismatch = 0;
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const se::ContactGeometry w = se::solve_common_normal(pairs[k].i, pairs[k].j, true, pairs[k].previous_angle);
        if (!w.ok())
          ++warm_failures;
        else if (std::fabs(w.depth - exact[k].depth) > 1e-9 * D)
          ++warm_mismatch;  // a different (local) CN solution
      }
      const double ns_cold = time_per_contact(
          pairs, [](const Pair& p) { return se::solve_common_normal(p.oi, p.oj).depth; }, sink);
      const double ns_warm = time_per_contact(
          pairs, [](const Pair& p) { return se::solve_common_normal(p.oi, p.oj, true, p.previous_angle).depth; },
          sink);
      rows.push_back({{"eta", eta},
                      {"alpha", alpha},
                      {"model", "exact_cold"},
                      {"ns_per_contact", ns_cold},
                      {"failures", failures}});
      rows.push_back({{"eta", eta},
                      {"alpha", alpha},
                      {"model", "exact_warm"},
                      {"ns_per_contact", ns_warm},
                      {"failures", warm_failures},
                      {"different_local_solution", warm_mismatch}});
      char line[512];
      std::snprintf(line, sizeof line, "%g,%g,exact_cold,0,0,%.2f,0,0,0,0,0,0,%d,1,0,0,0\n", eta, alpha, ns_cold,
                    failures);
      csv << line;
      std::snprintf(line, sizeof line, "%g,%g,exact_warm,0,0,%.2f,0,0,0,0,0,0,%d,0,1,0,0\n", eta, alpha, ns_warm,
                    warm_failures);
      csv << line;

      for (double lambda : lambdas) {
        const se::FourierTableModel m = se::make_fourier_table(shapes, db, lambda);
        const se::FourierTableGrids g = se::evaluate_fourier_table(m);
        const se::FourierTableView tv = g.view();
        const se::TableErrors rnd = se::random_point_errors(m, g, 500);
        // The thesis's lookup (normal from the table, P_i and P_j from Eq. 7.7) one contact at a time, the
        // same for all pairs in one vector loop (table_contact_batch.hpp, as the DEM on a CPU; its time includes
        // gathering the bodies into arrays), and the linearised lookup (no Eq. 7.7).
        sievelab::bench::BatchedTable<Pair, &Pair::oi, &Pair::oj> batched(pairs.size());
        batched.run(tv, s, pairs);
        for (int variant = 0; variant < 3; ++variant) {
          const char* name = variant == 0 ? "table" : (variant == 1 ? "table_batched" : "table_linearised");
          auto lookup = [&tv, variant](const Pair& p) {
            return variant == 0 ? se::table_contact(tv, p.oi, p.oj) : se::table_contact_linearised(tv, p.i, p.j);
          };
          double depth_err = 0.0, rel_depth_err = 0.0, normal_err = 0.0, normal_max = 0.0, point_err = 0.0;
          for (std::size_t k = 0; k < pairs.size(); ++k) {
            const se::ContactGeometry t = variant == 1 ? batched.geometry(k) : lookup(pairs[k]);
            depth_err += std::fabs(t.depth - exact[k].depth) / D;
            rel_depth_err += exact[k].depth;  // mean |error| / mean depth below
            point_err += se::norm(t.point - exact[k].point) / D;
            const double e = se::angle_between_deg(t.normal, exact[k].normal);
            normal_err += e;
            normal_max = std::max(normal_max, e);
          }
          depth_err /= pairs.size();
          rel_depth_err = depth_err * pairs.size() * D / rel_depth_err;
          point_err /= pairs.size();
          normal_err /= pairs.size();
          const double ns_table =
              variant == 1 ? batched.best_ns_per_contact(tv, s, pairs, sink)
                           : time_per_contact(pairs, [&lookup](const Pair& p) { return lookup(p).depth; }, sink);
          rows.push_back({{"eta", eta},
                          {"alpha", alpha},
                          {"model", name},
                          {"lambda", lambda},
                          {"terms", variant < 2 ? m.thesis_terms() : m.total_terms()},
                          {"ns_per_contact", ns_table},
                          {"mean_depth_err_over_D", depth_err},
                          {"depth_err_over_mean_depth", rel_depth_err},
                          {"mean_point_err_over_D", point_err},
                          {"mean_normal_err_deg", normal_err},
                          {"max_normal_err_deg", normal_max},
                          {"mean_h_max_err_over_D", rnd.mean_h_over_d},
                          {"mean_n1_err_deg", rnd.mean_n1_deg},
                          {"max_n1_err_deg", rnd.max_n1_deg},
                          {"speedup_vs_cold", ns_cold / ns_table},
                          {"speedup_vs_warm", ns_warm / ns_table}});
          std::snprintf(line, sizeof line, "%g,%g,%s,%g,%d,%.2f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,0,%.3f,%.3f,%.6g,%.6g\n",
                        eta, alpha, name, lambda, variant < 2 ? m.thesis_terms() : m.total_terms(), ns_table,
                        depth_err, normal_err, normal_max, rnd.mean_h_over_d, rnd.mean_n1_deg, rnd.max_n1_deg,
                        ns_cold / ns_table, ns_warm / ns_table, rel_depth_err, point_err);
          csv << line;
        }
      }
      std::cerr << "eta " << eta << " alpha " << alpha << ": exact cold " << ns_cold << " ns, warm " << ns_warm
                << " ns\n";
    }
  }
  const nlohmann::json out = {
      {"benchmark", "superellipse_speed_accuracy (issue 5, section 4)"},
      {"machine", sievelab::bench::machine_json()},
      {"command", sievelab::bench::command_line(argc, argv)},
      {"pairs_per_shape", npairs},
      {"build", "Release, one thread, same run for all models; body frames (cos, sin) given, as in the DEM"},
      {"units", "time in ns per contact (geometry only: d_n, normal, contact point); errors in D and degrees"},
      {"checksum", sink},
      {"rows", rows}};
  sievelab::write_file_atomic(prefix + ".json", out.dump(1) + "\n");
  sievelab::write_file_atomic(prefix + ".csv", csv.str());
  std::cout << out.dump(1) << "\n";
  return 0;
}
