// The 2D superellipse DEM (core/superellipse/dem2d.*): conservation in collisions, restitution and Hertz contact
// time against closed forms, a particle resting on the floor at the support-function height, order and
// neighbour-rebuild independence of the tangential history, and table forces against exact forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/superellipse/dem2d.hpp"
#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/geometry.hpp"
#include "core/superellipse/overlap_database.hpp"

namespace se = sievelab::superellipse;

namespace {

constexpr double kD = 0.005;  // circumscribed diameter (Table 7-3)

se::Shape shape_with_diameter(double eta, double alpha) {
  const se::Shape s = se::make_shape(eta, alpha);
  const double f = 0.5 * kD / se::circumscribed_radius(s);
  return {s.a * f, s.b * f, s.eta};
}

se::Dem2DSetup base_setup(std::vector<se::Shape> shapes, double mu, double gamma, double gravity) {
  se::Dem2DSetup s;
  s.shapes = std::move(shapes);
  s.material = {1e7, 0.29, 1e7, 0.29, gamma, gamma, mu, 0.0};
  s.density = 2500.0;
  s.thickness = kD;
  s.width = 100 * kD;  // side walls far away
  s.gravity = gravity;
  s.dt = 1e-6;
  s.method = se::ContactMethod::exact;
  return s;
}

// Table nodes for the pair (i, j) of reference shapes (circumscribed radius 1), scaled to D.
se::PairTable table_for(const se::Shape& si, const se::Shape& sj) {
  const double f = 1.0 / se::circumscribed_radius(si);  // both shapes share D here
  const se::ShapePair pair{{si.a * f, si.b * f, si.eta}, {sj.a * f, sj.b * f, sj.eta}};
  const se::FourierTableModel model = se::make_fourier_table(pair, se::build_overlap_database(pair, 360), 0.02);
  const se::FourierTableGrids grids = se::evaluate_fourier_table(model);
  se::PairTable t;
  t.n = grids.values.n;
  t.nodes = grids.interleaved;
  t.length_scale = 0.5 * kD;
  return t;
}

struct Totals {
  double px, py, lz, energy;
};

Totals totals(const se::SuperellipseDem2D& sim) {
  Totals t{0, 0, 0, 0};
  for (const se::Particle2D& p : sim.particles()) {
    const double m = sim.mass_of_shape(p.shape), I = sim.inertia_of_shape(p.shape);
    t.px += m * p.vx;
    t.py += m * p.vy;
    t.lz += m * (p.x * p.vy - p.y * p.vx) + I * p.omega;
  }
  t.energy = sim.kinetic_energy();
  return t;
}

}  // namespace

// Oblique collision of two ellipses with friction and damping, off-centre so that they spin: linear momentum and
// angular momentum about the origin (orbital + spin) are conserved (the torques must be r x F of the same force
// at the same contact point); energy is lost.
TEST(SuperellipseDem2D, ObliqueCollisionConservesMomentum) {
  const se::Shape s = shape_with_diameter(2.5, 2.0);
  se::Dem2DSetup setup = base_setup({s}, 0.5, 0.3, 0.0);
  std::vector<se::Particle2D> ps(2);
  ps[0].x = 50 * kD, ps[0].y = 50 * kD, ps[0].theta = 0.3, ps[0].vx = 0.5;
  ps[1].x = 50 * kD + 1.2 * kD, ps[1].y = 50 * kD + 0.25 * kD, ps[1].theta = 1.9, ps[1].vx = -0.5, ps[1].omega = 3;
  se::SuperellipseDem2D sim(setup, ps);
  const Totals t0 = totals(sim);
  sim.step(6000);  // 6 ms: well past the contact (about 1 ms)
  const Totals t1 = totals(sim);
  const double pref = sim.mass_of_shape(0) * 0.5;
  EXPECT_NEAR(t1.px, t0.px, 1e-9 * pref);
  EXPECT_NEAR(t1.py, t0.py, 1e-9 * pref);
  EXPECT_NEAR(t1.lz, t0.lz, 1e-9 * pref * kD);
  EXPECT_LT(t1.energy, 0.99 * t0.energy);
  // They did collide: the spins and the y velocities changed.
  const auto p = sim.particles();
  EXPECT_GT(std::fabs(p[0].vy), 1e-3);
  EXPECT_GT(std::fabs(p[0].omega), 1e-1);
  EXPECT_EQ(sim.failures(), 0);
}

