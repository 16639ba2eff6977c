// A sphere resting on a floor vibrated as z = A sin(2πft): with Γ = A(2πf)²/g < 1 it stays in contact;
// with Γ > 1 it leaves when the floor's acceleration −A(2πf)² sin(2πft) first reaches −g, i.e. at phase
// asin(1/Γ)/(2π) of the period (issue 2: within 5 % of the period).
// The sphere starts at the static overlap moving with the floor (velocity A·2πf at t = 0), so the start of
// the vibration is smooth. E = 1e9 Pa keeps the contact's own period (0.3 ms) far below the vibration period.
#include <gtest/gtest.h>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
constexpr double g = 9.81, f = 20.0;

// Returns the phase (in periods) of the first loss of contact, or −1 if contact held for `periods`.
double first_detachment_phase(double gamma, double periods) {
  Props p;
  p.E = 1e9;
  p.gamma_n = 0.3;
  const double w = 2 * kPi * f, A = gamma * g / (w * w);
  SystemSpec s = empty_system(p, 1.0);
  s.gravity = {0, 0, -g};
  Wall floor = plane_wall({0, 0, 0}, {0, 0, 1}, 0);
  set_vibration(floor, A, f, {0, 0, 1}, 0.0);
  s.add_wall(floor);
  const double d0 = std::pow(mass(p) * g / hertz_K(p, p.radius), 2.0 / 3.0);
  s.add_particle(sphere(p, {0, 0, p.radius - d0}, {0, 0, A * w}));
  Simulation sim(s, test_options());
  const long n = static_cast<long>(periods / f / sim.dt());
  for (long k = 0; k < n; ++k) {
    sim.step();
    const double floor_z = A * std::sin(w * sim.time());
    if (sim.snapshot().x[0][2] - p.radius > floor_z) return sim.time() * f;
  }
  return -1.0;
}
}  // namespace

TEST(VibratingWall, StaysInContactBelowOneG) { EXPECT_EQ(first_detachment_phase(0.8, 3.0), -1.0); }

TEST(VibratingWall, LeavesWhereTheWallAccelerationReachesMinusG) {
  for (double gamma : {1.5, 3.0}) {
    const double expected = std::asin(1.0 / gamma) / (2 * kPi);
    const double phase = first_detachment_phase(gamma, 1.0);
    ASSERT_GT(phase, 0.0) << "Gamma = " << gamma;
    EXPECT_NEAR(phase, expected, 0.05) << "Gamma = " << gamma;
  }
}
