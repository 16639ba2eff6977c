#include "core/superellipse/dem2d.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/superellipse/geometry.hpp"
#include "core/superellipse/table_contact_batch.hpp"
#include "kokkos_kernels/superellipse/integrate2d.hpp"

namespace sievelab::superellipse {

namespace {

void check_setup(const Dem2DSetup& s, const std::vector<Particle2D>& particles) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("superellipse DEM: " + what); };
  if (s.shapes.empty() || s.shapes.size() > static_cast<std::size_t>(kMaxShapes)) bad("one or two shapes");
  for (const Shape& sh : s.shapes)
    if (!is_valid_shape(sh)) bad("a shape has eta <= 1 or a non-positive semi-axis");
  if (!(s.width > 0.0)) bad("box width must be > 0");
  if (!(s.dt > 0.0)) bad("dt must be > 0");
  if (!(s.density > 0.0) || !(s.thickness > 0.0)) bad("density and thickness must be > 0");
  if (!(s.material.youngs_i > 0.0) || !(s.material.youngs_j > 0.0)) bad("Young's modulus must be > 0");
  if (!(s.material.mu >= 0.0) || !(s.material.mu_r >= 0.0)) bad("friction coefficients must be >= 0");
  for (const Particle2D& p : particles)
    if (p.shape < 0 || p.shape >= static_cast<int>(s.shapes.size())) bad("particle shape index out of range");
  if (s.method == ContactMethod::table)
    for (int k = 0; k < kPairTypes; ++k)
      if (!s.tables[k].nodes.empty() &&
          (s.tables[k].n < 4 || s.tables[k].n % 2 != 0 ||
           s.tables[k].nodes.size() !=
               static_cast<std::size_t>(table_rows(s.tables[k].n)) * table_cols(s.tables[k].n) * kTableComponents))
        bad("table " + std::to_string(k) + " has the wrong number of node values");
}

template <class Tag>
PairStats launch_pairs(const PairForce2DKernel& k, int np) {
  PairStats stats;
  Kokkos::parallel_reduce("sievelab::superellipse::pair_forces", Kokkos::RangePolicy<ExecSpace, Tag>(0, np), k,
                          stats);
  return stats;
}

template <class Tag>
int launch_counts(const ContactCount2DKernel& k, int np) {
  int failures = 0;
  Kokkos::parallel_reduce("sievelab::superellipse::contact_counts", Kokkos::RangePolicy<ExecSpace, Tag>(0, np), k,
                          failures);
  return failures;
}

// For every listed pair, whether the circumscribed circles overlap; for those whose pair type has a table, the
// table contact, computed kBatch at a time by the vector loop, one batch per pair type, stored by list entry; a host
// backend's threads take blocks of particles. The A-B table is in the frame of the A particle: a pair whose i
// carries shape B goes in as (j, i) and its normal is reversed (table_contact_either_order). Only called where
// the views are host-accessible (stores_table_geometries).
template <class MemSpace>
void table_geometries_on_host(const ParticleViews2D& p, const NeighborList& list, const PairModels& m,
                              const StoredGeometries& out, int np) {
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible) {
    constexpr int kParticlesPerItem = 128, kBatch = 64;
    const int items = (np + kParticlesPerItem - 1) / kParticlesPerItem;
    Kokkos::parallel_for(
        "sievelab::superellipse::table_geometries", Kokkos::RangePolicy<Kokkos::DefaultHostExecutionSpace>(0, items),
        [=](const int item) {
          struct Batch {
            alignas(64) double in[10][kBatch];
            alignas(64) double res[5][kBatch];
            int entry[kBatch];
            bool reversed[kBatch];
            int n = 0;
          } batches[kPairTypes];
          auto flush = [&](int type) {
            Batch& b = batches[type];
            const Shape first = m.shapes[type == 2 ? 1 : 0], second = m.shapes[type == 0 ? 0 : 1];
            table_contacts(m.tables[type], first, second, b.n,
                           {b.in[0], b.in[1], b.in[2], b.in[3], b.in[4], b.in[5], b.in[6], b.in[7], b.in[8], b.in[9]},
                           {b.res[0], b.res[1], b.res[2], b.res[3], b.res[4]});
            for (int k = 0; k < b.n; ++k) {
              const int e = b.entry[k];
              const double sign = b.reversed[k] ? -1.0 : 1.0;
              out.depth(e) = b.res[0][k];
              out.nx(e) = sign * b.res[1][k];
              out.ny(e) = sign * b.res[2][k];
              out.px(e) = b.res[3][k];
              out.py(e) = b.res[4][k];
            }
            b.n = 0;
          };
          const int end = (item + 1) * kParticlesPerItem < np ? (item + 1) * kParticlesPerItem : np;
          for (int i = item * kParticlesPerItem; i < end; ++i) {
            const int ti = p.shape(i);
            const Vec2 xi{p.x(i, 0), p.x(i, 1)};
            for (int s = 0; s < list.nnum(i); ++s) {
              const int e = list.entry(i, s), j = list.neigh(e), tj = p.shape(j), type = ti + tj;
              const Vec2 xj{p.x(j, 0), p.x(j, 1)};
              const bool in_reach = circles_overlap(xi, xj, m.radius[ti] + m.radius[tj]);
              out.in_reach(e) = in_reach ? 1 : 0;
              if (!in_reach || !m.use_table[type]) continue;
              const bool reversed = ti > tj;  // i carries B, j carries A
              const int a = reversed ? j : i, b = reversed ? i : j;
              const double body[10] = {p.x(a, 0), p.x(a, 1), p.theta(a), p.c(a), p.s(a),
                                       p.x(b, 0), p.x(b, 1), p.theta(b), p.c(b), p.s(b)};
              Batch& batch = batches[type];
              for (int c = 0; c < 10; ++c) batch.in[c][batch.n] = body[c];
              batch.entry[batch.n] = e;
              batch.reversed[batch.n] = reversed;
              if (++batch.n == kBatch) flush(type);
            }
          }
          for (int type = 0; type < kPairTypes; ++type)
            if (batches[type].n > 0) flush(type);
        });
    Kokkos::DefaultHostExecutionSpace().fence();
  }
}

}  // namespace

