// Table 7-2 forces and torques against hand-computed cases (each value written out from the table's formulas).
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/superellipse/contact_force.hpp"

namespace se = sievelab::superellipse;

namespace {
// Two unit circles (eta = 2, a = b = 1) of mass 2 and 6 at (0, 0) and (1.98, 0): d_n = 0.02, n = (1, 0),
// contact point (0.99, 0). Thesis material: E = 1e7 Pa, nu = 0.29, gamma_n = gamma_t = 0.3, mu = 0.3, mu_r = 0.005.
const se::Shape circle{1.0, 1.0, 2.0};
const se::PairMaterial mat{1e7, 0.29, 1e7, 0.29, 0.3, 0.3, 0.3, 0.005};
const double Ec = 1e7 / (2.0 * (1.0 - 0.29 * 0.29));
const double Rm = 0.5, mij = 2.0 * 6.0 / 8.0, dn = 0.02;
const double Fcn = 4.0 / 3.0 * Ec * std::sqrt(Rm) * std::pow(dn, 1.5);
const double xi_max = 0.3 * (2.0 - 0.29) / (2.0 * (1.0 - 0.29)) * dn;

se::ContactGeometry geometry(se::Vec2 n, se::Vec2 point, double depth) {
  se::ContactGeometry g{};
  g.status = se::ContactStatus::converged;
  g.depth = depth;
  g.normal = n;
  g.point = point;
  return g;
}
se::ParticleState2D particle(se::Vec2 x, se::Vec2 v, double w, double m) { return {circle, x, 0.0, v, w, m}; }
}  // namespace

// At rest: only the Hertz force, along -n on i, and no torque (r_i is parallel to n).
TEST(ContactForce, StaticOverlapIsHertz) {
  double xi = 0.0;
  const se::ContactForce2D f = se::contact_force(particle({0, 0}, {0, 0}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6),
                                                 geometry({1, 0}, {0.99, 0}, dn), mat, 1e-5, xi);
  EXPECT_NEAR(f.force_i.x, -Fcn, 1e-9 * Fcn);
  EXPECT_NEAR(f.force_i.y, 0.0, 1e-12);
  EXPECT_NEAR(f.torque_i, 0.0, 1e-12);
  EXPECT_NEAR(f.torque_j, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.elastic_normal, Fcn);
}

// Approaching at 0.1 m/s: F_dn = -gamma_n sqrt(8 E_c sqrt(R_m d_n) m_ij) * 0.1 along n, so the repulsion grows.
TEST(ContactForce, NormalDampingOpposesApproach) {
  double xi = 0.0;
  const se::ContactForce2D f = se::contact_force(particle({0, 0}, {0.1, 0}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6),
                                                 geometry({1, 0}, {0.99, 0}, dn), mat, 1e-5, xi);
  const double Fdn = 0.3 * std::sqrt(8.0 * Ec * std::sqrt(Rm * dn) * mij) * 0.1;
  EXPECT_NEAR(f.force_i.x, -Fcn - Fdn, 1e-9 * Fcn);
}

// Separating fast: elastic minus damping would be attractive, so the normal force is clamped at zero.
TEST(ContactForce, NoAttractionWhenSeparatingFast) {
  double xi = 0.0;
  const se::ContactForce2D f = se::contact_force(particle({0, 0}, {-100, 0}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6),
                                                 geometry({1, 0}, {0.99, 0}, dn), mat, 1e-5, xi);
  EXPECT_DOUBLE_EQ(f.force_i.x, 0.0);
}