// Head-on collision of two discs (eta = 2, alpha = 1) without damping or friction: Hertz contact, so the
// contact lasts t_c = 2.9432 d_max / v with d_max = (15 m* v^2 / (16 E_c sqrt(R*)))^(2/5) (v the approach speed, m*
// and R* reduced), and the kinetic energy is returned; with gamma_n > 0 the restitution coefficient of this
// damping form (Table 7-2, Tsuji type) does not depend on the impact speed.
namespace {
struct Impact {
  double restitution, duration;
};
Impact head_on(double v, double gamma, se::ContactMethod method) {
  const se::Shape s = shape_with_diameter(2.0, 1.0);
  se::Dem2DSetup setup = base_setup({s}, 0.0, gamma, 0.0);
  setup.dt = 2e-7;
  setup.method = method;
  if (method == se::ContactMethod::table) setup.tables[0] = table_for(s, s);
  std::vector<se::Particle2D> ps(2);
  ps[0].x = 50 * kD, ps[0].y = 50 * kD, ps[0].vx = 0.5 * v;
  ps[1].x = 50 * kD + 1.001 * kD, ps[1].y = 50 * kD, ps[1].vx = -0.5 * v;
  se::SuperellipseDem2D sim(setup, ps);
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 40000 && t_end < 0; ++k) {
    sim.step(1);
    const auto p = sim.particles();
    const bool touching = p[1].x - p[0].x < kD;
    if (touching && t_start < 0) t_start = sim.time();
    if (!touching && t_start >= 0) t_end = sim.time();
  }
  const auto p = sim.particles();
  return {(p[1].vx - p[0].vx) / v, t_end - t_start};
}
}  // namespace

TEST(SuperellipseDem2D, ElasticDiscImpactMatchesHertz) {
  for (se::ContactMethod method : {se::ContactMethod::exact, se::ContactMethod::table}) {
    const double v = 0.4;
    const Impact im = head_on(v, 0.0, method);
    const double m = 2500.0 * M_PI * 0.25 * kD * kD * kD, ms = 0.5 * m, Rs = 0.25 * kD;
    const double Ec = 1.0 / (2.0 * (1.0 - 0.29 * 0.29) / 1e7);
    const double dmax = std::pow(15.0 * ms * v * v / (16.0 * Ec * std::sqrt(Rs)), 0.4);
    EXPECT_NEAR(im.restitution, 1.0, 1e-3);
    EXPECT_NEAR(im.duration, 2.9432 * dmax / v, 0.02 * 2.9432 * dmax / v);
  }
}

TEST(SuperellipseDem2D, DampedRestitutionIndependentOfSpeed) {
  const Impact slow = head_on(0.1, 0.3, se::ContactMethod::exact);
  const Impact fast = head_on(1.0, 0.3, se::ContactMethod::exact);
  EXPECT_LT(slow.restitution, 0.95);
  EXPECT_GT(slow.restitution, 0.2);
  EXPECT_NEAR(fast.restitution, slow.restitution, 0.02 * slow.restitution);
}

// The wall contact uses the support function: the depth of a tilted particle under the floor equals the
// brute-force lowest surface point (Eq. 7.5 sampled finely).
TEST(SuperellipseDem2D, WallDepthIsTheSupportFunction) {
  const se::Shape s = shape_with_diameter(3.0, 2.0);
  for (double angle : {0.0, 0.4, 1.1, 2.5, 4.0}) {
    const se::Vec2 x{0.01, 0.0012};
    const se::ContactGeometry g = se::wall_geometry(s, x, angle, {0.0, 1.0}, 0.0);
    double lowest = 1e9;
    for (int k = 0; k < 200000; ++k) {
      const se::Vec2 b = se::parametric_point(s, 2.0 * M_PI * k / 200000);
      const se::Vec2 w = x + se::rotate(b, std::cos(angle), std::sin(angle));
      lowest = std::min(lowest, w.y);
    }
    EXPECT_NEAR(g.depth, -lowest, 1e-8 * kD) << "angle " << angle;
    EXPECT_NEAR(g.point.y, 0.5 * lowest, 1e-6 * kD);
  }
}

