// 2000 monodisperse spheres (settle scene materials, μs = 0.3, μr = 0.01) poured from a loose lattice into a
// 10 d × 10 d box periodic in x and y and settled. Bulk packing fraction (exact sphere–slab volumes between
// 2 d above the floor and 2 d below the top) must be 0.57–0.64 (issue 2; poured frictional beds are
// 0.58–0.62, ORACLES.md); the mean coordination number of the same region is reported and must lie in the
// range of frictional random packings, 4–7.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis.hpp"
#include "core/scenes/settle.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;

TEST(SettledBed, PackingFractionAndCoordination) {
  SettleParams sp;
  sp.n = 2000;
  sp.side = 0.020;
  const SystemSpec spec = settle_scene(sp);
  Simulation sim(spec, test::test_options());
  sim.step(static_cast<long>(0.5 / sim.dt()));
  const HostSnapshot h = sim.snapshot();
  const double ke_per_particle = sim.kinetic_energy() / sim.size();
  const double m = h.mass[0];
  // settled: mean kinetic energy below that of a fall through 1 µm
  EXPECT_LT(ke_per_particle, m * 9.81 * 1e-6);
  std::vector<int> contacts, wall_contacts;
  sim.contact_counts(contacts, wall_contacts);
  const double d = sp.diameter, top = bed_top(h);
  const double phi = slab_solid_fraction(h, sp.side * sp.side, 2 * d, top - 2 * d);
  const double z = mean_coordination(h, contacts, 2 * d, top - 2 * d);
  std::printf("[ settled bed ] packing fraction %.4f, mean coordination %.3f, bed height %.2f mm\n", phi, z,
              top * 1e3);
  RecordProperty("packing_fraction", std::to_string(phi));
  RecordProperty("coordination_number", std::to_string(z));
  EXPECT_GT(phi, 0.57);
  EXPECT_LT(phi, 0.64);
  EXPECT_GT(z, 4.0);
  EXPECT_LT(z, 7.0);
}

// The touching lattice of the dense benchmark (bench_settle N STEPS dense): every neighbour starts at zero
// overlap, so the first contacts begin with δ of round-off size (1e-20 m). The bed stays finite and at
// rest in FP64 and in mixed precision (where such overlaps once overflowed the FP32 friction law).
TEST(SettledBed, TouchingLatticeStartsCleanly) {
  SettleParams sp;
  sp.n = 512;
  sp.spacing = sp.diameter;
  sp.jitter = 0;
  sp.side = 8 * sp.spacing;
  Simulation sim(settle_scene(sp), test::test_options());
  const double z0 = bed_top(sim.snapshot());
  sim.step(400);
  const HostSnapshot h = sim.snapshot();
  // 400 steps of free fall at most: 0.5 g t² is the largest drop a sphere can have
  const double t = 400 * sim.dt(), drop = 0.5 * 9.81 * t * t;
  for (std::size_t i = 0; i < h.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(h.x[i][k]) && std::isfinite(h.v[i][k])) << i;
  EXPECT_LE(bed_top(h), z0 + 1e-9);
  EXPECT_GE(bed_top(h), z0 - 1.5 * drop);
  EXPECT_LT(sim.kinetic_energy() / h.size(), h.mass[0] * 9.81 * drop);
}