SuperellipseDem2D::SuperellipseDem2D(const Dem2DSetup& setup, const std::vector<Particle2D>& particles)
    : setup_(setup) {
  check_setup(setup_, particles);
  const int nshapes = static_cast<int>(setup_.shapes.size());
  for (int k = 0; k < kMaxShapes; ++k) {
    const Shape sh = setup_.shapes[k < nshapes ? k : 0];
    models_.shapes[k] = sh;
    models_.radius[k] = circumscribed_radius(sh);
    // Eq. 7.3 per unit thickness: m = rho A, I = rho J (J the polar moment of area), times the thickness.
    mass_[k] = setup_.density * area(sh) * setup_.thickness;
    inertia_[k] = setup_.density * polar_moment(sh) * setup_.thickness;
  }
  r_max_ = 0;
  for (int k = 0; k < nshapes; ++k) r_max_ = std::max(r_max_, models_.radius[k]);
  // Table 7-2 constants per pair type (type = shape of i + shape of j) and per shape against a wall, whose radius
  // of curvature is infinite (as the wall state of WallForce2DKernel).
  for (int ti = 0; ti < kMaxShapes; ++ti) {
    for (int tj = ti; tj < kMaxShapes; ++tj)
      models_.constants[ti + tj] = pair_constants(setup_.material, models_.radius[ti], models_.radius[tj]);
    models_.wall_constants[ti] = pair_constants(setup_.material, models_.radius[ti], 1e100);
  }
  skin_ = setup_.skin > 0 ? setup_.skin : 0.2 * r_max_;
  for (int k = 0; k < kPairTypes; ++k) {
    const PairTable& t = setup_.tables[k];
    models_.use_table[k] = setup_.method == ContactMethod::table && !t.nodes.empty() ? 1 : 0;
    if (!models_.use_table[k]) {
      models_.tables[k] = {0, nullptr, nullptr, 1.0};
      continue;
    }
    table_nodes_[k] = View<double*>("se_table_nodes", t.nodes.size());
    auto h = Kokkos::create_mirror_view(table_nodes_[k]);
    for (std::size_t q = 0; q < t.nodes.size(); ++q) h(q) = t.nodes[q];
    Kokkos::deep_copy(table_nodes_[k], h);
    models_.tables[k] = {t.n, table_nodes_[k].data(), nullptr, t.length_scale};
  }
  // The walls bound x; y is open upwards. The cell grid spans the particles' bounding box (not periodic).
  box_.lo[0] = 0.0;
  box_.hi[0] = setup_.width;
  box_.lo[1] = 0.0;
  box_.hi[1] = 1.0;

  np_ = static_cast<int>(particles.size());
  x_ = VecView("se_x", np_);
  v_ = VecView("se_v", np_);
  w_ = VecView("se_w", np_);
  force_ = VecView("se_force", np_);
  torque_ = VecView("se_torque", np_);
  theta_ = ScalarView("se_theta", np_);
  mass_v_ = ScalarView("se_mass", np_);
  inv_mass_ = ScalarView("se_inv_mass", np_);
  inv_inertia_ = ScalarView("se_inv_inertia", np_);
  cos_ = ScalarView("se_cos", np_);
  sin_ = ScalarView("se_sin", np_);
  radius_ = ScalarView("se_radius", np_);
  shape_ = IntView("se_shape", np_);
  tag_ = IntView("se_tag", np_);
  scene_ = IntView("se_scene", np_);
  wall_hist_ = View<double* [kWalls2D]>("se_wall_hist", np_);
  auto hx = Kokkos::create_mirror_view(x_);
  auto hv = Kokkos::create_mirror_view(v_);
  auto hw = Kokkos::create_mirror_view(w_);
  auto ht = Kokkos::create_mirror_view(theta_);
  auto hm = Kokkos::create_mirror_view(mass_v_);
  auto him = Kokkos::create_mirror_view(inv_mass_);
  auto hii = Kokkos::create_mirror_view(inv_inertia_);
  auto hr = Kokkos::create_mirror_view(radius_);
  auto hs = Kokkos::create_mirror_view(shape_);
  auto htag = Kokkos::create_mirror_view(tag_);
  for (int i = 0; i < np_; ++i) {
    const Particle2D& p = particles[i];
    hx(i, 0) = p.x, hx(i, 1) = p.y, hx(i, 2) = 0.0;
    hv(i, 0) = p.vx, hv(i, 1) = p.vy, hv(i, 2) = 0.0;
    hw(i, 0) = 0.0, hw(i, 1) = 0.0, hw(i, 2) = p.omega;
    ht(i) = p.theta;
    hm(i) = mass_[p.shape];
    him(i) = 1.0 / mass_[p.shape];
    hii(i) = 1.0 / inertia_[p.shape];
    hr(i) = models_.radius[p.shape];
    hs(i) = p.shape;
    htag(i) = i;
  }
  Kokkos::deep_copy(x_, hx);
  Kokkos::deep_copy(v_, hv);
  Kokkos::deep_copy(w_, hw);
  Kokkos::deep_copy(theta_, ht);
  Kokkos::parallel_for("sievelab::superellipse::frames", Kokkos::RangePolicy<ExecSpace>(0, np_),
                       SetFrames2DKernel{frames()});
  Kokkos::deep_copy(mass_v_, hm);
  Kokkos::deep_copy(inv_mass_, him);
  Kokkos::deep_copy(inv_inertia_, hii);
  Kokkos::deep_copy(radius_, hr);
  Kokkos::deep_copy(shape_, hs);
  Kokkos::deep_copy(tag_, htag);
  list_.make_empty(np_, kDefaultListLayout);
  rebuild_neighbors();
  evaluate_forces();
}

