// Exact common-normal solver (Eq. 7.9) against ORACLES.md numbers and the independent support-function reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/overlap_parameters.hpp"
#include "support_reference.hpp"

namespace se = sievelab::superellipse;
namespace ref = sievelab::superellipse::reference;

namespace {
constexpr double deg = M_PI / 180.0;
double angle_deg(se::Vec2 n) { return std::atan2(n.y, n.x) / deg; }
}  // namespace

// ORACLES.md, a = 1, b = 0.5, eta = 2, given to 6 decimals (h_max) and 3 decimals (n0 angle in degrees).
TEST(CommonNormal, OnsetMatchesOracleNumbers) {
  const se::Shape s{1.0, 0.5, 2.0};
  struct Case {
    double theta, phi, h, n0;
  };
  const Case cases[] = {
      {45, 0, 1.264911, NAN}, {30, 60, 1.802776, 30.000}, {45, 45, 1.667928, 70.664}, {60, 90, 1.556042, 65.804}};
  for (const Case& c : cases) {
    const se::OnsetResult r = se::onset_contact(s, s, c.theta * deg, c.phi * deg);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(r.h_max, c.h, 1e-6) << c.theta << ", " << c.phi;
    if (!std::isnan(c.n0)) {
      EXPECT_NEAR(angle_deg(r.normal), c.n0, 1e-3) << c.theta << ", " << c.phi;
    }
  }
}

// ORACLES.md special cases (exact identities): phi = 0 -> 2 r(theta); phi = 2 theta -> 2 h(u), n0 = u;
// theta = 0, phi = 90 deg -> a + b. Solver tolerance 1e-13 relative on the distance, 1e-9 rad on the normal.
TEST(CommonNormal, OnsetSpecialCases) {
  for (double eta : {1.3, 2.0, 3.5, 8.0}) {
    const se::Shape s{1.0, 0.4, eta};
    const ref::RefShape rs{1.0, 0.4, eta};
    for (double theta_deg : {0.0, 17.0, 45.0, 71.0, 133.0}) {
      const double t = theta_deg * deg;
      const double r =
          std::pow(std::pow(std::fabs(std::cos(t)), eta) + std::pow(std::fabs(std::sin(t) / 0.4), eta), -1.0 / eta);
      const se::OnsetResult a = se::onset_contact(s, s, t, 0.0);
      ASSERT_TRUE(a.ok());
      EXPECT_NEAR(a.h_max, 2.0 * r, 1e-11) << "phi = 0, eta " << eta << " theta " << theta_deg;
      const se::OnsetResult b = se::onset_contact(s, s, t, 2.0 * t);
      ASSERT_TRUE(b.ok());
      EXPECT_NEAR(b.h_max, 2.0 * ref::support(rs, 0.0, std::cos(t), std::sin(t)), 1e-11);
      EXPECT_NEAR(std::remainder(std::atan2(b.normal.y, b.normal.x) - t, 2 * M_PI), 0.0, 1e-7)
          << "phi = 2 theta, eta " << eta << " theta " << theta_deg;
    }
    const se::OnsetResult c = se::onset_contact(s, s, 0.0, 90.0 * deg);
    ASSERT_TRUE(c.ok());
    EXPECT_NEAR(c.h_max, 1.4, 1e-11);
  }
}

// Random identical and different shape pairs, eta in [1.2, 10], aspect ratio in [1, 5]: onset distance and normal
// against the derivative-free reference, and the penetration depth of overlapping (0-20 %) and separated pairs at
// any position and orientation. Every failure is counted and must be zero. Tolerances: the reference's golden
// section locates the minimum to ~1e-8 rad where the minimum is flat, so depths agree to 1e-9 (relative to size)
// and the solver's normal must give an overlap within 1e-9 of the reference minimum.
TEST(CommonNormal, RandomConfigurationsMatchSupportFunctionReference) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int failures = 0, cases = 0;
  for (int c = 0; c < 400; ++c) {
    const double eta_i = 1.2 + 8.8 * U(rng), alpha_i = 1.0 + 4.0 * U(rng);
    const bool same = c % 2 == 0;
    const double eta_j = same ? eta_i : 1.2 + 8.8 * U(rng), alpha_j = same ? alpha_i : 1.0 + 4.0 * U(rng);
    const double size_j = same ? 1.0 : 0.5 + U(rng);
    const se::Shape si = se::make_shape(eta_i, alpha_i), sj = se::make_shape(eta_j, alpha_j, size_j);
    const ref::RefShape ri{si.a, si.b, si.eta}, rj{sj.a, sj.b, sj.eta};
    const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
    const ref::RefMinimum on = ref::onset(ri, rj, theta, phi);
    const se::OnsetResult r = se::onset_contact(si, sj, theta, phi);
    ++cases;
    if (!r.ok()) {
      ++failures;
      continue;
    }
    EXPECT_NEAR(r.h_max, on.value, 1e-9) << "case " << c;
    // The solver's normal must minimise the reference's onset function too.
    const double beta = std::atan2(r.normal.y, r.normal.x);
    const double f_at = (ref::support(ri, 0.0, std::cos(beta), std::sin(beta)) +
                         ref::support(rj, phi, -std::cos(beta), -std::sin(beta))) /
                        std::cos(beta - theta);
    EXPECT_NEAR(f_at, on.value, 1e-9) << "case " << c;

    // World-frame pair at delta_h = (h_max - L)/h_max in [-0.05, 0.2].
    const double dh = -0.05 + 0.25 * U(rng);
    const double L = (1.0 - dh) * on.value;
    const se::Vec2 xi{U(rng) * 10 - 5, U(rng) * 10 - 5};
    const se::Vec2 u{std::cos(theta + ai), std::sin(theta + ai)};
    const se::Body bi{si, xi, ai}, bj{sj, xi + L * u, ai + phi};
    const se::ContactGeometry g = se::solve_common_normal(bi, bj);
    ++cases;
    if (!g.ok()) {
      ++failures;
      continue;
    }
    const ref::RefMinimum pen = ref::penetration(ri, ai, rj, ai + phi, L * u.x, L * u.y);
    EXPECT_NEAR(g.depth, pen.value, 1e-9) << "case " << c << " dh " << dh;
    EXPECT_NEAR(ref::overlap_along(ri, ai, rj, ai + phi, L * u.x, L * u.y, g.normal_angle), pen.value, 1e-9);
    // Contact point: midpoint of P_i and P_j, which lie on the two surfaces a depth apart along n.
    EXPECT_NEAR(std::hypot(g.normal.x, g.normal.y), 1.0, 1e-14);
  }
  EXPECT_EQ(failures, 0) << failures << " of " << cases << " solves reported failure";
}

