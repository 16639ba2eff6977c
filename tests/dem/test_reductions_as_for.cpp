// The step's kernels launched as parallel_for with threshold atomics (SimOptions::reductions_as_for, meant
// for GPUs: Kokkos 3.4's CUDA reductions launch at most 256 blocks) against the same kernels launched as
// parallel_reduce. The kernels and their forces are the same; only how the monitors reach the host differs,
// and the host asks them only "past the threshold?" (a rebuild, a failure). So on a host backend the two
// runs must agree bit for bit, rebuild for rebuild, and fail with the same message; on a GPU both launches
// sum forces with atomics, whose order varies, and the runs agree to round-off grown over the steps.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {

constexpr bool kHost = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;

SimOptions launched(int as_for) {
  SimOptions o = test_options();
  o.reductions_as_for = as_for;
  o.pair_chunks = 0;  // the host's variants that always reduce
  o.kick_drift_chunks = 0;
  o.pair_blocks = 0;
  o.warn = false;
  return o;
}

std::string failure_of(const SystemSpec& s, const SimOptions& o, long steps) {
  try {
    Simulation sim(s, o);
    sim.step(steps);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ReductionsAsFor, TheSameRunAsReductions) {
  const SystemSpec spec = falling_spheres_on_a_floor();  // pair, wall and kick-drift kernels, rebuilds
  Simulation reduced(spec, launched(0)), as_for(spec, launched(1));
  reduced.step(400);
  as_for.step(400);
  EXPECT_GT(reduced.rebuilds(), 2);
  const HostSnapshot a = reduced.snapshot(), b = as_for.snapshot();
  ASSERT_EQ(a.size(), b.size());
  if (kHost) {
    EXPECT_EQ(reduced.rebuilds(), as_for.rebuilds());  // the displacement monitor decided alike
    long differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int c = 0; c < 3; ++c) differ += (a.x[i][c] != b.x[i][c]) + (a.v[i][c] != b.v[i][c]) + (a.w[i][c] != b.w[i][c]);
    EXPECT_EQ(differ, 0) << "components of x, v, w that differ";
    return;
  }
  // GPU: a rebuild may come a step apart, and positions part by round-off; a kernel that skipped or
  // repeated rows would move spheres by their speed × the steps (up to 0.5 m/s × 4 ms = 2 mm)
  EXPECT_LE(std::labs(reduced.rebuilds() - as_for.rebuilds()), 1);
  double rms = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) rms += (a.x[i][c] - b.x[i][c]) * (a.x[i][c] - b.x[i][c]);
  rms = std::sqrt(rms / a.size());
  EXPECT_LT(rms, 1e-3 * 0.8e-3) << "rms position difference, m (a diameter is 0.8 mm)";
}

TEST(ReductionsAsFor, TheSameFailures) {
  Props p;
  // two spheres 30 % of a diameter into each other (the pair kernel's monitor)
  SystemSpec pair = empty_system(p);
  pair.add_particle(sphere(p, {0, 0, 0}));
  pair.add_particle(sphere(p, {1.4e-3, 0, 0}));
  // a sphere 30 % of its diameter into a floor (the wall kernel's)
  SystemSpec wall = empty_system(p);
  wall.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, 0));
  wall.add_particle(sphere(p, {0, 0, 0.4e-3}));
  // a head-on impact at 50× the time-step rule (an overshoot, then non-finite or overlapping)
  SystemSpec blow = empty_system(p);
  blow.add_particle(sphere(p, {-1.05e-3, 0, 0}, {1.0, 0, 0}));
  blow.add_particle(sphere(p, {1.05e-3, 0, 0}, {-1.0, 0, 0}));
  SimOptions fast0 = launched(0), fast1 = launched(1);
  fast0.dt = fast1.dt = 50 * time_step_rule(blow);
  fast0.force_dt = fast1.force_dt = true;
  for (const auto& [name, spec, o0, o1] : {std::tuple{"pair", pair, launched(0), launched(1)},
                                           std::tuple{"wall", wall, launched(0), launched(1)},
                                           std::tuple{"blow-up", blow, fast0, fast1}}) {
    const std::string r = failure_of(spec, o0, 100), f = failure_of(spec, o1, 100);
    EXPECT_FALSE(r.empty()) << name;
    EXPECT_EQ(r, f) << name;
  }
  EXPECT_NE(failure_of(pair, launched(1), 1).find("overlap of 30 %"), std::string::npos);
  EXPECT_NE(failure_of(wall, launched(1), 1).find("wall"), std::string::npos);
}
