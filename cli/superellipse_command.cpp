// `sievelab superellipse contact|table|pack`: inspect the exact common-normal contact and the Fourier-table model of
// a pair of identical superellipses (thesis chapter 7), and run a 2D packing (thesis 7.2.4). For contact and table,
// shapes are built with a = 1 (semi-major axis), b = 1/alpha; lengths are printed in those units and errors in
// units of D, the circumscribed diameter.
#include <Kokkos_Core.hpp>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <thread>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "core/io/atomic_write.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/pack_scene.hpp"
#include "core/superellipse/packing.hpp"
#include "core/superellipse/table_file.hpp"
#include "core/superellipse/validated_range.hpp"
#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"
#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace sievelab::cli {

namespace {
namespace se = sievelab::superellipse;
constexpr double kDeg = M_PI / 180.0;

struct ShapeArgs {
  double eta = 2.0;
  double alpha = 1.0;
  double lambda = 0.02;
  int grid = 360;
};

struct ContactArgs : ShapeArgs {
  double theta = 0.0, phi = 0.0;
  double overlap = -1.0;  // delta_h; negative: not given
  bool json = false;
  std::string cache;
};

struct TableArgs : ShapeArgs {
  std::string out;
  int samples = 2000;
  bool json = false;
};

void validate(const ShapeArgs& a) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("superellipse: " + what); };
  if (!(a.eta > 1.0) || !std::isfinite(a.eta))
    bad("--eta must be a number > 1 (convex superellipse), got " + std::to_string(a.eta));
  if (!(a.alpha >= 1.0) || !std::isfinite(a.alpha))
    bad("--alpha (aspect ratio a/b) must be >= 1, got " + std::to_string(a.alpha));
  if (!(a.lambda > 0.0 && a.lambda < 1.0)) bad("--lambda must lie in (0, 1), got " + std::to_string(a.lambda));
  if (a.grid < 8 || a.grid % 2 != 0) bad("--grid must be an even number >= 8, got " + std::to_string(a.grid));
}

double angle_deg(se::Vec2 n) { return std::atan2(n.y, n.x) / kDeg; }
nlohmann::json normal_json(se::Vec2 n) {
  const double len = std::hypot(n.x, n.y);
  return {{"x", n.x / len}, {"y", n.y / len}, {"angle_deg", angle_deg(n)}};
}

// Inspecting a table is allowed outside its validated range (that is how one finds where it breaks), but the user
// is told what the engine would do with this shape pair.
void warn_if_outside_range(const se::ShapePair& pair, double lambda) {
  const se::ContactModelDecision d = se::choose_contact_model(pair, lambda);
  if (d.model == se::ContactModel::exact_solver) std::cerr << "warning: " << d.message << "\n";
  if (d.model == se::ContactModel::refused) std::cerr << "warning: " << d.message << "; a simulation would refuse it\n";
}

