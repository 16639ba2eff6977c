#include "core/superellipse/packing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <ostream>
#include <random>
#include <stdexcept>

#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/geometry.hpp"
#include "core/superellipse/table_file.hpp"
#include "core/superellipse/validated_range.hpp"

namespace sievelab::superellipse {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Uniform in [0, 1) from the 53 high bits of mt19937_64 (the same numbers on every standard library).
struct Uniform {
  std::mt19937_64 gen;
  explicit Uniform(std::uint64_t seed) : gen(seed) {}
  double operator()() { return static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0); }
};

Shape scaled(const Shape& s, double f) { return {s.a * f, s.b * f, s.eta}; }

// Reference shape of a species for its tables: circumscribed radius 1 (so both shapes of a mixture keep their
// size ratio, D equal); the simulation uses it scaled by D / 2, the tables' length_scale.
Shape reference_shape(const PackSpecies& sp) {
  const Shape s = make_shape(sp.eta, sp.alpha);
  return scaled(s, 1.0 / circumscribed_radius(s));
}

// Host cell grid of particle indices (cell size >= the largest reach) for generation and analysis.
struct HostGrid {
  double cell;
  int nx, ny;
  std::vector<std::vector<int>> cells;
  HostGrid(double width, double height, double cell_size)
      : cell(cell_size),
        nx(std::max(1, static_cast<int>(width / cell_size))),
        ny(std::max(1, static_cast<int>(height / cell_size) + 1)),
        cells(static_cast<std::size_t>(nx) * ny) {}
  int cx(double x) const { return std::clamp(static_cast<int>(x / cell), 0, nx - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>(y / cell), 0, ny - 1); }
  void add(int id, double x, double y) { cells[static_cast<std::size_t>(cy(y)) * nx + cx(x)].push_back(id); }
  template <class F>
  void near(double x, double y, F&& f) const {
    const int i0 = cx(x), j0 = cy(y);
    for (int j = std::max(0, j0 - 1); j <= std::min(ny - 1, j0 + 1); ++j)
      for (int i = std::max(0, i0 - 1); i <= std::min(nx - 1, i0 + 1); ++i)
        for (int id : cells[static_cast<std::size_t>(j) * nx + i]) f(id);
  }
};

std::string pair_label(int type) { return type == 0 ? "AA" : (type == 1 ? "AB" : "BB"); }

}  // namespace

Shape physical_shape(const PackSpec& spec, int k) {
  return scaled(reference_shape(spec.species[k]), 0.5 * spec.diameter);
}

std::vector<Particle2D> generate_particles(const PackSpec& spec, const std::vector<Shape>& shapes,
                                           const std::vector<int>& counts) {
  const double D = spec.diameter, W = spec.width * D, H = spec.fill_height * D, gap = spec.initial_gap * D;
  std::vector<int> order;
  for (std::size_t k = 0; k < counts.size(); ++k) order.insert(order.end(), counts[k], static_cast<int>(k));
  Uniform u(spec.seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(u() * i)]);
  std::vector<double> radius(shapes.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) radius[k] = circumscribed_radius(shapes[k]);
  const double rmax = *std::max_element(radius.begin(), radius.end());
  HostGrid grid(W, H, 2.0 * rmax + gap);
  std::vector<Particle2D> out;
  out.reserve(order.size());
  const long max_attempts = 2000L * static_cast<long>(order.size()) + 10000;
  long attempts = 0;
  for (int k : order) {
    const double r = radius[k];
    if (W - 2.0 * r <= 0.0 || H - 2.0 * r <= 0.0) throw std::invalid_argument("pack: the box is smaller than D");
    for (;;) {
      if (++attempts > max_attempts)
        throw std::runtime_error("pack: could not place " + std::to_string(order.size()) +
                                 " non-overlapping particles in the fill region (placed " +
                                 std::to_string(out.size()) + "); increase box.fill_height");
      Particle2D p;
      p.x = r + gap + u() * (W - 2.0 * (r + gap));
      p.y = r + gap + u() * (H - 2.0 * (r + gap));
      p.theta = kTwoPi * u();
      p.shape = k;
      bool free = true;
      const Body bi{shapes[k], {p.x, p.y}, p.theta};
      grid.near(p.x, p.y, [&](int id) {
        if (!free) return;
        const Particle2D& q = out[id];
        const double reach = r + radius[q.shape] + gap;
        const double dx = q.x - p.x, dy = q.y - p.y;
        if (dx * dx + dy * dy >= reach * reach) return;
        const ContactGeometry g = solve_common_normal(bi, Body{shapes[q.shape], {q.x, q.y}, q.theta});
        if (!g.ok() || g.depth > -gap) free = false;  // a failed solve counts as an overlap
      });
      if (!free) continue;
      p.tag = static_cast<int>(out.size());
      grid.add(p.tag, p.x, p.y);
      out.push_back(p);
      break;
    }
  }
  return out;
}

