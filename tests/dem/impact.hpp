#pragma once
// Head-on impacts, sphere–sphere or sphere–wall, recorded step by step: maximum overlap (parabola through
// the three largest samples), contact duration (linear interpolation of the overlap's zero crossings) and
// the normal velocities before and after.
#include "tests/dem/helpers.hpp"

namespace sievelab::test {

struct ImpactResult {
  double delta_max = 0, contact_time = 0, v_in = 0, v_out = 0, dt = 0;
};

// Two equal spheres approaching along x at ±v0/2 (wall = false), or one sphere moving at −v0 along z onto the
// plane z = 0 (wall = true). Gravity is off.
inline ImpactResult run_impact(const Props& p, double v0, bool wall) {
  SystemSpec s = empty_system(p);
  const double gap = 0.02 * p.radius;
  if (wall) {
    s.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, 0));
    s.add_particle(sphere(p, {0, 0, p.radius + gap}, {0, 0, -v0}));
  } else {
    s.add_particle(sphere(p, {-p.radius - 0.5 * gap, 0, 0}, {0.5 * v0, 0, 0}));
    s.add_particle(sphere(p, {p.radius + 0.5 * gap, 0, 0}, {-0.5 * v0, 0, 0}));
  }
  SimOptions o = test_options();
  o.warn = false;
  Simulation sim(s, o);
  auto overlap = [&](const HostSnapshot& h) {
    if (wall) return p.radius - h.x[0][2];
    return 2 * p.radius - (h.x[1][0] - h.x[0][0]);
  };
  auto normal_velocity = [&](const HostSnapshot& h) { return wall ? -h.v[0][2] : h.v[0][0] - h.v[1][0]; };
  ImpactResult r;
  r.v_in = v0;
  r.dt = sim.dt();
  std::vector<double> d;
  std::vector<double> t;
  double prev = overlap(sim.snapshot());
  bool started = false;
  for (int k = 0; k < 2000000; ++k) {
    sim.step();
    const HostSnapshot h = sim.snapshot();
    const double cur = overlap(h);
    if (!started && cur > 0) {
      started = true;
      d.push_back(prev);
      t.push_back(sim.time() - sim.dt());
    }
    if (started) {
      d.push_back(cur);
      t.push_back(sim.time());
      if (cur < 0) {
        r.v_out = -normal_velocity(h);
        break;
      }
    }
    prev = cur;
  }
  // zero crossings
  const double t_start = t[0] + (0 - d[0]) * (t[1] - t[0]) / (d[1] - d[0]);
  const size_t e = d.size() - 1;
  const double t_end = t[e - 1] + (0 - d[e - 1]) * (t[e] - t[e - 1]) / (d[e] - d[e - 1]);
  r.contact_time = t_end - t_start;
  // maximum: parabola through the largest sample and its neighbours
  size_t m = 0;
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i] > d[m]) m = i;
  const double a = d[m - 1], b = d[m], c = d[m + 1];
  const double denom = a - 2 * b + c;
  r.delta_max = denom != 0 ? b - 0.125 * (a - c) * (a - c) / denom : b;
  return r;
}

}  // namespace sievelab::test