int run_contact(const ContactArgs& a) {
  validate(a);
  if (!std::isfinite(a.theta) || !std::isfinite(a.phi))
    throw std::invalid_argument("superellipse: --theta and --phi must be finite angles in degrees");
  if (a.overlap >= 1.0 || (a.overlap < 0.0 && a.overlap != -1.0))
    throw std::invalid_argument("superellipse: --overlap (delta_h = (h_max - L)/h_max) must lie in [0, 1), got " +
                                std::to_string(a.overlap));
  const se::Shape s = se::make_shape(a.eta, a.alpha);
  const se::ShapePair pair{s, s};
  warn_if_outside_range(pair, a.lambda);
  const double D = 2.0 * se::circumscribed_radius(s);
  const double theta = a.theta * kDeg, phi = a.phi * kDeg;

  const se::OverlapParameters exact = se::exact_overlap_parameters(s, s, theta, phi);
  if (!exact.ok()) throw std::runtime_error("superellipse: the exact common-normal solver did not converge here");
  const se::FourierTableModel model =
      a.cache.empty() ? se::make_fourier_table(pair, se::build_overlap_database(pair, a.grid), a.lambda)
                      : se::load_or_build_fourier_table(a.cache, pair, a.lambda, a.grid);
  const se::FourierTableGrids grids = se::evaluate_fourier_table(model);
  const se::OverlapParameters table = se::table_overlap_parameters(grids.view(), theta, phi);

  nlohmann::json j = {
      {"shape", {{"eta", a.eta}, {"alpha", a.alpha}, {"a", s.a}, {"b", s.b}, {"D", D}}},
      {"theta_deg", a.theta},
      {"phi_deg", a.phi},
      {"lambda", a.lambda},
      {"table_terms", {{"thesis_series", model.thesis_terms()}, {"with_contact_point", model.total_terms()}}},
      {"exact", {{"h_max", exact.h_max}, {"n0", normal_json(exact.n0)}, {"n1", normal_json(exact.n1)}}},
      {"table", {{"h_max", table.h_max}, {"n0", normal_json(table.n0)}, {"n1", normal_json(table.n1)}}},
      {"error",
       {{"h_max_over_D", std::fabs(table.h_max - exact.h_max) / D},
        {"n0_deg", se::angle_between_deg(exact.n0, table.n0)},
        {"n1_deg", se::angle_between_deg(exact.n1, table.n1)}}}};
  if (a.overlap >= 0.0) {
    // Both models at centre distance L = (1 - delta_h) h_max(exact), in the body frame of i.
    const double L = (1.0 - a.overlap) * exact.h_max;
    const se::Body bi{s, {0.0, 0.0}, 0.0}, bj{s, L * se::unit_from_angle(theta), phi};
    const se::ContactGeometry ge = se::solve_common_normal(bi, bj);
    if (!ge.ok()) throw std::runtime_error("superellipse: the exact common-normal solver did not converge here");
    const se::ContactGeometry gt = se::table_contact(grids.view(), bi, bj);
    j["overlap_ratio"] = a.overlap;
    j["exact"]["depth"] = ge.depth;
    j["exact"]["normal"] = normal_json(ge.normal);
    j["table"]["depth"] = gt.depth;
    j["table"]["normal"] = normal_json(gt.normal);
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::ostringstream o;
  o << "superellipse eta = " << a.eta << ", alpha = " << a.alpha << " (a = 1, b = " << s.b << ", D = " << D
    << "), theta = " << a.theta << " deg, phi = " << a.phi << " deg\n";
  o << "table: lambda = " << a.lambda << ", " << model.thesis_terms() << " kept terms in the 5 thesis series ("
    << model.total_terms() << " with the contact-point series)\n";
  o.setf(std::ios::fixed);
  o.precision(6);
  auto row = [&](const std::string& name, double e, double t) {
    o << "  " << name << std::string(14 - name.size(), ' ') << std::setw(11) << e << "  " << std::setw(11) << t << "\n";
  };
  o << "  quantity            exact        table\n";
  row("h_max", exact.h_max, table.h_max);
  row("n0 (deg)", angle_deg(exact.n0), angle_deg(table.n0));
  row("n1 (deg)", angle_deg(exact.n1), angle_deg(table.n1));
  if (a.overlap >= 0.0) {
    row("depth", j["exact"]["depth"].get<double>(), j["table"]["depth"].get<double>());
    row("normal (deg)", j["exact"]["normal"]["angle_deg"].get<double>(),
        j["table"]["normal"]["angle_deg"].get<double>());
  }
  o << "errors: h_max " << j["error"]["h_max_over_D"].get<double>() << " D, n0 " << j["error"]["n0_deg"].get<double>()
    << " deg, n1 " << j["error"]["n1_deg"].get<double>() << " deg\n";
  std::cout << o.str();
  return 0;
}

int run_table(const TableArgs& a) {
  validate(a);
  if (a.out.empty()) throw std::invalid_argument("superellipse: --out FILE is required");
  if (a.samples < 1) throw std::invalid_argument("superellipse: --samples must be >= 1");
  const se::Shape s = se::make_shape(a.eta, a.alpha);
  const se::ShapePair pair{s, s};
  warn_if_outside_range(pair, a.lambda);
  const se::OverlapGrids db = se::build_overlap_database(pair, a.grid);
  const se::FourierTableModel model = se::make_fourier_table(pair, db, a.lambda);
  const se::FourierTableGrids grids = se::evaluate_fourier_table(model);
  const se::TableErrors node = se::node_errors(db, grids, s);
  const se::TableErrors rnd = se::random_point_errors(model, grids, a.samples);
  se::save_fourier_table(model, a.out);
  auto errors = [](const se::TableErrors& e) {
    return nlohmann::json{{"samples", e.samples},
                          {"h_max_over_D", {{"mean", e.mean_h_over_d}, {"max", e.max_h_over_d}}},
                          {"n0_deg", {{"mean", e.mean_n0_deg}, {"max", e.max_n0_deg}}},
                          {"n1_deg", {{"mean", e.mean_n1_deg}, {"max", e.max_n1_deg}}}};
  };
  const nlohmann::json j = {{"file", a.out},
                            {"shape", {{"eta", a.eta}, {"alpha", a.alpha}}},
                            {"lambda", a.lambda},
                            {"grid", a.grid},
                            {"terms",
                             {{"thesis_series", model.thesis_terms()},
                              {"with_contact_point", model.total_terms()},
                              {"h_max", model.h_max.full_spectrum_terms()},
                              {"n0x", model.n0x.full_spectrum_terms()},
                              {"n0y", model.n0y.full_spectrum_terms()},
                              {"n1x", model.n1x.full_spectrum_terms()},
                              {"n1y", model.n1y.full_spectrum_terms()},
                              {"c0x", model.c0x.full_spectrum_terms()},
                              {"c0y", model.c0y.full_spectrum_terms()}}},
                            {"errors_at_nodes", errors(node)},
                            {"errors_at_random_points", errors(rnd)}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "wrote " << a.out << ": " << model.thesis_terms() << " terms in the thesis series (h_max "
            << model.h_max.full_spectrum_terms() << ", n0x " << model.n0x.full_spectrum_terms() << ", n0y "
            << model.n0y.full_spectrum_terms() << ", n1x " << model.n1x.full_spectrum_terms() << ", n1y "
            << model.n1y.full_spectrum_terms() << "), " << model.total_terms()
            << " with the contact point (c0x, c0y)\n";
  auto line = [](const char* where, const se::TableErrors& e) {
    std::cout << where << " (" << e.samples << "): h_max mean " << e.mean_h_over_d << " D, worst " << e.max_h_over_d
              << " D; n0 mean " << e.mean_n0_deg << " deg, worst " << e.max_n0_deg << " deg; n1 mean " << e.mean_n1_deg
              << " deg, worst " << e.max_n1_deg << " deg\n";
  };
  line("errors at the grid nodes", node);
  line("errors at random angles vs exact", rnd);
  return 0;
}

struct PackArgs {
  std::string scene, out, tables;
  std::optional<double> eta, alpha, mu, lambda, width, target_height, fill_height, max_time;
  std::optional<std::string> model;
  std::optional<long long> seed;
  bool table_beyond_validated_range = false;
};

std::string cpu_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

int run_pack(const PackArgs& a) {
  se::PackSpec spec = se::load_pack_scene(a.scene);
  // Command-line overrides of a one-shape scene (the Table 7-3 grid is run from one scene this way).
  if ((a.eta || a.alpha) && spec.species.size() != 1)
    throw std::invalid_argument("superellipse pack: --eta/--alpha apply only to a scene with one [[shape]]");
  if (a.eta) spec.species[0].eta = *a.eta;
  if (a.alpha) spec.species[0].alpha = *a.alpha;
  if (a.mu) spec.mu = *a.mu;
  if (a.lambda) spec.lambda = *a.lambda;
  if (a.width) spec.width = *a.width;
  if (a.target_height) spec.target_height = *a.target_height;
  if (a.fill_height) spec.fill_height = *a.fill_height;
  if (a.max_time) spec.max_time = *a.max_time;
  if (a.model) spec.model = *a.model;
  if (a.table_beyond_validated_range) spec.table_beyond_validated_range = true;
  if (a.seed) {
    if (*a.seed < 0) throw std::invalid_argument("superellipse pack: --seed must be >= 0");
    spec.seed = static_cast<std::uint64_t>(*a.seed);
  }
  se::validate_pack_spec(spec);
  std::filesystem::create_directories(a.out);
  const std::string tables = !a.tables.empty() ? a.tables
                             : !spec.table_cache.empty() ? spec.table_cache
                                                         : (std::filesystem::path(a.out) / "tables").string();
  std::optional<Kokkos::ScopeGuard> guard;
  if (!Kokkos::is_initialized()) guard.emplace();
  const auto t0 = std::chrono::steady_clock::now();
  se::PackResult r = se::run_packing(spec, tables, &std::cerr);
  r.summary["wall_time_s"]["total"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.summary["scene"] = a.scene;
  r.summary["machine"] = {{"cpu", cpu_name()},
                          {"hardware_threads", std::thread::hardware_concurrency()},
                          {"kokkos_execution_space", Kokkos::DefaultExecutionSpace::name()}};
  std::ostringstream csv;
  csv << "tag,shape,x,y,theta,vx,vy,omega\n";
  csv.precision(17);
  for (const se::Particle2D& p : r.particles)
    csv << p.tag << "," << p.shape << "," << p.x << "," << p.y << "," << p.theta << "," << p.vx << "," << p.vy
        << "," << p.omega << "\n";
  write_file_atomic((std::filesystem::path(a.out) / "particles.csv").string(), csv.str());
  write_file_atomic((std::filesystem::path(a.out) / "summary.json").string(), r.summary.dump(1) + "\n");
  std::cout << "packing fraction " << r.summary["packing_fraction"].get<double>() << ", coordination number "
            << r.summary["coordination_number"].get<double>() << " (" << r.summary["particles"].get<int>()
            << " particles, bed " << r.summary["bed_height_D"].get<double>() << " D, "
            << (r.summary["settled"].get<bool>() ? "settled" : "NOT settled") << " at t = "
            << r.summary["simulated_time_s"].get<double>() << " s); wrote " << a.out << "/summary.json\n";
  return 0;
}

void add_shape_options(CLI::App* cmd, ShapeArgs& a) {
  cmd->add_option("--eta", a.eta, "squareness eta > 1")->required();
  cmd->add_option("--alpha", a.alpha, "aspect ratio a/b >= 1")->required();
  cmd->add_option("--lambda", a.lambda, "truncation threshold lambda in (0, 1), Eq. 7.13 (default 0.02)");
  cmd->add_option("--grid", a.grid, "nodes per angle (default 360: 1-degree steps)");
}
}  // namespace

void add_superellipse_command(CLI::App& app) {
  CLI::App* se_cmd = app.add_subcommand("superellipse", "Superellipse contact: exact solver and Fourier tables");
  se_cmd->require_subcommand(1);

  auto c = std::make_shared<ContactArgs>();
  CLI::App* contact = se_cmd->add_subcommand("contact", "h_max, n0 and n1 from the exact solver and the table");
  add_shape_options(contact, *c);
  contact->add_option("--theta", c->theta, "direction of the centre line in the frame of particle i (deg)")->required();
  contact->add_option("--phi", c->phi, "orientation of particle j relative to i (deg)")->required();
  contact->add_option("--overlap", c->overlap, "also compare depth and normal at delta_h = (h_max - L)/h_max");
  contact->add_option("--cache", c->cache, "directory of cached table files (default: build in memory)");
  contact->add_flag("--json", c->json, "print one JSON object");
  contact->callback([c]() { run_contact(*c); });

  auto t = std::make_shared<TableArgs>();
  CLI::App* table = se_cmd->add_subcommand("table", "build a Fourier table, save it, print its terms and errors");
  add_shape_options(table, *t);
  table->add_option("--out", t->out, "table file to write (JSON)")->required();
  table->add_option("--samples", t->samples, "random angles for the error against the exact solver (default 2000)");
  table->add_flag("--json", t->json, "print one JSON object");
  table->callback([t]() { run_table(*t); });

  auto p = std::make_shared<PackArgs>();
  CLI::App* pack = se_cmd->add_subcommand("pack", "settle a 2D packing (scene TOML) and write summary.json");
  pack->add_option("scene", p->scene, "packing scene file (TOML, scenarios/superellipse/)")->required();
  pack->add_option("--out", p->out, "output directory (summary.json, particles.csv)")->required();
  pack->add_option("--tables", p->tables, "directory of cached Fourier tables (default: the scene's, else OUT/tables)");
  pack->add_option("--eta", p->eta, "override the squareness of a one-shape scene");
  pack->add_option("--alpha", p->alpha, "override the aspect ratio of a one-shape scene");
  pack->add_option("--mu", p->mu, "override the sliding friction coefficient");
  pack->add_option("--lambda", p->lambda, "override the table truncation lambda");
  pack->add_option("--model", p->model, "override the contact model: table or exact");
  pack->add_option("--seed", p->seed, "override the random seed");
  pack->add_flag("--table-beyond-validated-range", p->table_beyond_validated_range,
                 "use the table outside its validated range (with a warning) instead of the exact solver: for "
                 "studies of the table itself");
  pack->add_option("--width", p->width, "override the box width (units of D)");
  pack->add_option("--target-height", p->target_height, "override the target bed height (units of D)");
  pack->add_option("--fill-height", p->fill_height, "override the generation height (units of D)");
  pack->add_option("--max-time", p->max_time, "override the largest simulated time (s)");
  pack->callback([p]() { run_pack(*p); });
}

}  // namespace sievelab::cli
