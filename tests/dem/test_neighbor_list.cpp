// The half Verlet list equals a brute-force search over all pairs (minimum image on periodic axes) for a
// random polydisperse system, right after construction and after the particles moved and the list was
// rebuilt. Size ratios 1:4 (screen feeds) and 1:20 (percolation bed).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
using PairSet = std::set<std::pair<int, int>>;

PairSet brute_force(const HostSnapshot& h, const Box& box, double skin) {
  PairSet out;
  const int n = static_cast<int>(h.x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        double d = h.x[i][a] - h.x[j][a];
        if (box.periodic[a]) d -= box.length(a) * std::round(d / box.length(a));
        d2 += d * d;
      }
      const double cut = h.radius[i] + h.radius[j] + skin;
      if (d2 < cut * cut) out.insert({i, j});
    }
  return out;
}

PairSet from_list(const Simulation& sim) {
  const auto tags = sim.permutation_tags();
  auto neigh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.neighbors().neigh);
  auto nnum = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.neighbors().nnum);
  PairSet out;
  for (int i = 0; i < sim.size(); ++i)
    for (int s = 0; s < nnum(i); ++s) {
      const int a = tags[i], b = tags[neigh(i, s)];
      out.insert({std::min(a, b), std::max(a, b)});
    }
  return out;
}

void check(double ratio, int n, std::array<bool, 3> periodic) {
  Props p;
  const double rmax = 1e-3, rmin = rmax / ratio, side = 0.03;
  SystemSpec s;
  s.set_box({0, 0, 0}, {side, side, side}, periodic);
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({DampingLaw::Tsuji, 0.3, 0.3, 0.0});
  s.gravity = {0, 0, -9.81};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(0, side), rad(rmin, rmax), vel(-0.5, 0.5);
  for (int i = 0; i < n; ++i) {
    ParticleSpec q;
    q.radius = i < 2 ? (i == 0 ? rmin : rmax) : rad(rng);  // both extremes present
    q.x = {pos(rng), pos(rng), pos(rng)};
    q.v = {vel(rng), vel(rng), vel(rng)};
    s.add_particle(q);
  }
  SimOptions o = test_options();
  o.max_overlap_ratio = 1e9;  // random placement overlaps; only the list is under test
  o.dt = 1e-7;
  Simulation sim(s, o);
  PairSet ref = brute_force(sim.snapshot(), sim.box(), sim.skin());
  EXPECT_GT(ref.size(), static_cast<size_t>(n / 10));  // a meaningful number of pairs
  EXPECT_EQ(from_list(sim), ref);
  // move every particle by a random displacement (more than skin/2 for most), rebuild, compare again
  sim.step(1);
  SystemSpec moved = s;
  std::uniform_real_distribution<double> jump(-2e-3, 2e-3);
  for (auto& q : moved.particles)
    for (int a = 0; a < 3; ++a) q.x[a] += jump(rng);
  Simulation sim2(moved, o);
  EXPECT_EQ(from_list(sim2), brute_force(sim2.snapshot(), sim2.box(), sim2.skin()));
}
}  // namespace

TEST(NeighborList, EqualsBruteForcePolydisperse1to4Periodic) { check(4, 1500, {true, true, false}); }
TEST(NeighborList, EqualsBruteForcePolydisperse1to20Periodic) { check(20, 1500, {true, true, true}); }
TEST(NeighborList, EqualsBruteForceOpenBox) { check(4, 800, {false, false, false}); }
