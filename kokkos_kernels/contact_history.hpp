#pragma once
// The tangential history of the live contacts only, packed row by row (compressed rows): what a rebuild on
// the host keeps of the old neighbour list, so that the old padded list can be freed before the new one is
// allocated. A padded list holds `capacity` slots of 28 bytes per particle (partner + ξ), the widest row's
// count; in a settled bed that is 12–16 half-list slots against about 3 contacts per particle. Holding two
// padded lists at a rebuild was the peak of the memory per particle (issue 2 §4); the packed history is
// about a sixth of one list.
//
// Only slots with ξ ≠ 0 are kept: a slot with ξ = 0 carries zero to the new list whether it is kept or
// not, so the new list's history is the same, bit for bit, as remap_history's from the padded list.
#include "kokkos_kernels/neighbor_list.hpp"

namespace sievelab {

struct PackedHistory {
  View<int*> start;    // row io's contacts are entries start(io) .. start(io + 1) − 1
  View<int*> partner;  // the old row of the partner
  View<double* [3]> xi;
};

KOKKOS_INLINE_FUNCTION bool history_live(const HistoryView& h, int i, int s) {
  return h(i, s, 0) != 0.0 || h(i, s, 1) != 0.0 || h(i, s, 2) != 0.0;
}

// Packs the slots of rows 0 .. np−1 of `list` whose ξ is not zero.
inline PackedHistory pack_history(const NeighborList& list, int np) {
  PackedHistory p;
  p.start = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_start"), np + 1);
  auto neigh = list.neigh;
  auto nnum = list.nnum;
  auto hist = list.hist;
  auto start = p.start;
  int total = 0;
  Kokkos::parallel_scan(
      "sievelab::pack_history_count", Kokkos::RangePolicy<ExecSpace>(0, np + 1),
      KOKKOS_LAMBDA(int i, int& offset, bool final) {
        if (final) start(i) = offset;
        if (i < np)
          for (int s = 0; s < nnum(i); ++s) offset += history_live(hist, i, s) ? 1 : 0;
      },
      total);
  p.partner = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_partner"), total);
  p.xi = View<double* [3]>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "packed_hist_xi"), total);
  auto partner = p.partner;
  auto xi = p.xi;
  Kokkos::parallel_for(
      "sievelab::pack_history_fill", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        int e = start(i);
        for (int s = 0; s < nnum(i); ++s) {
          if (!history_live(hist, i, s)) continue;
          partner(e) = neigh(i, s);
          for (int c = 0; c < 3; ++c) xi(e, c) = hist(i, s, c);
          ++e;
        }
      });
  return p;
}

// remap_history from packed rows: a pair found under either partner keeps its ξ (ξ_ji = −ξ_ij), a new pair
// starts at zero.
inline void remap_history(const PackedHistory& old, const View<const SortIndex*>& perm, NeighborList& list, int np) {
  auto start = old.start;
  auto partner = old.partner;
  auto oxi = old.xi;
  auto nn = list.neigh;
  auto nnum = list.nnum;
  auto nh = list.hist;
  Kokkos::parallel_for(
      "sievelab::remap_packed_history", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        const int io = static_cast<int>(perm(i));
        for (int s = 0; s < nnum(i); ++s) {
          const int jo = static_cast<int>(perm(nn(i, s)));
          double h[3] = {0, 0, 0};
          bool found = false;
          for (int e = start(io); e < start(io + 1) && !found; ++e)
            if (partner(e) == jo) {
              for (int c = 0; c < 3; ++c) h[c] = oxi(e, c);
              found = true;
            }
          for (int e = start(jo); e < start(jo + 1) && !found; ++e)
            if (partner(e) == io) {
              for (int c = 0; c < 3; ++c) h[c] = -oxi(e, c);
              found = true;
            }
          for (int c = 0; c < 3; ++c) nh(i, s, c) = h[c];
        }
      });
}

}  // namespace sievelab