PackAnalysis analyse_packing(const PackSpec& spec, const std::vector<Shape>& shapes,
                             const std::vector<Particle2D>& particles, const std::vector<int>& contacts) {
  PackAnalysis a;
  const double D = spec.diameter, W = spec.width * D;
  std::vector<double> radius(shapes.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) radius[k] = circumscribed_radius(shapes[k]);
  const double rmax = *std::max_element(radius.begin(), radius.end());
  // Bed height: highest top (support function along +y) per D-wide column of centres, averaged.
  const int ncol = std::max(1, static_cast<int>(spec.width));
  std::vector<double> top(ncol, -1.0);
  double ymax = 0.0;
  for (const Particle2D& p : particles) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    const double h = support_function(shapes[p.shape], rotate_back({0.0, 1.0}, c, s));
    const int col = std::clamp(static_cast<int>(p.x / W * ncol), 0, ncol - 1);
    top[col] = std::max(top[col], p.y + h);
    ymax = std::max(ymax, p.y + radius[p.shape]);
  }
  double sum = 0.0;
  int used = 0;
  for (double t : top)
    if (t > 0.0) sum += t, ++used;
  a.bed_height = used > 0 ? sum / used : 0.0;
  a.band_lo = spec.discard * D;
  a.band_hi = a.bed_height - spec.discard * D;
  if (!(a.band_hi > a.band_lo))
    throw std::runtime_error("pack: the bed (" + std::to_string(a.bed_height / D) +
                             " D) is too low to discard analysis.discard = " + std::to_string(spec.discard) +
                             " D at the top and the bottom");
  // Packing fraction: the fraction of raster points of the band inside a particle (Eq. 7.1 f <= 0).
  HostGrid grid(W, ymax + D, 2.0 * rmax);
  for (const Particle2D& p : particles) grid.add(p.tag, p.x, p.y);
  const double step = spec.pixel * D;
  long inside = 0, total = 0;
  for (double y = a.band_lo + 0.5 * step; y < a.band_hi; y += step)
    for (double x = 0.5 * step; x < W; x += step) {
      ++total;
      bool in = false;
      grid.near(x, y, [&](int id) {
        if (in) return;
        const Particle2D& p = particles[id];
        const double dx = x - p.x, dy = y - p.y;
        const double r = radius[p.shape];
        if (dx * dx + dy * dy > r * r) return;
        const double c = std::cos(p.theta), s = std::sin(p.theta);
        if (implicit_function(shapes[p.shape], rotate_back({dx, dy}, c, s)) <= 0.0) in = true;
      });
      if (in) ++inside;
    }
  a.packing_fraction = total > 0 ? static_cast<double>(inside) / total : 0.0;
  long csum = 0;
  int rattlers = 0;
  for (const Particle2D& p : particles) {
    if (p.y < a.band_lo || p.y > a.band_hi) continue;
    ++a.particles_in_band;
    csum += contacts[p.tag];
    if (contacts[p.tag] == 0) ++rattlers;
  }
  if (a.particles_in_band > 0) {
    a.coordination_number = static_cast<double>(csum) / a.particles_in_band;
    a.rattler_fraction = static_cast<double>(rattlers) / a.particles_in_band;
  }
  return a;
}

