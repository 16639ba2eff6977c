// Rolling resistance, Eq. 3.5: M_r = −μr·R·|Fn|·ω̂.
// (1) A sphere spinning about the wall normal has no slip at the contact, so only M_r acts:
//     I dω/dt = −μr R m g (ORACLES.md) → dω/dt = −5 μr g / (2R).
// (2) A sphere rolling without slip on a flat wall: m dv/dt = Ft, I dω/dt = −Ft R − μr R m g, v = ωR
//     → dω/dt = −μr R m g / (I + m R²) = −5 μr g / (7R).
#include <gtest/gtest.h>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
constexpr double g = 9.81;

// Least-squares slope of ω_axis(t) over a run of `duration` s.
double spin_down_rate(std::array<double, 3> v0, std::array<double, 3> w0, int axis, double duration) {
  Props p;
  p.mu_s = 0.3;
  p.mu_r = 0.01;
  p.gamma_n = 0.3;
  SystemSpec s = empty_system(p, 1.0);
  s.gravity = {0, 0, -g};
  s.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, 0));
  const double d0 = std::pow(mass(p) * g / hertz_K(p, p.radius), 2.0 / 3.0);
  ParticleSpec q = sphere(p, {0, 0, p.radius - d0}, v0);
  q.w = w0;
  s.add_particle(q);
  Simulation sim(s, test_options());
  const long n = static_cast<long>(duration / sim.dt());
  double st = 0, sw = 0, stt = 0, stw = 0, cnt = 0;
  for (long k = 0; k < n; ++k) {
    sim.step();
    if (k % 10 == 0) {
      const double t = sim.time(), w = sim.snapshot().w[0][axis];
      st += t, sw += w, stt += t * t, stw += t * w, cnt += 1;
    }
  }
  return (cnt * stw - st * sw) / (cnt * stt - st * st);
}
}  // namespace

TEST(RollingResistance, SpinAboutTheNormalDeceleratesAtMuRRmgOverI) {
  const double R = 1e-3, w0 = 50.0;
  const double expected = -5.0 * 0.01 * g / (2.0 * R);  // −122.6 rad/s², stops after 0.41 s
  const double rate = spin_down_rate({0, 0, 0}, {0, 0, w0}, 2, 0.2);
  // The contact force is constant (m g), so the only error is the normal contact's small oscillation: 1 %.
  EXPECT_NEAR(rate / expected, 1.0, 0.01);
}

TEST(RollingResistance, RollingSphereDeceleratesAsTheAnalyticValue) {
  const double R = 1e-3, v0 = 0.2;
  const double expected = -5.0 * 0.01 * g / (7.0 * R);  // −70.1 rad/s², stops after 2.9 s
  const double rate = spin_down_rate({v0, 0, 0}, {0, v0 / R, 0}, 1, 0.2);
  // The tangential spring of Eq. 4.4 rings around the no-slip state; the fitted slope over 0.2 s averages it:
  // 2 % covers it.
  EXPECT_NEAR(rate / expected, 1.0, 0.02);
}
