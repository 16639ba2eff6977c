// 2000 monodisperse spheres (settle scene materials, μs = 0.3, μr = 0.01) poured from a loose lattice into a
// 10 d × 10 d box periodic in x and y and settled. Bulk packing fraction (exact sphere–slab volumes between
// 2 d above the floor and 2 d below the top) must be 0.57–0.64 (issue 2; poured frictional beds are
// 0.58–0.62, ORACLES.md); the mean coordination number of the same region is reported and must lie in the
// range of frictional random packings, 4–7.
#include <gtest/gtest.h>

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