PackResult run_packing(const PackSpec& spec, const std::string& table_dir, std::ostream* log) {
  validate_pack_spec(spec);
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const int nspecies = static_cast<int>(spec.species.size());
  const double D = spec.diameter;
  PackResult res;
  std::vector<Shape> ref(nspecies);
  for (int k = 0; k < nspecies; ++k) {
    ref[k] = reference_shape(spec.species[k]);
    res.shapes.push_back(physical_shape(spec, k));
  }

  // Contact model per pair type under the validated-range policy (validated_range.hpp): the table inside the
  // table's range, the exact solver (with a warning) outside it, refusal outside the solver's range.
  Dem2DSetup setup;
  setup.shapes = res.shapes;
  setup.method = spec.model == "table" ? ContactMethod::table : ContactMethod::exact;
  setup.vector_table_contacts = spec.vector_table_contacts;
  nlohmann::json models = nlohmann::json::object(), warnings = nlohmann::json::array();
  const auto t_tables = Clock::now();
  for (int ti = 0; ti < nspecies; ++ti)
    for (int tj = ti; tj < nspecies; ++tj) {
      const int type = ti + tj;
      const ShapePair pair{ref[ti], ref[tj]};
      const ContactModelDecision d = choose_contact_model(pair, spec.lambda);
      if (d.model == ContactModel::refused) throw std::invalid_argument(d.message);
      if (setup.method == ContactMethod::exact) {
        models[pair_label(type)] = "exact";
        continue;
      }
      const bool beyond = d.model == ContactModel::exact_solver;
      if (beyond && !spec.table_beyond_validated_range) {
        models[pair_label(type)] = "exact (outside the table's validated range)";
        warnings.push_back(d.message);
        if (log) *log << "warning: " << d.message << "\n";
        continue;
      }
      if (beyond) {  // asked for (pack.table_beyond_validated_range): the table, and a warning that says so
        const std::string msg = d.message.substr(0, d.message.find(" uses the exact")) +
                                " uses the table all the same (pack.table_beyond_validated_range): its errors "
                                "there are larger than the validated range's or unmeasured";
        warnings.push_back(msg);
        if (log) *log << "warning: " << msg << "\n";
      }
      std::filesystem::create_directories(table_dir);
      const FourierTableModel model = load_or_build_fourier_table(table_dir, pair, spec.lambda);
      const FourierTableGrids grids = evaluate_fourier_table(model);
      setup.tables[type].n = grids.values.n;
      setup.tables[type].nodes = grids.interleaved;
      setup.tables[type].length_scale = 0.5 * D;
      models[pair_label(type)] = "table (" + std::to_string(model.thesis_terms()) + " terms" +
                                 (beyond ? ", outside the validated range)" : ")");
    }
  const double table_seconds = seconds_since(t_tables);

  // Particle count: the bed of target_height at the assumed packing fraction.
  std::vector<double> areas(nspecies);
  double mean_area = 0.0;
  for (int k = 0; k < nspecies; ++k) {
    areas[k] = area(res.shapes[k]);
    mean_area += spec.species[k].fraction * areas[k];
  }
  const int n_total = std::max(
      1, static_cast<int>(std::lround(spec.packing_estimate * spec.width * spec.target_height * D * D / mean_area)));
  std::vector<int> counts(nspecies);
  int assigned = 0;
  for (int k = 0; k < nspecies; ++k) {
    counts[k] = k + 1 == nspecies ? n_total - assigned
                                  : static_cast<int>(std::lround(spec.species[k].fraction * n_total));
    assigned += counts[k];
  }
  const auto t_gen = Clock::now();
  const std::vector<Particle2D> initial = generate_particles(spec, res.shapes, counts);
  const double gen_seconds = seconds_since(t_gen);
  if (log) *log << "generated " << initial.size() << " particles in " << gen_seconds << " s\n";

  setup.material = {spec.youngs_modulus, spec.poisson_ratio, spec.youngs_modulus, spec.poisson_ratio,
                    spec.gamma_n,        spec.gamma_t,       spec.mu,             spec.mu_r};
  setup.density = spec.density;
  setup.thickness = spec.thickness * D;
  setup.width = spec.width * D;
  setup.gravity = spec.gravity;
  setup.dt = spec.dt;

  const auto t_sim = Clock::now();
  const std::clock_t cpu_sim = std::clock();  // process CPU time: the machine is shared, wall time is not enough
  SuperellipseDem2D sim(setup, initial);
  const long chunk = std::max(1L, std::lround(spec.check_interval / spec.dt));
  bool settled = false;
  double vmax = 0.0;
  while (sim.time() < spec.max_time - 0.5 * spec.dt) {
    sim.step(chunk);
    vmax = sim.max_speed();
    if (log && sim.steps() % (chunk * 10) == 0)
      *log << "t = " << sim.time() << " s, max speed " << vmax << " m/s, rebuilds " << sim.rebuilds() << "\n";
    if (sim.time() >= spec.min_time && vmax < spec.settle_speed) {
      settled = true;
      break;
    }
  }
  const double sim_seconds = seconds_since(t_sim);
  const double sim_cpu_seconds = static_cast<double>(std::clock() - cpu_sim) / CLOCKS_PER_SEC;
  res.particles = sim.particles();
  const std::vector<int> contacts = sim.contact_counts();
  const PackAnalysis a = analyse_packing(spec, res.shapes, res.particles, contacts);
  // The same bed counted with the exact solver: separates the table's effect on the structure from its effect on
  // the count (a contact of d_n ~ 1e-3 D changes sign with an h_max error of that size).
  const PackAnalysis a_exact = analyse_packing(spec, res.shapes, res.particles, sim.contact_counts(true));

  nlohmann::json species = nlohmann::json::array();
  for (int k = 0; k < nspecies; ++k)
    species.push_back({{"eta", spec.species[k].eta},
                       {"alpha", spec.species[k].alpha},
                       {"fraction", spec.species[k].fraction},
                       {"count", counts[k]},
                       {"a_m", res.shapes[k].a},
                       {"b_m", res.shapes[k].b},
                       {"area_m2", areas[k]},
                       {"circularity", circularity(res.shapes[k])},
                       {"mass_kg", sim.mass_of_shape(k)}});
  res.summary = {
      {"name", spec.name},
      {"model", spec.model},
      {"pair_models", models},
      {"warnings", warnings},
      {"lambda", spec.lambda},
      {"seed", spec.seed},
      {"species", species},
      {"particles", sim.size()},
      {"parameters",
       {{"width_D", spec.width},
        {"fill_height_D", spec.fill_height},
        {"target_height_D", spec.target_height},
        {"diameter_m", D},
        {"density", spec.density},
        {"thickness_D", spec.thickness},
        {"youngs_modulus", spec.youngs_modulus},
        {"poisson_ratio", spec.poisson_ratio},
        {"gamma_n", spec.gamma_n},
        {"gamma_t", spec.gamma_t},
        {"mu", spec.mu},
        {"mu_r", spec.mu_r},
        {"dt", spec.dt},
        {"settle_speed", spec.settle_speed},
        {"max_time", spec.max_time},
        {"discard_D", spec.discard}}},
      {"packing_fraction", a.packing_fraction},
      {"coordination_number", a.coordination_number},
      {"coordination_number_exact_geometry", a_exact.coordination_number},
      {"rattler_fraction", a.rattler_fraction},
      {"particles_in_band", a.particles_in_band},
      {"bed_height_D", a.bed_height / D},
      {"band_D", {a.band_lo / D, a.band_hi / D}},
      {"settled", settled},
      {"final_max_speed", vmax},
      {"simulated_time_s", sim.time()},
      {"steps", sim.steps()},
      {"neighbour_rebuilds", sim.rebuilds()},
      {"solver_failures", sim.failures()},
      {"max_overlap_over_D", sim.max_overlap_seen()},
      {"wall_time_s", {{"tables", table_seconds}, {"generation", gen_seconds}, {"simulation", sim_seconds}}},
      {"cpu_time_s", {{"simulation", sim_cpu_seconds}}}};
  return res;
}

}  // namespace sievelab::superellipse