// Tangential sliding of i upwards at 0.2 m/s for one step dt = 1e-5: xi = 2e-6 along t = (0, 1);
// F_ct = -mu F_cn [1 - (1 - xi/xi_max)^1.5], F_dt = -gamma_t sqrt(6 mu m_ij F_cn sqrt(1 - xi/xi_max)/xi_max) 0.2;
// torques r_i x F_t with r_i = (0.99, 0) and r_j = (-0.99, 0).
TEST(ContactForce, TangentialForceAndTorques) {
  double xi = 0.0;
  const se::ContactForce2D f = se::contact_force(particle({0, 0}, {0, 0.2}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6),
                                                 geometry({1, 0}, {0.99, 0}, dn), mat, 1e-5, xi);
  const double x = 2e-6, r = x / xi_max;
  const double Fct = -0.3 * Fcn * (1.0 - std::pow(1.0 - r, 1.5));
  const double Fdt = -0.3 * std::sqrt(6.0 * 0.3 * mij * Fcn * std::sqrt(1.0 - r) / xi_max) * 0.2;
  EXPECT_DOUBLE_EQ(xi, x);
  EXPECT_NEAR(f.force_i.y, Fct + Fdt, 1e-9 * std::fabs(Fct + Fdt));
  EXPECT_NEAR(f.torque_i, 0.99 * (Fct + Fdt), 1e-9 * std::fabs(Fct + Fdt));
  EXPECT_NEAR(f.torque_j, -0.99 * -(Fct + Fdt), 1e-9 * std::fabs(Fct + Fdt));
}

// Full sliding: the history is clamped at xi_max, F_t = -mu F_cn sign(xi) and the damping term vanishes.
TEST(ContactForce, SlidingCapsTangentialForceAtCoulomb) {
  double xi = 10.0;
  const se::ContactForce2D f = se::contact_force(particle({0, 0}, {0, 0.2}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6),
                                                 geometry({1, 0}, {0.99, 0}, dn), mat, 1e-5, xi);
  EXPECT_DOUBLE_EQ(xi, xi_max);
  EXPECT_NEAR(f.force_i.y, -0.3 * Fcn, 1e-9 * Fcn);
}

// Off-centre contact of non-circular particles: r_i = (0.5, 0.3) and n = (1, 0), so the normal force alone
// gives T_i = r_i x (-F_cn, 0) = 0.3 F_cn, and T_j = r_j x (F_cn, 0) with r_j = (0.5 - 1.2, 0.3) = -0.3 F_cn.
// Rolling friction with w_i = 2 rad/s adds -mu_r |r_i| F_cn.
TEST(ContactForce, NormalForceTorqueAndRollingFriction) {
  se::ParticleState2D pi = particle({0, 0}, {0, 0}, 2.0, 2), pj = particle({1.2, 0}, {0, 0}, 0, 6);
  pi.shape = pj.shape = {1.0, 0.5, 2.0};  // R_i = R_j = 1: same R_m as the circles
  // With w_i = 2 the contact point moves at w x r_i = (-0.6, 1.0): damping terms appear, so this test sets
  // gamma_n = gamma_t = mu = 0 and checks the normal and rolling torques only.
  se::PairMaterial m = mat;
  m.gamma_n = m.gamma_t = m.mu = 0.0;
  double xi = 0.0;
  const se::ContactForce2D f = se::contact_force(pi, pj, geometry({1, 0}, {0.5, 0.3}, dn), m, 1e-5, xi);
  const double ri = std::hypot(0.5, 0.3);
  EXPECT_NEAR(f.force_i.x, -Fcn, 1e-9 * Fcn);
  EXPECT_NEAR(f.torque_i, 0.3 * Fcn - 0.005 * ri * Fcn, 1e-9 * Fcn);
  EXPECT_NEAR(f.torque_j, -0.3 * Fcn, 1e-9 * Fcn);
}

// Apart, or a failed solve: no force, and the tangential history is forgotten.
TEST(ContactForce, NoForceWithoutValidOverlap) {
  double xi = 1e-6;
  se::ContactForce2D f = se::contact_force(particle({0, 0}, {0, 0}, 0, 2), particle({2.1, 0}, {0, 0}, 0, 6),
                                           geometry({1, 0}, {1.05, 0}, -0.1), mat, 1e-5, xi);
  EXPECT_DOUBLE_EQ(f.force_i.x, 0.0);
  EXPECT_DOUBLE_EQ(xi, 0.0);
  xi = 1e-6;
  se::ContactGeometry g = geometry({1, 0}, {0.99, 0}, dn);
  g.status = se::ContactStatus::not_converged;
  f = se::contact_force(particle({0, 0}, {0, 0}, 0, 2), particle({1.98, 0}, {0, 0}, 0, 6), g, mat, 1e-5, xi);
  EXPECT_DOUBLE_EQ(f.force_i.x, 0.0);
  EXPECT_DOUBLE_EQ(xi, 0.0);
}
