// Hertz head-on impact without damping against the closed forms of ORACLES.md:
//   δmax = (5 m* v0² / (4K))^(2/5),  t_c = 2.9432 δmax / v0.
// Tolerance 0.5 % (issue 2) at the default time step (about 40–60 steps per contact here: velocity Verlet's
// O(dt²) error is ~1e-3 relative; the sub-step interpolation of the peak and of the crossings is better).
#include <gtest/gtest.h>

#include "tests/dem/impact.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
void check(bool wall, double v0) {
  Props p;
  const double m = mass(p);
  const double m_eff = wall ? m : 0.5 * m;
  const double r_eff = wall ? p.radius : 0.5 * p.radius;
  const double K = hertz_K(p, r_eff);
  const double dmax = std::pow(5 * m_eff * v0 * v0 / (4 * K), 0.4);
  const double tc = 2.9432 * dmax / v0;
  const ImpactResult r = run_impact(p, v0, wall);
  std::printf("[ impact ] %s v0 = %.2f m/s: delta_max %.6e (ref %.6e), t_c %.6e s (ref %.6e), %.0f steps\n",
              wall ? "wall" : "pair", v0, r.delta_max, dmax, r.contact_time, tc, r.contact_time / r.dt);
  EXPECT_NEAR(r.delta_max / dmax, 1.0, 5e-3) << "delta_max " << r.delta_max << " expected " << dmax;
  EXPECT_NEAR(r.contact_time / tc, 1.0, 5e-3) << "t_c " << r.contact_time << " expected " << tc;
  EXPECT_NEAR(r.v_out / v0, 1.0, 5e-3);  // elastic: no energy lost
}
}  // namespace

TEST(HertzImpact, SphereSphereMatchesClosedForm) { check(false, 0.3); }
TEST(HertzImpact, SphereSphereSlowImpact) { check(false, 0.05); }
TEST(HertzImpact, SphereWallMatchesClosedForm) { check(true, 0.3); }

TEST(HertzImpact, NonDimensionalOracle) {
  // ORACLES.md: m* = K = v0 = 1 gives δmax = 1.0934 and t_c = 3.2180; check the closed form constants.
  EXPECT_NEAR(std::pow(5.0 / 4.0, 0.4), 1.0934, 1e-4);
  EXPECT_NEAR(2.9432 * std::pow(5.0 / 4.0, 0.4), 3.2180, 2e-4);
}
