// Figures 7-6 and 7-8: kept Fourier terms against lambda and mean table errors against the exact solver, over the
// thesis shapes eta in {1.5, 2, 2.5, 3}, alpha in {1, 1.5, 2, 2.5, 3}, lambda in {0.005, 0.01, 0.02, 0.05, 0.1}.
// Each row also lists the shape's area, polar moment, perimeter and circularity (Eq. 7.2, 7.17) for the packing
// correlations of the thesis (Figures 7-13, 7-14).
// Usage: superellipse_table_accuracy OUT_PREFIX [random_samples]   (writes OUT_PREFIX.json and OUT_PREFIX.csv)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "bench_common.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/geometry.hpp"

namespace se = sievelab::superellipse;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUT_PREFIX [random_samples]\n";
    return 2;
  }
  const std::string prefix = argv[1];
  const int samples = argc > 2 ? std::atoi(argv[2]) : 1000;
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream csv;
  csv << "eta,alpha,lambda,terms_h_max,terms_n0x,terms_n0y,terms_n1x,terms_n1y,terms_total,"
         "node_mean_h_over_D,node_mean_n0_deg,node_mean_n1_deg,node_max_h_over_D,node_max_n1_deg,"
         "random_mean_h_over_D,random_mean_n0_deg,random_mean_n1_deg,random_max_n1_deg,database_seconds\n";
  for (double eta : {1.5, 2.0, 2.5, 3.0}) {
    for (double alpha : {1.0, 1.5, 2.0, 2.5, 3.0}) {
      const se::Shape s = se::make_shape(eta, alpha);
      const se::ShapePair pair{s, s};
      const auto t0 = std::chrono::steady_clock::now();
      const se::OverlapGrids db = se::build_overlap_database(pair, 360);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (double lambda : {0.005, 0.01, 0.02, 0.05, 0.1}) {
        const se::FourierTableModel m = se::make_fourier_table(pair, db, lambda);
        const se::FourierTableGrids g = se::evaluate_fourier_table(m);
        const se::TableErrors node = se::node_errors(db, g, s);
        const se::TableErrors rnd = se::random_point_errors(m, g, samples);
        rows.push_back({{"eta", eta},
                        {"alpha", alpha},
                        {"lambda", lambda},
                        {"terms",
                         {{"h_max", m.h_max.full_spectrum_terms()},
                          {"n0x", m.n0x.full_spectrum_terms()},
                          {"n0y", m.n0y.full_spectrum_terms()},
                          {"n1x", m.n1x.full_spectrum_terms()},
                          {"n1y", m.n1y.full_spectrum_terms()},
                          {"total", m.total_terms()}}},
                        {"node_errors",
                         {{"mean_h_over_D", node.mean_h_over_d},
                          {"mean_n0_deg", node.mean_n0_deg},
                          {"mean_n1_deg", node.mean_n1_deg},
                          {"max_h_over_D", node.max_h_over_d},
                          {"max_n1_deg", node.max_n1_deg}}},
                        {"random_point_errors",
                         {{"samples", rnd.samples},
                          {"mean_h_over_D", rnd.mean_h_over_d},
                          {"mean_n0_deg", rnd.mean_n0_deg},
                          {"mean_n1_deg", rnd.mean_n1_deg},
                          {"max_n1_deg", rnd.max_n1_deg}}},
                        {"database_seconds", seconds},
                        {"geometry",
                         {{"a", s.a},
                          {"b", s.b},
                          {"circumscribed_diameter", 2.0 * se::circumscribed_radius(s)},
                          {"area", se::area(s)},
                          {"polar_moment", se::polar_moment(s)},
                          {"perimeter", se::perimeter(s)},
                          {"circularity", se::circularity(s)}}}});
        char line[512];
        std::snprintf(line, sizeof line,
                      "%g,%g,%g,%d,%d,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.3f\n", eta, alpha,
                      lambda, m.h_max.full_spectrum_terms(), m.n0x.full_spectrum_terms(), m.n0y.full_spectrum_terms(),
                      m.n1x.full_spectrum_terms(), m.n1y.full_spectrum_terms(), m.total_terms(), node.mean_h_over_d,
                      node.mean_n0_deg, node.mean_n1_deg, node.max_h_over_d, node.max_n1_deg, rnd.mean_h_over_d,
                      rnd.mean_n0_deg, rnd.mean_n1_deg, rnd.max_n1_deg, seconds);
        csv << line;
      }
      std::cerr << "eta " << eta << " alpha " << alpha << " done (" << seconds << " s database)\n";
    }
  }
  const nlohmann::json out = {{"benchmark", "superellipse_table_accuracy (thesis Figures 7-6, 7-8)"},
                              {"machine", sievelab::bench::machine_json()},
                              {"command", sievelab::bench::command_line(argc, argv)},
                              {"grid", 360},
                              {"units", "h_max errors in D (circumscribed diameter); normal errors in degrees"},
                              {"rows", rows}};
  sievelab::write_file_atomic(prefix + ".json", out.dump(1) + "\n");
  sievelab::write_file_atomic(prefix + ".csv", csv.str());
  std::cout << out.dump(1) << "\n";
  return 0;
}