void SuperellipseDem2D::rebuild_neighbors() {
  // As Simulation::rebuild_neighbors: sort by cell, permute every per-particle view, build the half list
  // (growing it until it fits), carry the pair history over.
  const double cutoff = 2.0 * r_max_ + skin_;
  const CellGrid grid = make_cell_grid(box_, x_, np_, cutoff);
  CellSort sorted = sort_by_cell(grid, x_, scene_, np_);  // one scene: scene_ is zero
  View<const SortIndex*> perm = sorted.perm;
  x_ = permuted(x_, perm);
  v_ = permuted(v_, perm);
  w_ = permuted(w_, perm);
  force_ = permuted(force_, perm);
  torque_ = permuted(torque_, perm);
  theta_ = permuted(theta_, perm);
  mass_v_ = permuted(mass_v_, perm);
  inv_mass_ = permuted(inv_mass_, perm);
  inv_inertia_ = permuted(inv_inertia_, perm);
  cos_ = permuted(cos_, perm);
  sin_ = permuted(sin_, perm);
  radius_ = permuted(radius_, perm);
  shape_ = permuted(shape_, perm);
  tag_ = permuted(tag_, perm);
  wall_hist_ = permuted(wall_hist_, perm);
  force_scatter_ = ScatterVec2D(force_);
  torque_scatter_ = ScatterVec2D(torque_);

  View<const SortIndex*> start = sorted.cell_start;
  View<const int*> count = sorted.cell_count;
  NeighborList fresh;
  fresh.capacity = list_.capacity;
  fresh.compressed = list_.compressed;
  build_half_list(HalfListSearch{grid, box_, x_, radius_, scene_, skin_, start, count, {}, {}}, np_, fresh);
  remap_history(list_, perm, fresh, np_);
  list_ = fresh;
  if (static_cast<int>(x_build_.extent(0)) != np_)
    x_build_ = VecView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "se_x_build"), np_);
  Kokkos::deep_copy(x_build_, x_);
  ++rebuilds_;
}