// A lying ellipse (long axis horizontal) and a standing one (long axis vertical; an unstable equilibrium that
// symmetry keeps) settle on the floor with their centres at b - delta and a - delta, delta the static Hertz
// overlap (m g / ((4/3) E_c sqrt(R)))^(2/3) with R the circumscribed radius (Table 7-2 note).
TEST(SuperellipseDem2D, ParticleRestsOnTheFloorAtTheSupportHeight) {
  const se::Shape s = shape_with_diameter(2.0, 2.0);
  for (double angle : {0.0, 0.5 * M_PI}) {
    se::Dem2DSetup setup = base_setup({s}, 0.3, 0.9, 9.81);
    setup.dt = 2e-6;
    std::vector<se::Particle2D> ps(1);
    const double rest_extent = angle == 0.0 ? s.b : s.a;
    ps[0].x = 50 * kD, ps[0].y = rest_extent + 0.01 * kD, ps[0].theta = angle;
    se::SuperellipseDem2D sim(setup, ps);
    sim.step(100000);  // 0.2 s
    const double m = sim.mass_of_shape(0);
    const double Ec = 1.0 / (2.0 * (1.0 - 0.29 * 0.29) / 1e7);  // the wall has the particles' constants
    const double delta = std::pow(m * 9.81 / (4.0 / 3.0 * Ec * std::sqrt(se::circumscribed_radius(s))), 2.0 / 3.0);
    const auto p = sim.particles();
    EXPECT_LT(sim.max_speed(), 1e-5);
    EXPECT_NEAR(p[0].y, rest_extent - delta, 0.01 * delta) << "angle " << angle;
    EXPECT_NEAR(p[0].x, 50 * kD, 1e-9);
    EXPECT_GT(delta, 1e-6);  // the check above resolves the overlap
  }
}

// The tangential history survives neighbour rebuilds (remap_history negates it when a pair changes order) and does
// not depend on which particle comes first: a frictional sliding contact gives the same trajectory with a tiny
// skin (rebuild almost every step) and a large one, and with the input order swapped.
TEST(SuperellipseDem2D, HistoryIndependentOfRebuildsAndOrder) {
  const se::Shape s = shape_with_diameter(2.0, 1.5);
  auto run = [&](double skin, bool swap) {
    se::Dem2DSetup setup = base_setup({s}, 0.5, 0.3, 0.0);
    setup.skin = skin;
    std::vector<se::Particle2D> ps(2);
    ps[0].x = 50 * kD, ps[0].y = 50 * kD, ps[0].theta = 0.0, ps[0].vx = 0.3, ps[0].vy = 0.2;
    ps[1].x = 50 * kD + 0.85 * kD, ps[1].y = 50 * kD + 0.1 * kD, ps[1].theta = 0.2, ps[1].vx = -0.3, ps[1].vy = -0.4;
    if (swap) std::swap(ps[0], ps[1]);
    se::SuperellipseDem2D sim(setup, ps);
    sim.step(3000);
    auto p = sim.particles();
    if (swap) std::swap(p[0], p[1]);
    return std::make_pair(p, sim.rebuilds());
  };
  const auto [ref, rebuilds_ref] = run(0.5 * kD, false);
  const auto [fine, rebuilds_fine] = run(1e-7, false);
  const auto [swapped, rebuilds_swapped] = run(0.5 * kD, true);
  EXPECT_GT(rebuilds_fine, 100 * rebuilds_ref);
  (void)rebuilds_swapped;
  for (int i = 0; i < 2; ++i) {
    for (const auto* other : {&fine, &swapped}) {
      EXPECT_NEAR((*other)[i].vx, ref[i].vx, 1e-9);
      EXPECT_NEAR((*other)[i].vy, ref[i].vy, 1e-9);
      EXPECT_NEAR((*other)[i].omega, ref[i].omega, 1e-6);
    }
  }
  // Friction acted: without it the spins would stay zero.
  EXPECT_GT(std::fabs(ref[0].omega), 1.0);
}

