// Friction (ORACLES.md): a sphere with rotation locked on a plane inclined at θ sticks if tan θ < μ and
// otherwise slides with acceleration g(sin θ − μ cos θ). The incline is made by tilting gravity.
// Also: the tangential history is carried across a neighbour-list rebuild (forces unchanged).
#include <gtest/gtest.h>

#include "core/scenes/settle.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
constexpr double g = 9.81;

struct InclineRun {
  double displacement;  // along the slope after the run
  double acceleration;  // least-squares slope of v(t) over the second half
};

InclineRun run_incline(double theta, double mu, double duration) {
  Props p;
  p.mu_s = mu;
  p.gamma_n = 0.3;
  SystemSpec s = empty_system(p, 1.0);
  s.gravity = {g * std::sin(theta), 0, -g * std::cos(theta)};
  s.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, 0));
  // start at the static overlap δ0 = (m g cos θ / K)^(2/3) so that the normal force is balanced
  const double d0 = std::pow(mass(p) * g * std::cos(theta) / hertz_K(p, p.radius), 2.0 / 3.0);
  s.add_particle(sphere(p, {0, 0, p.radius - d0}));
  SimOptions o = test_options();
  o.lock_rotation = true;
  Simulation sim(s, o);
  const long n = static_cast<long>(duration / sim.dt());
  std::vector<double> ts, vs;
  for (long k = 0; k < n; ++k) {
    sim.step();
    if (k > n / 2 && k % 10 == 0) {
      ts.push_back(sim.time());
      vs.push_back(sim.snapshot().v[0][0]);
    }
  }
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (size_t i = 0; i < ts.size(); ++i) st += ts[i], sv += vs[i], stt += ts[i] * ts[i], stv += ts[i] * vs[i];
  const double nn = static_cast<double>(ts.size());
  return {sim.snapshot().x[0][0], (nn * stv - st * sv) / (nn * stt - st * st)};
}
}  // namespace

TEST(Friction, SticksBelowTheFrictionAngle) {
  const double mu = 0.3, theta = 0.8 * std::atan(mu);
  const InclineRun r = run_incline(theta, mu, 0.1);
  // A sliding sphere would have moved ½·g(sinθ)·t² ≈ 9 mm; a sticking one moves by the tangential spring
  // deflection only, below ξs,max = μ(2−σ)/(2(1−σ))·δ0 ≈ 0.04 µm; 1 µm is a generous bound.
  EXPECT_LT(std::fabs(r.displacement), 1e-6);
}

TEST(Friction, SlidesAboveTheFrictionAngleWithTheCoulombAcceleration) {
  const double mu = 0.3;
  for (double theta : {1.3 * std::atan(mu), 2.0 * std::atan(mu)}) {
    const InclineRun r = run_incline(theta, mu, 0.05);
    const double expected = g * (std::sin(theta) - mu * std::cos(theta));
    EXPECT_NEAR(r.acceleration / expected, 1.0, 0.01) << "theta = " << theta;
  }
}

TEST(Friction, TangentialForceIsContinuousAcrossAForcedRebuild) {
  // A settling frictional bed. The forces are evaluated on one state (history not advanced), the bed is
  // re-sorted and its list rebuilt by hand, and the forces are evaluated again with the carried-over history:
  // they must agree to summation-order round-off (the re-sort changes the order; on CUDA the atomics do too). A control that
  // forgets the history must differ, so the history really carries force here. One simulation only, so the
  // test holds on backends whose runs are not bitwise repeatable.
  SettleParams sp;
  sp.n = 400;
  sp.side = 0.012;
  Simulation sim(settle_scene(sp), test_options());
  sim.step(static_cast<long>(0.08 / sim.dt()));
  sim.evaluate_forces();
  const HostSnapshot before = sim.snapshot();
  const long rebuilds = sim.rebuilds();
  sim.rebuild_neighbors();
  sim.evaluate_forces();
  const HostSnapshot after = sim.snapshot();
  sim.reset_history();
  sim.evaluate_forces();
  const HostSnapshot forgotten = sim.snapshot();
  double scale = 0, diff_rebuilt = 0, diff_forgotten = 0;
  for (size_t i = 0; i < before.force.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      scale = std::max(scale, std::fabs(before.force[i][k]));
      diff_rebuilt = std::max(diff_rebuilt, std::fabs(before.force[i][k] - after.force[i][k]));
      diff_forgotten = std::max(diff_forgotten, std::fabs(before.force[i][k] - forgotten.force[i][k]));
    }
  // round-off of the force arithmetic: FP64, or FP32 in mixed precision (ε = 1.2e-7; a few ulps of the
  // largest force after the re-ordered sums)
  const double roundoff = test_options().precision == Precision::Mixed ? 1e-6 : 1e-9;
  EXPECT_LT(diff_rebuilt, roundoff * scale);
  EXPECT_GT(diff_forgotten, 1e-3 * scale);
  EXPECT_EQ(sim.rebuilds(), rebuilds + 1);
}
