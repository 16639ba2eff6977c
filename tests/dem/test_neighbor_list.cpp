// The half Verlet list equals a brute-force search over all pairs (minimum image on periodic axes) for a
// random polydisperse system, right after construction and after the particles moved and the list was
// rebuilt. Size ratios 1:4 (screen feeds) and 1:20 (percolation bed).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "kokkos_kernels/contact_history.hpp"
#include "tests/common/backend.hpp"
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
  const HostListRows list = host_rows(sim.neighbors(), sim.size());
  PairSet out;
  for (int i = 0; i < sim.size(); ++i)
    for (int e = list.start[i]; e < list.start[i + 1]; ++e) {
      const int a = tags[i], b = tags[list.partner[e]];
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
  SystemSpec moved = s;  // every particle moved by a random displacement (more than skin/2 for most)
  std::uniform_real_distribution<double> jump(-2e-3, 2e-3);
  for (auto& q : moved.particles)
    for (int a = 0; a < 3; ++a) q.x[a] += jump(rng);
  // both layouts of the list (neighbor_list.hpp): the same pairs, each row's partners in the same order (Serial)
  std::vector<int> partners[2];
  for (const int compressed : {0, 1}) {
    SimOptions o = test_options();
    o.max_overlap_ratio = 1e9;  // random placement overlaps; only the list is under test
    o.dt = 1e-7;
    o.compressed_list = compressed;
    Simulation sim(s, o);
    EXPECT_EQ(sim.neighbors().compressed, compressed == 1);
    PairSet ref = brute_force(sim.snapshot(), sim.box(), sim.skin());
    EXPECT_GT(ref.size(), static_cast<size_t>(n / 10));  // a meaningful number of pairs
    EXPECT_EQ(from_list(sim), ref);
    sim.step(1);
    Simulation sim2(moved, o);
    EXPECT_EQ(from_list(sim2), brute_force(sim2.snapshot(), sim2.box(), sim2.skin()));
    partners[compressed] = host_rows(sim2.neighbors(), sim2.size()).partner;
  }
  // (on Serial: elsewhere the cell sort fills a cell in the threads' order, so the two runs' rows differ)
  if (is_serial()) {
    EXPECT_EQ(partners[0], partners[1]);
  }
}
}  // namespace

TEST(NeighborList, EqualsBruteForcePolydisperse1to4Periodic) { check(4, 1500, {true, true, false}); }
TEST(NeighborList, EqualsBruteForcePolydisperse1to20Periodic) { check(20, 1500, {true, true, true}); }
TEST(NeighborList, EqualsBruteForceOpenBox) { check(4, 800, {false, false, false}); }