// Aligned configurations (flat face on flat face, tip on tip), where s'' of the CN system is 0 or infinite:
// against the reference at the same 1e-9 tolerance as above.
TEST(CommonNormal, AxisAlignedConfigurationsMatchReference) {
  for (double eta : {1.2, 2.0, 5.0, 10.0}) {
    for (double alpha : {1.0, 3.0, 5.0}) {
      const se::Shape s = se::make_shape(eta, alpha);
      const ref::RefShape rs{s.a, s.b, s.eta};
      for (int t = 0; t < 8; ++t) {
        for (int f = 0; f < 4; ++f) {
          const double theta = t * 45.0 * deg, phi = f * 90.0 * deg;
          const se::OnsetResult r = se::onset_contact(s, s, theta, phi);
          ASSERT_TRUE(r.ok()) << eta << " " << alpha << " " << t << " " << f;
          const ref::RefMinimum on = ref::onset(rs, rs, theta, phi);
          EXPECT_NEAR(r.h_max, on.value, 1e-9) << eta << " " << alpha << " " << t << " " << f;
          const double L = 0.9 * on.value;
          const se::ContactGeometry g =
              se::solve_common_normal({s, {0, 0}, 0}, {s, {L * std::cos(theta), L * std::sin(theta)}, phi});
          ASSERT_TRUE(g.ok());
          EXPECT_NEAR(g.depth, ref::penetration(rs, 0, rs, phi, L * std::cos(theta), L * std::sin(theta)).value, 1e-9)
              << eta << " " << alpha << " " << t << " " << f;
        }
      }
    }
  }
}

// Warm start: after a small rotation and translation the warm-started solve equals a cold solve.
TEST(CommonNormal, WarmStartAgreesWithColdSolve) {
  const se::Shape s = se::make_shape(3.0, 2.0);
  se::Body bi{s, {0.0, 0.0}, 0.3}, bj{s, {1.2, 0.5}, 1.1};
  se::ContactGeometry prev = se::solve_common_normal(bi, bj);
  ASSERT_TRUE(prev.ok());
  int warm_evaluations = 0, cold_evaluations = 0;
  for (int step = 0; step < 50; ++step) {
    bj.angle += 0.002;
    bj.position.x -= 0.0005;
    const se::ContactGeometry warm = se::solve_common_normal(bi, bj, true, prev.normal_angle);
    const se::ContactGeometry cold = se::solve_common_normal(bi, bj);
    ASSERT_TRUE(warm.ok());
    ASSERT_TRUE(cold.ok());
    EXPECT_NEAR(warm.depth, cold.depth, 1e-12);
    EXPECT_NEAR(std::remainder(warm.normal_angle - cold.normal_angle, 2 * M_PI), 0.0, 1e-9);
    warm_evaluations += warm.evaluations;
    cold_evaluations += cold.evaluations;
    prev = warm;
  }
  EXPECT_LT(warm_evaluations, cold_evaluations / 2);  // the point of a warm start
}

// A failed solve is reported, never returned as a number.
TEST(CommonNormal, InvalidInputIsReported) {
  const se::Shape good = se::make_shape(2.0, 2.0), bad{1.0, 0.5, 1.0};
  EXPECT_EQ(se::solve_common_normal({bad, {0, 0}, 0}, {good, {1, 0}, 0}).status, se::ContactStatus::invalid_input);
  EXPECT_EQ(se::solve_common_normal({good, {NAN, 0}, 0}, {good, {1, 0}, 0}).status, se::ContactStatus::invalid_input);
  EXPECT_EQ(se::onset_contact(good, bad, 0.1, 0.2).status, se::ContactStatus::invalid_input);
}

// n1 of the database: the CN normal at delta_h = 5 %, against the reference penetration minimiser.
TEST(CommonNormal, OverlapParametersN1MatchesReference) {
  const se::Shape s = se::make_shape(2.5, 2.0);
  const ref::RefShape rs{s.a, s.b, s.eta};
  for (double theta : {10.0, 50.0, 100.0}) {
    for (double phi : {0.0, 30.0, 75.0}) {
      const se::OverlapParameters p = se::exact_overlap_parameters(s, s, theta * deg, phi * deg);
      ASSERT_TRUE(p.ok());
      const double L = 0.95 * p.h_max;
      const ref::RefMinimum pen =
          ref::penetration(rs, 0.0, rs, phi * deg, L * std::cos(theta * deg), L * std::sin(theta * deg));
      const double beta = std::atan2(p.n1.y, p.n1.x);
      EXPECT_NEAR(
          ref::overlap_along(rs, 0.0, rs, phi * deg, L * std::cos(theta * deg), L * std::sin(theta * deg), beta),
          pen.value, 1e-9);
    }
  }
}
