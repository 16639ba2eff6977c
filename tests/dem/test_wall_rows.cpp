// The rows the wall kernel visits (find_wall_rows, kokkos_kernels/walls.hpp): only those that may touch a
// wall before their next neighbour rebuild.
//  - Conservative: in a scene with every kind of wall (a vibrated floor, an inclined deck vibrated along two
//    directions, the inside of a cylinder, a small plate), spheres thrown about and falling, every sphere in
//    contact with a wall (the overlap computed by contact_counts, not by the kernel) is among the rows
//    visited, checked every few steps through rebuilds; and the rows visited are far fewer than all.
//  - Exact: the run equals the kernel over every row (SimOptions::walls_visit_every_row) bit for bit on
//    Serial (a row left out could only differ if it touched a wall), within round-off elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/scenes/settle.hpp"
#include "core/screen/deck_geometry.hpp"
#include "tests/common/backend.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {

// 1500 spheres of radii 0.5–1 mm inside a cylinder of radius 19 mm, thrown at up to 0.6 m/s, over a floor
// vibrated at 1 mm, 30 Hz, with a deck inclined at 15° (3.5 mm apertures, 3 mm bars, 2 mm thick) at mid
// height vibrated along its length and its normal, and a horizontal plate of 10 × 10 mm below it.
SystemSpec walled_scene() {
  SystemSpec s;
  s.set_box({-0.025, -0.025, -0.005}, {0.025, 0.025, 0.085}, {false, false, false});
  const int m = s.materials.add({"glass", 2500, 1e7, 0.3});
  s.materials.set_default({DampingLaw::Tsuji, 0.3, 0.3, 0.02});
  s.gravity = {0, 0, -9.81};
  Wall floor = plane_wall({0, 0, 0}, {0, 0, 1}, m);
  set_vibration(floor, 1e-3, 30, {0, 0, 1}, 0.0);
  s.add_wall(floor);
  const double origin[3] = {-0.02, -0.02, 0.035};
  const double tilt = 15.0 * kPi / 180.0;
  Wall deck = deck_wall(make_deck_geometry(origin, tilt, 0.04, 2e-3, 3.5e-3, 3.5e-3, 3e-3), m);
  set_vibration(deck, 0.8e-3, 25, {0, std::cos(tilt), -std::sin(tilt)}, 0.0);
  set_second_vibration(deck, 0.8e-3, {0, std::sin(tilt), std::cos(tilt)}, 1.0);
  s.add_wall(deck);
  s.add_wall(cylinder_inside_wall({0, 0, 0}, {0, 0, 1}, 0.019, m));
  s.add_wall(rectangle_wall({0, 0, 0.012}, {1, 0, 0}, 5e-3, {0, 1, 0}, 5e-3, m));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), rad(5e-4, 1e-3), zpos(0.002, 0.075);
  std::vector<ParticleSpec> placed;
  while (placed.size() < 1500) {
    ParticleSpec q;
    q.radius = rad(rng);
    q.x = {0.017 * u(rng), 0.017 * u(rng), zpos(rng)};
    if (std::hypot(q.x[0], q.x[1]) > 0.018 - q.radius) continue;
    bool free = true;
    for (const Wall& w : s.walls) {
      Vec3 n;
      free = free && w.max_overlap({q.x[0], q.x[1], q.x[2]}, q.radius, 0.0, n) <= 0.0;
    }
    for (const ParticleSpec& o : placed)
      free = free && std::hypot(q.x[0] - o.x[0], q.x[1] - o.x[1], q.x[2] - o.x[2]) > q.radius + o.radius;
    if (!free) continue;
    q.v = {0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng)};
    placed.push_back(q);
  }
  for (const ParticleSpec& q : placed) s.add_particle(q);
  return s;
}

SimOptions options(bool every_row) {
  SimOptions o = test_options();
  o.walls_visit_every_row = every_row;
  return o;
}

}  // namespace

TEST(WallRows, EverySphereTouchingAWallIsVisited) {
  Simulation sim(walled_scene(), options(false));
  long touching = 0, checks = 0, fewest = sim.size();
  for (int k = 0; k < 400; ++k) {
    sim.step(k % 2 == 0 ? 7 : 8);  // 3000 steps, 45 ms
    std::vector<int> pc, wc;
    sim.contact_counts(pc, wc);  // by tag
    const std::vector<int> tags = sim.permutation_tags();  // of each row
    const std::vector<int> rows = sim.wall_row_indices();
    ASSERT_EQ(static_cast<int>(rows.size()), sim.wall_rows());
    std::vector<char> visited(sim.size(), 0);
    for (int r : rows) visited[tags.at(r)] = 1;
    for (int t = 0; t < sim.size(); ++t) {
      if (wc[t] == 0) continue;
      ++touching;
      EXPECT_TRUE(visited[t]) << "sphere " << t << " touches a wall at step " << sim.steps() << " but is not visited";
    }
    fewest = std::min<long>(fewest, sim.wall_rows());
    ++checks;
  }
  std::printf("[ walls ] %ld checks, %ld sphere-wall contacts seen, %ld rebuilds; fewest rows visited %ld of %d\n",
              checks, touching, sim.rebuilds(), fewest, sim.size());
  EXPECT_GT(touching, 1000);  // contacts all along (2925 when written): the check is not empty
  EXPECT_GT(sim.rebuilds(), 20);
  EXPECT_LT(fewest, sim.size() / 2);  // and rows are left out: the list is not every row
}

TEST(WallRows, EqualTheKernelOverEveryRow) {
  const SystemSpec s = walled_scene();
  Simulation some(s, options(false)), every(s, options(true));
  some.step(2000);
  every.step(2000);
  EXPECT_EQ(every.wall_rows(), every.size());
  EXPECT_LT(some.wall_rows(), some.size());
  const HostSnapshot a = some.snapshot(), b = every.snapshot();
  ASSERT_EQ(a.size(), b.size());
  bool same = true;
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      same = same && a.x[i][c] == b.x[i][c] && a.v[i][c] == b.v[i][c] && a.w[i][c] == b.w[i][c];
      worst = std::max(worst, std::fabs(a.x[i][c] - b.x[i][c]));
    }
  std::printf("[ walls ] 2000 steps: worst position difference %.3e m\n", worst);
  if (is_serial()) {
    EXPECT_TRUE(same) << "worst position difference " << worst << " m";
  } else {
    // unordered pair sums (OpenMP cell sort, GPU atomics) part the two runs by round-off that the contacts
    // amplify; a contact missed by the row list would move a sphere by its overlap (micrometres)
    EXPECT_LT(worst, 1e-8);
  }
}

// Scene "settle" on its loose lattice: the bottom layer starts 0.25 mm above the floor, farther than the
// margin (skin/2 = 0.1 mm), so no row is visited; once it has fallen (3000 steps, 20 ms: 2 mm of free fall)
// exactly that layer is, the next one resting on it 2 mm higher.
TEST(WallRows, OnlyTheBottomLayerOfTheSettleLattice) {
  SettleParams sp;
  sp.n = 4000;
  Simulation sim(settle_scene(sp), options(false));
  sim.step(1);
  EXPECT_EQ(sim.wall_rows(), 0);
  sim.step(2999);
  const int per_row = static_cast<int>(std::floor(sp.side / sp.spacing + 1e-9));
  EXPECT_EQ(sim.wall_rows(), per_row * per_row);
}
