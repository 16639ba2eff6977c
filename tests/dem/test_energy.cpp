// Energy conservation with damping and friction off: 1000 spheres in a box periodic on all axes, kinetic plus
// Hertz elastic energy ((2/5) K δ^2.5 per contact) must drift by less than 1e-4 relative over 1e5 steps
// (issue 2). Velocity Verlet is symplectic; its energy error stays bounded, it does not grow.
#include <gtest/gtest.h>

#include <random>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

TEST(Energy, ElasticGasConservesEnergyOver1e5Steps) {
  Props p;
  const int n = 1000;
  const double side = 0.024;  // solid fraction 0.30
  SystemSpec s;
  s.set_box({0, 0, 0}, {side, side, side}, {true, true, true});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({DampingLaw::Tsuji, 0.0, 0.0, 0.0});
  s.gravity = {0, 0, 0};
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> pos(0, side), vel(-0.1, 0.1);
  std::vector<std::array<double, 3>> placed;
  while (static_cast<int>(placed.size()) < n) {
    const std::array<double, 3> c{pos(rng), pos(rng), pos(rng)};
    bool ok = true;
    for (const auto& q : placed) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        double d = c[a] - q[a];
        d -= side * std::round(d / side);
        d2 += d * d;
      }
      if (d2 < 4 * p.radius * p.radius) {
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    placed.push_back(c);
    s.add_particle(sphere(p, c, {vel(rng), vel(rng), vel(rng)}));
  }
  Simulation sim(s, test_options());
  const double e0 = sim.kinetic_energy() + sim.elastic_energy();
  double worst = 0;
  for (int block = 0; block < 100; ++block) {
    sim.step(1000);
    const double e = sim.kinetic_energy() + sim.elastic_energy();
    worst = std::max(worst, std::fabs(e - e0) / e0);
  }
  EXPECT_EQ(sim.steps(), 100000);
  EXPECT_GT(sim.rebuilds(), 10);  // the particles really moved and collided
  EXPECT_LT(worst, 1e-4);
  std::printf("[ energy ] worst relative drift over 1e5 steps: %.3e (%ld rebuilds)\n", worst, sim.rebuilds());
}
