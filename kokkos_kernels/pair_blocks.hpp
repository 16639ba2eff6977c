#pragma once
// Pair forces on host threads without per-thread copies of the force arrays.
//
// The half list holds each pair under its lower row (j > i, neighbor_list.hpp), and the rows are sorted by
// cell, so j − i stays below about two layers of cells (the cell index runs x fastest, then y, then z; pairs
// across a periodic x or y face are within one layer). Cut the rows into blocks of B consecutive rows with
// k·B > max(j − i): a block's rows and their partners then lie in the block itself and the k next ones. With
// k + 1 colors (block b has color b mod (k + 1)), the blocks of one color run in parallel, one color after
// the other; no two threads ever write the same row, so the kernel adds straight into the force arrays
// (PairForceKernelT<Real, true>). k = 1 gives two colors of blocks one span long; a list with few blocks
// (a settled bed of 10 000 spheres has a span of two layers of cells: 5 blocks a color, which two threads
// share 3 : 2) has enough with a larger k (k = 4: 8 a color), at the cost of more launches and of each
// color's rows lying farther apart (SimOptions::pair_block_split says what that cost here).
//
// Against the duplicated ScatterView of OpenMP this saves, every step, the reset and the reduction of one
// copy of the force and torque arrays per thread (O(threads · N) memory traffic, and the copies' memory;
// 23 % of a 2-thread step of scene "settle" at N = 40 000, perf, 2026-12-20), and for given rows and list
// every row's sum is taken in an order that does not depend on the threads (and the cell sort is stable on
// host threads, neighbor_list.hpp, so the rows are the same too). A list with a long pair (a periodic z axis,
// a scene not sorted by cell) gives few blocks, and the caller keeps the ScatterView then (with a static
// schedule, so that runs repeat bit for bit there as well: reduce_max_2 in core/simulation.cpp).
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <vector>

#include "kokkos_kernels/neighbor_list.hpp"

namespace sievelab {

// The largest j − i over the half list (0 when it holds no pair).
inline int max_pair_span(const NeighborList& list, int np) {
  const NeighborList l = list;
  int span = 0;
  Kokkos::parallel_reduce(
      "sievelab::pair_span", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int i, int& m) {
        const int count = l.nnum(i);
        for (int s = 0; s < count; ++s) {
          const int d = l.neigh(l.entry(i, s)) - i;
          if (d > m) m = d;
        }
      },
      Kokkos::Max<int>(span));
  return span > 0 ? span : 0;  // (the reduction's identity when np = 0)
}

// How the rows are cut: `block` rows per block, `blocks` blocks in all (0: the list does not allow it), in
// `colors` colors (block b has color b mod colors).
struct PairBlocks {
  int block = 0;
  int blocks = 0;
  int colors = 2;
  int blocks_of_color(int color) const { return (blocks - color + colors - 1) / colors; }
  // Regions instead (plan_pair_regions; 0: none): `regions` contiguous runs of rows, one a thread, each a
  // head and a tail, run in two launches; bounds(2 t), bounds(2 t + 1), bounds(2 t + 2) bound region t's
  // head and tail.
  int regions = 0;
  Kokkos::View<int*, Kokkos::HostSpace> bounds;
};

// The fewest colors (k + 1, k ≤ max_split; blocks of ⌈(span + 1)/k⌉ rows) for which every color has at
// least `min_per_color` blocks (enough to keep the threads busy); none (blocks = 0) if no k gives that.
// The cut for a given k: blocks of ⌈(span + 1)/k⌉ rows (k·block > span), k + 1 colors.
inline PairBlocks split_pair_blocks(int span, int np, int k) {
  PairBlocks p;
  p.colors = k + 1;
  p.block = (span + k) / k;
  p.blocks = np > 0 ? (np + p.block - 1) / p.block : 0;
  return p;
}

// If no k gives that, the finest cut (k = max_split) where it still gives every color `fallback_per_color`
// blocks (0: no fallback): fewer blocks a thread balance the threads less well, but on the host that costs
// less than the per-thread force copies of the scatter views (SimOptions::pair_block_split).
inline PairBlocks plan_pair_blocks(int span, int np, int min_per_color, int max_split = 8, int fallback_per_color = 0) {
  for (int k = 1; k <= max_split && np > 0; ++k) {
    const PairBlocks p = split_pair_blocks(span, np, k);
    if (p.blocks_of_color(p.colors - 1) >= min_per_color) return p;
  }
  if (fallback_per_color > 0 && np > 0 && max_split >= 1) {
    const PairBlocks p = split_pair_blocks(span, np, max_split);
    if (p.blocks_of_color(p.colors - 1) >= fallback_per_color) return p;
  }
  return PairBlocks{};
}

// How much work a row gives the pair kernel, in units of one list entry: a row's visit costs about a quarter
// of an entry's (its entries are gathered and tested in one loop, pair_forces_chunked.hpp).
constexpr long kPairRowWeight = 1, kPairEntryWeight = 4;