// The packed history a host rebuild keeps (kokkos_kernels/contact_history.hpp) carries the same ξ as the list
// it came from, in either layout: a random list (half of the slots live, some with ξ exactly zero), a random
// permutation of the rows, and a new list that holds the old pairs in either order plus new ones; both remaps
// must agree bit for bit, entry by entry (a pair found under its partner's row comes back negated, a new pair
// as zero).
TEST(NeighborList, PackedHistoryRemapsAsTheList) {
  for (const bool compressed : {false, true}) {
    const int n = 400, cap = 10;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    HostListRows oh;
    oh.start.push_back(0);
    std::vector<std::set<int>> partners(n);
    for (int i = 0; i < n; ++i) {
      for (int t = 0; t < cap; ++t) {
        const int j = i + 1 + static_cast<int>(rng() % 40);
        if (j >= n || partners[i].count(j)) continue;
        partners[i].insert(j);
        oh.partner.push_back(j);
        const int kind = static_cast<int>(rng() % 3);  // live, exactly zero, live
        std::array<double, 3> xi{};
        for (int d = 0; d < 3; ++d) xi[d] = kind == 1 ? 0.0 : U(rng);
        oh.xi.push_back(xi);
      }
      oh.start.push_back(static_cast<int>(oh.partner.size()));
    }
    NeighborList like;
    like.compressed = compressed;
    like.capacity = cap;
    const NeighborList old = device_list(oh, like);
    ASSERT_EQ(old.compressed, compressed);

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
    const int wide = 2 * cap + 4;
    std::vector<std::vector<int>> rows(n);
    for (int io = 0; io < n; ++io)
      for (int jo : partners[io]) {
        int a = new_of_old[io], b = new_of_old[jo];
        if (rng() % 2) std::swap(a, b);
        rows[a].push_back(b);
      }
    for (int k = 0; k < n; ++k)
      if (static_cast<int>(rows[k].size()) < wide) rows[k].push_back((k + 1 + static_cast<int>(rng() % (n - 1))) % n);
    HostListRows nh;
    nh.start.push_back(0);
    for (int k = 0; k < n; ++k) {
      for (const int j : rows[k]) nh.partner.push_back(j);
      nh.start.push_back(static_cast<int>(nh.partner.size()));
    }
    nh.xi.assign(nh.partner.size(), {0.0, 0.0, 0.0});
    like.capacity = wide;
    const NeighborList fresh = device_list(nh, like);

    View<const SortIndex*> perm_c = perm;
    remap_history(old, perm_c, fresh, n);
    const HostListRows from_list = host_rows(fresh, n);
    const PackedHistory packed = pack_history(old, n);
    Kokkos::deep_copy(fresh.hist, -7.0);  // every entry must be written again
    remap_history(packed, perm_c, fresh, n);
    const HostListRows from_packed = host_rows(fresh, n);

    ASSERT_EQ(from_list.partner, nh.partner);
    long live = 0, checked = 0, negated = 0;
    for (int k = 0; k < n; ++k)
      for (int e = nh.start[k]; e < nh.start[k + 1]; ++e)
        for (int d = 0; d < 3; ++d) {
          const double a = from_list.xi[e][d];
          ASSERT_EQ(from_packed.xi[e][d], a) << "row " << k << " entry " << e;
          ++checked;
          live += a != 0.0;
          const int io = perm_h[k], jo = perm_h[nh.partner[e]];
          negated += d == 0 && a != 0.0 && io > jo;  // found under the partner's row
        }
    EXPECT_GT(live, 1000);    // the comparison is not of zeros only
    EXPECT_GT(negated, 100);  // and covers pairs stored under the partner
    EXPECT_GT(checked, 3 * n * cap / 2);
  }
}

// The cell sort keeps each cell's rows in index order on host backends with any number of threads (CellBins,
// kokkos_kernels/neighbor_list.hpp), as Serial does by construction: the permutation is then the one of a stable
// sort by cell key, so runs repeat bit for bit (tests/superellipse/test_packing.cpp relies on it on OpenMP).
// 20 000 random points in few, crowded cells, so that threads race for the same cells.
TEST(NeighborList, CellSortIsStableOnHostBackends) {
  if (!kHostMemory) GTEST_SKIP() << "on a GPU the force sums use atomics: the sort's order is not kept there";
  const int n = 20000;
  Box box;
  for (int a = 0; a < 3; ++a) box.lo[a] = 0.0, box.hi[a] = 1.0;
  VecView x("x", n);
  IntView scene("scene", n);  // zero: one scene
  auto hx = Kokkos::create_mirror_view(x);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) hx(i, a) = U(rng);
  Kokkos::deep_copy(x, hx);
  const CellGrid grid = make_cell_grid(box, x, n, 0.2);  // about 125 cells, 160 rows each
  const CellSort sorted = sort_by_cell(grid, x, scene, n);
  auto perm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sorted.perm);
  auto key = [&](int i) { return grid.index(grid.coord(0, hx(i, 0)), grid.coord(1, hx(i, 1)), grid.coord(2, hx(i, 2))); };
  std::vector<int> expected(n);
  for (int i = 0; i < n; ++i) expected[i] = i;
  std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return key(a) < key(b); });
  long differ = 0;
  for (int k = 0; k < n; ++k) differ += static_cast<int>(perm(k)) != expected[k];
  EXPECT_EQ(differ, 0);
  EXPECT_GT(grid.total(), 50);
}
