// Why the table counted fewer contacts than the exact solver on the same bed (Figure 7-14, issue 5).
// For settled beds (run directories of `sievelab superellipse pack`: summary.json, particles.csv), every pair whose
// circumscribed circles overlap, with at least one particle centred in the analysed band, is evaluated with the
// exact common-normal solver (Eq. 7.9) and with the Fourier table (Eq. 7.14 then Eq. 7.7), under the first rule
// (no force where the table's delta_h <= 0) and under the current one (n0 and Eq. 7.7 there too, a continuous d_n;
// fourier_table_lookup.hpp), and classified: a contact for both, for the exact solver only (split by the table's
// branch) or for the table only; with the coordination numbers of the band and the exact depths of the contacts.
// Usage: superellipse_contact_count_bias OUT.json RUN_DIR...
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "bench_common.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/table_file.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace se = sievelab::superellipse;

namespace {

struct P {
  double x, y, theta;
};

std::vector<P> read_particles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // tag,shape,x,y,theta,vx,vy,omega
  std::vector<P> out;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string f[8];
    for (auto& v : f) std::getline(s, v, ',');
    const std::size_t tag = std::stoul(f[0]);
    if (out.size() <= tag) out.resize(tag + 1);
    out[tag] = {std::stod(f[2]), std::stod(f[3]), std::stod(f[4])};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: " << argv[0] << " OUT.json RUN_DIR...\n";
    return 2;
  }
  const std::string cache = (std::filesystem::temp_directory_path() / "sievelab_count_bias_tables").string();
  std::filesystem::create_directories(cache);
  nlohmann::json rows = nlohmann::json::array();
  for (int a = 2; a < argc; ++a) {
    const std::string dir = argv[a];
    nlohmann::json sum;
    std::ifstream(dir + "/summary.json") >> sum;
    const double eta = sum["species"][0]["eta"], alpha = sum["species"][0]["alpha"];
    const double D = sum["parameters"]["diameter_m"], lambda = sum["lambda"];
    const double lo = sum["band_D"][0].get<double>() * D, hi = sum["band_D"][1].get<double>() * D;
    const se::Shape ref = se::make_shape(eta, alpha);
    const double r0 = se::circumscribed_radius(ref);
    const se::Shape unit{ref.a / r0, ref.b / r0, eta};
    const se::Shape shape{unit.a * 0.5 * D, unit.b * 0.5 * D, eta};
    const se::FourierTableGrids grids = se::evaluate_fourier_table(se::load_or_build_fourier_table(cache, {unit, unit}, lambda));
    const se::FourierTableView tv = grids.view(0.5 * D);
    const std::vector<P> ps = read_particles(dir + "/particles.csv");
    std::vector<int> c_exact(ps.size()), c_first(ps.size()), c_now(ps.size());
    long both = 0, exact_only_apart_branch = 0, exact_only_overlap_branch = 0, first_only = 0, now_only = 0,
         exact_only_now = 0;
    std::vector<double> depths;
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j) {
        const double dx = ps[j].x - ps[i].x, dy = ps[j].y - ps[i].y;
        if (dx * dx + dy * dy >= D * D) continue;
        const bool in_band = (ps[i].y >= lo && ps[i].y <= hi) || (ps[j].y >= lo && ps[j].y <= hi);
        const se::Body bi{shape, {ps[i].x, ps[i].y}, ps[i].theta}, bj{shape, {ps[j].x, ps[j].y}, ps[j].theta};
        const se::ContactGeometry ge = se::solve_common_normal(bi, bj);
        const se::ContactGeometry gt = se::table_contact(tv, bi, bj);
        const double dist = std::sqrt(dx * dx + dy * dy);
        const double ct = std::cos(ps[i].theta), st = std::sin(ps[i].theta);
        const se::Vec2 Lb = se::rotate_back({dx, dy}, ct, st);
        const double h = se::table_overlap_parameters(tv, std::atan2(Lb.y, Lb.x), ps[j].theta - ps[i].theta).h_max;
        const bool apart_branch = h <= dist;
        const bool e = ge.ok() && ge.depth > 0.0;
        const bool now = gt.depth > 0.0;            // current rule
        const bool first = !apart_branch && now;    // first rule: no force for delta_h <= 0
        if (e) c_exact[i]++, c_exact[j]++;
        if (first) c_first[i]++, c_first[j]++;
        if (now) c_now[i]++, c_now[j]++;
        if (!in_band) continue;
        if (e) depths.push_back(ge.depth / D);
        if (e && first) ++both;
        if (e && !first) (apart_branch ? exact_only_apart_branch : exact_only_overlap_branch)++;
        if (first && !e) ++first_only;
        if (now && !e) ++now_only;
        if (e && !now) ++exact_only_now;
      }
    double ne = 0, nf = 0, nn = 0;
    int in = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps[i].y >= lo && ps[i].y <= hi) ne += c_exact[i], nf += c_first[i], nn += c_now[i], ++in;
    std::sort(depths.begin(), depths.end());
    auto q = [&](double f) { return depths.empty() ? 0.0 : depths[static_cast<std::size_t>(f * (depths.size() - 1))]; };
    rows.push_back({{"run", dir},
                    {"model_of_the_bed", sum["model"]},
                    {"eta", eta},
                    {"alpha", alpha},
                    {"mu", sum["parameters"]["mu"]},
                    {"particles_in_band", in},
                    {"coordination_exact", ne / in},
                    {"coordination_table_first_rule", nf / in},
                    {"coordination_table_current_rule", nn / in},
                    {"pairs_touching_exact_and_first_rule", both},
                    {"exact_only_first_rule_apart_branch", exact_only_apart_branch},
                    {"exact_only_first_rule_overlap_branch", exact_only_overlap_branch},
                    {"first_rule_only", first_only},
                    {"current_rule_only", now_only},
                    {"exact_only_current_rule", exact_only_now},
                    {"exact_depth_over_D_quartiles", {q(0.25), q(0.5), q(0.75)}}});
    std::cerr << rows.back().dump() << "\n";
  }
  const nlohmann::json out = {{"benchmark", "superellipse_contact_count_bias (Figure 7-14: table against exact counts)"},
                              {"machine", sievelab::bench::machine_json()},
                              {"command", sievelab::bench::command_line(argc, argv)},
                              {"rows", rows}};
  sievelab::write_file_atomic(argv[1], out.dump(1) + "\n");
  return 0;
}