void SuperellipseDem2D::compute_forces(double history_dt) {
  using Dup = Kokkos::Impl::Experimental::DefaultDuplication<ExecSpace>::type;
  if (std::is_same<Dup, Kokkos::Experimental::ScatterDuplicated>::value) {
    force_scatter_.reset_except(force_);
    torque_scatter_.reset_except(torque_);
  }
  const ParticleViews2D pv{x_, v_, w_, theta_, cos_, sin_, mass_v_, shape_};
  PairForce2DKernel pk{pv, list_, models_, setup_.material, history_dt,
                       force_scatter_, torque_scatter_, {}};
  PairStats ps;
  if (stores_table_geometries()) {
    store_table_geometries();
    pk.stored = stored_;
    ps = launch_pairs<TagTableStored>(pk, np_);
  } else {
    ps = setup_.method == ContactMethod::table ? launch_pairs<TagTable>(pk, np_) : launch_pairs<TagExact>(pk, np_);
  }
  Kokkos::Experimental::contribute(force_, force_scatter_);
  Kokkos::Experimental::contribute(torque_, torque_scatter_);
  WallForce2DKernel wk{pv, force_, torque_, wall_hist_, models_, setup_.material, {0.0, 0.0, setup_.width},
                       history_dt};
  double wall_ratio = 0.0;
  Kokkos::parallel_reduce("sievelab::superellipse::wall_forces", Kokkos::RangePolicy<ExecSpace>(0, np_), wk,
                          Kokkos::Max<double>(wall_ratio));
  failures_ += ps.failures;
  const double ratio = std::max(ps.max_depth_ratio, wall_ratio);
  max_overlap_seen_ = std::max(max_overlap_seen_, ratio);
  if (ratio > setup_.max_overlap_ratio) {
    std::ostringstream msg;
    msg << "superellipse DEM: step " << steps_ << " (t = " << time_ << " s): an overlap of " << 100.0 * ratio
        << " % of D exceeds " << 100.0 * setup_.max_overlap_ratio << " %; the time step (" << setup_.dt
        << " s) is too large or the input is wrong";
    throw std::runtime_error(msg.str());
  }
}

bool SuperellipseDem2D::stores_table_geometries() const {
  return Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible && setup_.vector_table_contacts &&
         setup_.method == ContactMethod::table &&
         (models_.use_table[0] != 0 || models_.use_table[1] != 0 || models_.use_table[2] != 0);
}

void SuperellipseDem2D::store_table_geometries() {
  const int entries = static_cast<int>(list_.hist.extent(0));
  if (static_cast<int>(stored_.depth.extent(0)) < entries) {
    auto alloc = [entries](const char* name) {
      return View<double*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(name)), entries);
    };
    stored_ = {alloc("se_stored_depth"), alloc("se_stored_nx"), alloc("se_stored_ny"), alloc("se_stored_px"),
               alloc("se_stored_py"),
               View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string("se_stored_in_reach")), entries)};
  }
  const ParticleViews2D pv{x_, v_, w_, theta_, cos_, sin_, mass_v_, shape_};
  table_geometries_on_host<MemSpace>(pv, list_, models_, stored_, np_);
}

void SuperellipseDem2D::evaluate_forces() {
  Kokkos::deep_copy(force_, 0.0);
  Kokkos::deep_copy(torque_, 0.0);
  // Evaluating must not advance or reset the history: keep a copy and put it back.
  PairHistoryView hist_copy("se_hist_copy", list_.hist.extent(0));
  Kokkos::deep_copy(hist_copy, list_.hist);
  View<double* [kWalls2D]> wall_copy("se_wall_hist_copy", np_);
  Kokkos::deep_copy(wall_copy, wall_hist_);
  compute_forces(0.0);
  Kokkos::deep_copy(list_.hist, hist_copy);
  Kokkos::deep_copy(wall_hist_, wall_copy);
}