// Forces from the tables (one shape, and the A-B table of a mixture in both orders) agree with the exact solver's
// within the tables' measured accuracy, and a table of the wrong shape does not. Force ~ d_n^(3/2), so the
// relative force error is about 1.5 x (h_max error) / d_n: with the measured h_max errors (mean 0.0005-0.002 D,
// bench/results/superellipse_table_accuracy.json) and d_n of 1-4 % of h_max it is a few per cent for
// eta = 2.5, alpha = 2 and up to about 15 % where the long shape eta = 1.5, alpha = 3 is involved (the edge of
// the table's validated range).
TEST(SuperellipseDem2D, TableForcesAgreeWithExact) {
  const se::Shape a = shape_with_diameter(2.5, 2.0), b = shape_with_diameter(1.5, 3.0);
  const se::PairTable taa = table_for(a, a), tab = table_for(a, b), tbb = table_for(b, b);
  // All pairs in one simulation, 3 D apart along x, so that one table upload serves them all.
  auto force_error = [&](int shape_i, int shape_j, const se::PairTable& table) {
    const int npairs = 48;
    se::Dem2DSetup setup = base_setup({a, b}, 0.3, 0.0, 0.0);
    setup.width = (3.0 * npairs + 10.0) * kD;
    std::vector<se::Particle2D> ps;
    for (int k = 0; k < npairs; ++k) {
      const double theta = 0.37 * k, phi = 1.3 + 0.61 * k, rot = 0.23 * k;
      const se::Shape si = shape_i == 0 ? a : b, sj = shape_j == 0 ? a : b;
      // Centre distance for delta_h = 1-4 % from the exact onset (in i's frame, then rotated by rot).
      const se::OverlapParameters op = se::exact_overlap_parameters(si, sj, theta, phi);
      const double L = (1.0 - 0.01 * (1 + k % 4)) * op.h_max;
      se::Particle2D pi, pj;
      pi.x = (5.0 + 3.0 * k) * kD, pi.y = 50 * kD, pi.theta = rot, pi.shape = shape_i;
      pj.x = pi.x + L * std::cos(theta + rot), pj.y = pi.y + L * std::sin(theta + rot);
      pj.theta = rot + phi, pj.shape = shape_j;
      ps.push_back(pi);
      ps.push_back(pj);
    }
    se::SuperellipseDem2D exact(setup, ps);
    setup.method = se::ContactMethod::table;
    setup.tables[shape_i + shape_j] = table;
    se::SuperellipseDem2D tabled(setup, ps);
    EXPECT_TRUE(tabled.uses_table(shape_i + shape_j));
    const auto fe = exact.forces(), ft = tabled.forces();
    double sum_err = 0, sum_ref = 0;
    for (int k = 0; k < npairs; ++k) {
      sum_err += std::hypot(ft[2 * k][0] - fe[2 * k][0], ft[2 * k][1] - fe[2 * k][1]);
      sum_ref += std::hypot(fe[2 * k][0], fe[2 * k][1]);
    }
    return sum_err / sum_ref;
  };
  EXPECT_LT(force_error(0, 0, taa), 0.08);
  EXPECT_LT(force_error(0, 1, tab), 0.2);
  EXPECT_LT(force_error(1, 0, tab), 0.2);
  EXPECT_LT(force_error(1, 1, tbb), 0.2);
  EXPECT_GT(force_error(0, 0, tbb), 0.3);  // the wrong shape's table
}

