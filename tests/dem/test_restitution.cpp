// Restitution of the two damping laws.
// Eq. 3.3: restitution does not depend on speed; ORACLES.md tabulates it (RK4 of the non-dimensional ODE).
// Eq. 4.3: restitution depends on speed; the reference is an RK4 integration of m x'' = −(K x^1.5 + c √x x')
// written here, independent of the engine.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/impact.hpp"

using namespace sievelab;
using namespace sievelab::test;

TEST(Restitution, TsujiLawMatchesOracleTable) {
  const double gammas[] = {0.0, 0.035, 0.05, 0.089, 0.12, 0.3, 0.41};
  const double e_ref[] = {1.0000, 0.9029, 0.8653, 0.7773, 0.7162, 0.4670, 0.3719};
  for (int k = 0; k < 7; ++k) {
    Props p;
    p.gamma_n = gammas[k];
    for (bool wall : {false, true}) {
      const ImpactResult r = run_impact(p, 0.3, wall);
      std::printf("[ restitution ] %s gamma_n = %.3f: e %.6f (ref %.4f)\n", wall ? "wall" : "pair", gammas[k],
                  r.v_out / r.v_in, e_ref[k]);
      // 0.01 is the tolerance; the integrator reproduces the table to ~1e-3.
      EXPECT_NEAR(r.v_out / r.v_in, e_ref[k], 0.01) << "gamma_n = " << gammas[k] << (wall ? " wall" : " pair");
    }
  }
}

TEST(Restitution, TsujiLawDoesNotDependOnSpeed) {
  Props p;
  p.gamma_n = 0.3;
  const double e1 = run_impact(p, 0.05, true).v_out / 0.05;
  const double e2 = run_impact(p, 1.0, true).v_out / 1.0;
  EXPECT_NEAR(e1, e2, 0.005);
}

namespace {
// RK4 of the Eq. 4.3 sphere–wall ODE; returns −x'(end)/v0.
double brilliantov_reference(const Props& p, double v0) {
  const double m = mass(p);
  const double e_eff = p.E / (1 - p.poisson * p.poisson);
  const double K = 2.0 / 3.0 * e_eff * std::sqrt(p.radius);
  const double c = p.gamma_n * e_eff * std::sqrt(p.radius);
  auto acc = [&](double x, double v) {
    if (x <= 0) return 0.0;
    const double f = K * std::pow(x, 1.5) + c * std::sqrt(x) * v;
    return f > 0 ? -f / m : 0.0;
  };
  const double tc_est = 2.9432 * std::pow(5 * m * v0 * v0 / (4 * K), 0.4) / v0;
  const double h = tc_est / 200000;
  double x = 0, v = v0;
  for (;;) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn < 0) return -vn / v0;
    x = xn;
    v = vn;
  }
}
}  // namespace

TEST(Restitution, BrilliantovLawMatchesIndependentOdeAtTwoSpeeds) {
  Props p;
  p.law = DampingLaw::Brilliantov;
  p.density = 7500;  // Table 4-2 particles
  p.gamma_n = 2e-5;  // s; a tenth of Table 4-2's 2e-4 s so that both impacts rebound measurably
  const double e_slow = brilliantov_reference(p, 0.1), e_fast = brilliantov_reference(p, 1.0);
  EXPECT_GT(e_slow - e_fast, 0.05);  // the law depends on speed: the test must see it
  for (double v0 : {0.1, 1.0}) {
    const ImpactResult r = run_impact(p, v0, true);
    const double ref = v0 == 0.1 ? e_slow : e_fast;
    // 0.005: the engine resolves a contact with ~50 steps; its restitution error is ~1e-3.
    EXPECT_NEAR(r.v_out / v0, ref, 0.005) << "v0 = " << v0;
  }
}