void SuperellipseDem2D::step(long n) {
  const double half_skin2 = 0.25 * skin_ * skin_;
  const double gy = -setup_.gravity;
  for (long k = 0; k < n; ++k) {
    // Velocity Verlet (Eq. 4.1, 4.2 in 2D): half kick + drift (and the orientation with the half-kicked omega, and
    // its frame), forces, half kick.
    KickDrift2DKernel kd{x_, v_, w_, force_, torque_, x_build_, inv_mass_, inv_inertia_, frames(), setup_.dt, gy};
    Monitor2D mon;
    Kokkos::parallel_reduce("sievelab::superellipse::kick_drift", Kokkos::RangePolicy<ExecSpace>(0, np_), kd, mon);
    if (mon.nonfinite > 0)
      throw std::runtime_error("superellipse DEM: step " + std::to_string(steps_ + 1) + ": " +
                               std::to_string(mon.nonfinite) + " particle(s) with a non-finite position or velocity");
    time_ += setup_.dt;
    ++steps_;
    if (mon.max_disp2 > half_skin2) rebuild_neighbors();
    compute_forces(setup_.dt);
    Kick2DKernel kick{v_, w_, force_, torque_, inv_mass_, inv_inertia_, setup_.dt, gy};
    Kokkos::parallel_for("sievelab::superellipse::kick", Kokkos::RangePolicy<ExecSpace>(0, np_), kick);
  }
}

std::vector<Particle2D> SuperellipseDem2D::particles() const {
  auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x_);
  auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v_);
  auto hw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w_);
  auto ht = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), theta_);
  auto hs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), shape_);
  auto htag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tag_);
  std::vector<Particle2D> out(np_);
  for (int i = 0; i < np_; ++i) {
    Particle2D& p = out[htag(i)];
    p.x = hx(i, 0), p.y = hx(i, 1), p.theta = ht(i);
    p.vx = hv(i, 0), p.vy = hv(i, 1), p.omega = hw(i, 2);
    p.shape = hs(i);
    p.tag = htag(i);
  }
  return out;
}

std::vector<std::array<double, 3>> SuperellipseDem2D::forces() const {
  auto hf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), force_);
  auto htq = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), torque_);
  auto htag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tag_);
  std::vector<std::array<double, 3>> out(np_);
  for (int i = 0; i < np_; ++i) out[htag(i)] = {hf(i, 0), hf(i, 1), htq(i, 2)};
  return out;
}

std::vector<int> SuperellipseDem2D::contact_counts(bool exact_geometry) const {
  IntView count("se_contact_count", np_);
  const ParticleViews2D pv{x_, v_, w_, theta_, cos_, sin_, mass_v_, shape_};
  ContactCount2DKernel ck{pv, list_, models_, count};
  const int failures = setup_.method == ContactMethod::table && !exact_geometry ? launch_counts<TagTable>(ck, np_)
                                                                                 : launch_counts<TagExact>(ck, np_);
  if (failures > 0)
    throw std::runtime_error("superellipse DEM: " + std::to_string(failures) +
                             " contact(s) without a converged geometry while counting contacts");
  auto hc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  auto htag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tag_);
  std::vector<int> out(np_);
  for (int i = 0; i < np_; ++i) out[htag(i)] = hc(i);
  return out;
}

double SuperellipseDem2D::max_speed() const {
  const VecView v = v_;
  double m2 = 0.0;
  Kokkos::parallel_reduce(
      "sievelab::superellipse::max_speed", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, double& r) {
        const double s2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1);
        if (s2 > r) r = s2;
      },
      Kokkos::Max<double>(m2));
  return std::sqrt(m2);
}

double SuperellipseDem2D::kinetic_energy() const {
  const VecView v = v_, w = w_;
  const ScalarView im = inv_mass_, ii = inv_inertia_;
  double e = 0.0;
  Kokkos::parallel_reduce(
      "sievelab::superellipse::kinetic_energy", Kokkos::RangePolicy<ExecSpace>(0, np_),
      KOKKOS_LAMBDA(int i, double& r) {
        r += 0.5 * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1)) / im(i) + 0.5 * w(i, 2) * w(i, 2) / ii(i);
      },
      e);
  return e;
}

}  // namespace sievelab::superellipse
