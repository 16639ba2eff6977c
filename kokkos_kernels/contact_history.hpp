#pragma once
// The tangential history of the live contacts only, packed row by row: what a rebuild on the host keeps of
// the old neighbour list, so that the old list can be freed before the new one is allocated. A list holds
// 28 bytes per entry (partner + ξ), ~6 entries per particle in a settled bed (12–16 slots when padded),
// against about 3 contacts per particle with a history. Holding two lists at a rebuild was the peak of the
// memory per particle (issue 2 §4); the packed history is about half of one compressed list.
//
// Only slots with ξ ≠ 0 are kept: a slot with ξ = 0 carries zero to the new list whether it is kept or
// not, so the new list's history is the same, bit for bit, as remap_history's from the old list.
#include "kokkos_kernels/neighbor_list.hpp"

namespace sievelab {

struct PackedHistory {
  View<int*> start;    // row io's contacts are entries start(io) .. start(io + 1) − 1
  View<int*> partner;  // the old row of the partner
  View<double* [3]> xi;
};

// Packs the slots of rows 0 .. np−1 of `list` whose ξ is not zero.
inline PackedHistory pack_history(const NeighborList& list, int np) {
  PackedHistory p;
  p.start = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_start"), np + 1);
  const NeighborList l = list;
  auto start = p.start;
  int total = 0;
  Kokkos::parallel_scan(
      "sievelab::pack_history_count", Kokkos::RangePolicy<ExecSpace>(0, np + 1),
      KOKKOS_LAMBDA(int i, int& offset, bool final) {
        if (final) start(i) = offset;
        if (i < np)
          for (int s = 0; s < l.nnum(i); ++s) offset += history_live(l.hist, l.entry(i, s)) ? 1 : 0;
      },
      total);
  p.partner = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_partner"), total);
  p.xi = View<double* [3]>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_xi"), total);
  auto partner = p.partner;
  auto xi = p.xi;
  Kokkos::parallel_for(
      "sievelab::pack_history_fill", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        int e = start(i);
        for (int s = 0; s < l.nnum(i); ++s) {
          const int from = l.entry(i, s);
          if (!history_live(l.hist, from)) continue;
          partner(e) = l.neigh(from);
          for (int c = 0; c < 3; ++c) xi(e, c) = l.hist(from, c);
          ++e;
        }
      });
  return p;
}

// The packed rows as carry_pair_history reads them (neighbor_list.hpp).
struct PackedRows {
  View<int*> start, partner_of;
  View<double* [3]> xis;
  KOKKOS_INLINE_FUNCTION int begin(int r) const { return start(r); }
  KOKKOS_INLINE_FUNCTION int end(int r) const { return start(r + 1); }
  KOKKOS_INLINE_FUNCTION int partner(int, int e) const { return partner_of(e); }
  KOKKOS_INLINE_FUNCTION double xi(int, int e, int c) const { return xis(e, c); }
};

// remap_history from packed rows: a pair found under either partner keeps its ξ, a new pair starts at zero.
inline void remap_history(const PackedHistory& old, const View<const SortIndex*>& perm, const NeighborList& list,
                          int np) {
  remap_history(PackedRows{old.start, old.partner, old.xi}, perm, list, np);
}

}  // namespace sievelab