// Two launches instead of colors, for a few threads and a long list (Simulation::use_pair_blocks): thread t
// takes one contiguous region of rows [e(t−1), e(t)), of equal work by the list's entries (the contacts of a
// bed on a floor gather in the lower rows, sorted by cell, z slowest), and runs it in two parts: a head
// [e(t−1), s(t)) in the first launch and a tail [s(t), e(t)) in the second. Pairs reach at most `span` rows
// on (j − i ≤ span), so
//  - a head writes rows below s(t) + span ≤ e(t): inside its region, apart from the other heads;
//  - a tail writes rows in [s(t), e(t) + span), apart from the next tail if s(t + 1) ≥ e(t) + span.
// A tail must therefore hold at least its region's last `span` rows (its edge, whose pairs cross into the
// next region; the last region has none), and each thread's tail is given the same work, that of the
// heaviest edge: both launches then load the threads alike. Against colors of blocks: two launches a step
// instead of k + 1, and each thread's rows one run, as in the kick-drift's static split (so they stay in
// its cache). Returns a plan with regions = 0 where the rows are too few for that (a region must hold its
// edge and the next tail's distance: about 2·span rows and more).
inline PairBlocks plan_pair_regions(const NeighborList& list, int np, int span, int regions) {
  PairBlocks p;
  if (regions < 1 || np <= 0 || span < 0 || static_cast<long>(regions) * 2 * span >= np) return p;
  std::vector<long> below(np + 1, 0);  // below[i]: the work of rows [0, i)
  for (int i = 0; i < np; ++i) below[i + 1] = below[i] + kPairRowWeight + kPairEntryWeight * list.nnum(i);
  const long total = below[np];
  std::vector<int> ends(regions), starts(regions);
  for (int t = 0; t + 1 < regions; ++t)  // the first row with t + 1 regions' worth of work below it
    ends[t] = static_cast<int>(std::lower_bound(below.begin(), below.end(), total * (t + 1) / regions) - below.begin());
  ends[regions - 1] = np;
  long tail = 0;  // the heaviest edge
  for (int t = 0; t + 1 < regions; ++t) {
    if (ends[t] < span) return p;
    tail = std::max(tail, below[ends[t]] - below[ends[t] - span]);
  }
  for (int t = 0; t < regions; ++t) {
    // the tail: the latest start with at least `tail` work in [s, e), and at least the edge
    const long limit = below[ends[t]] - tail;
    int start = static_cast<int>(std::upper_bound(below.begin(), below.begin() + ends[t] + 1, limit) - below.begin()) - 1;
    if (t + 1 < regions) start = std::min(start, ends[t] - span);
    const int lowest = t == 0 ? 0 : ends[t - 1] + span;  // apart from the last tail's writes
    if (start < lowest) return p;
    starts[t] = start;
  }
  p.regions = regions;
  p.colors = 2;
  p.blocks = regions;
  p.block = np / regions;  // (nominal, for reports)
  p.bounds = Kokkos::View<int*, Kokkos::HostSpace>("pair_regions", 2 * regions + 1);
  for (int t = 0; t < regions; ++t) {
    p.bounds(2 * t) = t == 0 ? 0 : ends[t - 1];
    p.bounds(2 * t + 1) = starts[t];
  }
  p.bounds(2 * regions) = np;
  return p;
}

// Runs region t's head (phase 0) or tail (phase 1): rows [bounds(2 t + phase), bounds(2 t + phase + 1)).
template <class Kernel>
struct RegionRows {
  using value_type = double;
  Kernel k;
  const int* bounds;
  int phase;
  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int t, double& m) const {
    k.rows(tag, bounds[2 * t + phase], bounds[2 * t + phase + 1], m);
  }
};

// Runs the rows of the blocks of one color: block 2 b + color for b in [0, blocks_of_color).
template <class Kernel>
struct BlockRowsOfColor {
  using value_type = double;
  Kernel k;
  int block, color, colors, np;
  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int b, double& m) const {
    const int begin = (colors * b + color) * block;
    const int end = begin + block < np ? begin + block : np;
    k.rows(tag, begin, end, m);  // (the row kernel: one row after the other; the chunked one: in chunks)
  }
};

// One launch per color of `kernel` with tag T; returns the largest reduced value.
// A static schedule: each thread gets a contiguous run of blocks, about the rows it has in the kick-drift's
// static split, so the rows it integrates stay in its cache (on this 2-core VM the step is bound by memory
// traffic; scene settle at 40k, OpenMP-2: 53 against 47–51 M particle-steps/s with a dynamic schedule,
// 2026-12-20; the settled 10k bed, whose contacts are everywhere, the same).
template <class T, class Kernel>
double run_pair_blocks(const char* name, const Kernel& kernel, const PairBlocks& p, int np) {
  double r = 0.0;  // (an empty color reduces to the lowest double)
  if (p.regions > 0) {  // a thread a region (static: item t to thread t), heads then tails
    for (int phase = 0; phase < 2; ++phase) {
      double m = 0.0;
      Kokkos::parallel_reduce(name, Kokkos::RangePolicy<ExecSpace, T, Kokkos::Schedule<Kokkos::Static>>(0, p.regions),
                              RegionRows<Kernel>{kernel, p.bounds.data(), phase}, Kokkos::Max<double>(m));
      if (m > r) r = m;
    }
    return r;
  }
  for (int color = 0; color < p.colors; ++color) {
    double m = 0.0;
    Kokkos::parallel_reduce(
        name, Kokkos::RangePolicy<ExecSpace, T, Kokkos::Schedule<Kokkos::Static>>(0, p.blocks_of_color(color)),
        BlockRowsOfColor<Kernel>{kernel, p.block, color, p.colors, np}, Kokkos::Max<double>(m));
    if (m > r) r = m;
  }
  return r;
}

}  // namespace sievelab
