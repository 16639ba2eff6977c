// The half Verlet list equals a brute-force search over all pairs (minimum image on periodic axes) for a
// random polydisperse system, right after construction and after the particles moved and the list was
// rebuilt. Size ratios 1:4 (screen feeds) and 1:20 (percolation bed).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "kokkos_kernels/contact_history.hpp"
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

// The packed history a host rebuild keeps (kokkos_kernels/contact_history.hpp) carries the same ξ as the padded
// list it came from: a random list (half of the slots live, some with ξ exactly zero), a random permutation of
// the rows, and a new list that holds the old pairs in either order plus new ones; both remaps must agree bit for
// bit, slot by slot (a pair found under its partner's row comes back negated, a new pair as zero).
TEST(NeighborList, PackedHistoryRemapsAsThePaddedList) {
  const int n = 400, cap = 10;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  NeighborList old;
  old.capacity = cap;
  old.fit(n);
  auto on = Kokkos::create_mirror_view(old.neigh);
  auto onum = Kokkos::create_mirror_view(old.nnum);
  auto oh = Kokkos::create_mirror_view(old.hist);
  std::vector<std::set<int>> partners(n);
  for (int i = 0; i < n; ++i) {
    int c = 0;
    for (int t = 0; t < cap; ++t) {
      const int j = i + 1 + static_cast<int>(rng() % 40);
      if (j >= n || partners[i].count(j)) continue;
      partners[i].insert(j);
      on(i, c) = j;
      const int kind = static_cast<int>(rng() % 3);  // live, exactly zero, live
      for (int d = 0; d < 3; ++d) oh(i, c, d) = kind == 1 ? 0.0 : U(rng);
      ++c;
    }
    onum(i) = c;
  }
  Kokkos::deep_copy(old.neigh, on);
  Kokkos::deep_copy(old.nnum, onum);
  Kokkos::deep_copy(old.hist, oh);

  std::vector<int> perm_h(n);  // new row -> old row
  for (int k = 0; k < n; ++k) perm_h[k] = k;
  std::shuffle(perm_h.begin(), perm_h.end(), rng);
  std::vector<int> new_of_old(n);
  for (int k = 0; k < n; ++k) new_of_old[perm_h[k]] = k;
  View<SortIndex*> perm("perm", n);
  auto hp = Kokkos::create_mirror_view(perm);
  for (int k = 0; k < n; ++k) hp(k) = static_cast<SortIndex>(perm_h[k]);
  Kokkos::deep_copy(perm, hp);

  // The new list: every old pair (in the new rows, under either partner) and some new pairs.
  NeighborList fresh;
  fresh.capacity = 2 * cap + 4;
  fresh.fit(n);
  auto nn = Kokkos::create_mirror_view(fresh.neigh);
  auto nnum = Kokkos::create_mirror_view(fresh.nnum);
  for (int k = 0; k < n; ++k) nnum(k) = 0;
  for (int io = 0; io < n; ++io)
    for (int jo : partners[io]) {
      int a = new_of_old[io], b = new_of_old[jo];
      if (rng() % 2) std::swap(a, b);
      nn(a, nnum(a)++) = b;
    }
  for (int k = 0; k < n; ++k)
    if (nnum(k) < fresh.capacity) nn(k, nnum(k)++) = (k + 1 + static_cast<int>(rng() % (n - 1))) % n;  // mostly new
  Kokkos::deep_copy(fresh.neigh, nn);
  Kokkos::deep_copy(fresh.nnum, nnum);

  View<const SortIndex*> perm_c = perm;
  remap_history(old, perm_c, fresh, n);
  const auto padded = Kokkos::create_mirror(fresh.hist);  // a copy (a mirror view would be the same array here)
  Kokkos::deep_copy(padded, fresh.hist);
  const PackedHistory packed = pack_history(old, n);
  Kokkos::deep_copy(fresh.hist, -7.0);  // every slot must be written again
  remap_history(packed, perm_c, fresh, n);
  const auto from_packed = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fresh.hist);

  long live = 0, checked = 0, negated = 0;
  for (int k = 0; k < n; ++k)
    for (int s = 0; s < nnum(k); ++s)
      for (int d = 0; d < 3; ++d) {
        const double a = padded(k, s, d);
        ASSERT_EQ(from_packed(k, s, d), padded(k, s, d)) << "row " << k << " slot " << s;
        ++checked;
        live += a != 0.0;
        const int io = perm_h[k], jo = perm_h[nn(k, s)];
        negated += d == 0 && a != 0.0 && io > jo;  // found under the partner's row
      }
  EXPECT_GT(live, 1000);    // the comparison is not of zeros only
  EXPECT_GT(negated, 100);  // and covers pairs stored under the partner
  EXPECT_GT(checked, 3 * n * cap / 2);
}