// The table contacts in vector loops before the pair kernel (host backends) against the same lookup one contact
// at a time inside it: a lattice of randomly turned particles 0.93 D apart (every pair of neighbours within
// reach, some overlapping, some apart beyond the table's margin), for a shape of each form of Eq. 7.7 and for a
// binary mixture (three tables; the A-B table with either particle first). The two differ only where the vector
// loop places fused multiply-adds differently: at most 9e-18 of the largest force at the start and 4e-15 after
// 300 steps (Serial, AVX-512); allowed 1e-12.
TEST(SuperellipseDem2D, VectorTableContactsEqualOneAtATime) {
  auto compare = [](se::Dem2DSetup setup, const std::string& what) {
    setup.method = se::ContactMethod::table;
    setup.width = 14 * kD;
    std::vector<se::Particle2D> ps;
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c) {
        se::Particle2D p;
        p.x = (1.0 + 0.93 * c) * kD, p.y = (0.6 + 0.93 * r) * kD, p.theta = std::fmod(2.39996 * (12 * r + c), 6.283);
        p.shape = setup.shapes.size() == 2 ? (r * 7 + c * 3) % 5 < 2 : 0;
        ps.push_back(p);
      }
    se::SuperellipseDem2D vec(setup, ps);
    setup.vector_table_contacts = false;
    se::SuperellipseDem2D one(setup, ps);
    constexpr bool host = Kokkos::SpaceAccessibility<Kokkos::HostSpace, sievelab::MemSpace>::accessible;
    EXPECT_EQ(vec.stores_table_geometries(), host) << what;
    EXPECT_FALSE(one.stores_table_geometries()) << what;
    auto worst_relative = [](const se::SuperellipseDem2D& a, const se::SuperellipseDem2D& b) {
      const auto fa = a.forces(), fb = b.forces();
      double scale = 0.0, diff = 0.0;
      for (std::size_t k = 0; k < fa.size(); ++k)
        for (int c = 0; c < 3; ++c) {
          scale = std::max(scale, std::fabs(fb[k][c]));
          diff = std::max(diff, std::fabs(fa[k][c] - fb[k][c]));
        }
      EXPECT_GT(scale, 0.0);
      return diff / scale;
    };
    EXPECT_LT(worst_relative(vec, one), 1e-12) << what;
    vec.step(300);
    one.step(300);
    EXPECT_LT(worst_relative(vec, one), 1e-12) << what << " after 300 steps";
    const auto pa = vec.particles(), pb = one.particles();
    for (std::size_t k = 0; k < pa.size(); ++k) ASSERT_NEAR(pa[k].x, pb[k].x, 1e-12 * kD) << what;
  };
  for (double eta : {1.5, 2.0, 2.5, 3.0}) {
    const se::Shape s = shape_with_diameter(eta, 1.8);
    se::Dem2DSetup setup = base_setup({s}, 0.3, 0.3, 9.81);
    setup.tables[0] = table_for(s, s);
    compare(setup, "eta " + std::to_string(eta));
  }
  const se::Shape a = shape_with_diameter(3.0, 1.0), b = shape_with_diameter(1.5, 3.0);  // Figure 7-15
  se::Dem2DSetup mixture = base_setup({a, b}, 0.3, 0.3, 9.81);
  mixture.tables[0] = table_for(a, a);
  mixture.tables[1] = table_for(a, b);
  mixture.tables[2] = table_for(b, b);
  compare(mixture, "mixture");
}

// A tilted elongated ellipse dropped on the floor rocks. Rolling on the floor is damped only by the rolling
// friction (and weakly by the normal damping), so: its mechanical energy (kinetic + m g y) never rises above the
// start and keeps falling, and with a large mu_r it comes to rest lying flat.
TEST(SuperellipseDem2D, RockingEllipseLosesEnergyAndComesToRest) {
  const se::Shape s = shape_with_diameter(2.0, 2.5);
  for (double mu_r : {0.005, 0.1}) {
    se::Dem2DSetup setup = base_setup({s}, 0.3, 0.3, 9.81);
    setup.material.mu_r = mu_r;
    setup.dt = 1e-5;
    std::vector<se::Particle2D> ps(1);
    ps[0].x = 50 * kD, ps[0].y = s.a, ps[0].theta = 0.4;
    se::SuperellipseDem2D sim(setup, ps);
    const double m = sim.mass_of_shape(0);
    auto energy = [&]() { return sim.kinetic_energy() + m * 9.81 * sim.particles()[0].y; };
    const double e0 = energy();
    double highest_late = 0.0, highest_early = 0.0;
    for (int k = 0; k < 100; ++k) {
      sim.step(1000);
      const double e = energy();
      EXPECT_LT(e, e0 * (1.0 + 1e-6)) << "mu_r " << mu_r << " t " << sim.time();
      if (k >= 10 && k < 20) highest_early = std::max(highest_early, e - m * 9.81 * s.b);
      if (k >= 90) highest_late = std::max(highest_late, e - m * 9.81 * s.b);
    }
    EXPECT_LT(highest_late, 0.7 * highest_early) << "mu_r " << mu_r;
    if (mu_r > 0.05) {
      const auto p = sim.particles();
      EXPECT_LT(std::fabs(p[0].omega), 1e-2);
      EXPECT_NEAR(std::remainder(p[0].theta, M_PI), 0.0, 1e-2);
      EXPECT_LT(std::fabs(p[0].y - s.b), 0.05 * s.b);
    }
  }
}
