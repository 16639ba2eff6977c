// A neighbour rebuild of some scenes of a batched world that touches only their rows (docs/batching.md).
// After a full rebuild with one cell grid per scene, each scene's rows are contiguous (the sort is by
// scene, then cell). Rebuilding scenes R then sorts, permutes and lists only R's rows, each scene within
// its own row range, so the other scenes' rows, lists and histories are not touched at all, and a step
// of a large batch no longer pays for the whole world whenever one scene moved. The result is the full
// rebuild's (the same lattice cells, the same stable order on Serial): tests/dem/test_batched_scenes.cpp.
#include <algorithm>
#include <string>

#include "core/simulation.hpp"

namespace sievelab {

namespace {

// Row to(k) of every sorted field of `out` gets row from(k) of `in` (one kernel for all the fields: a
// partial rebuild is frequent in a large batch, and on a GPU its cost is mostly launches).
struct CopySortedRows {
  ParticleState out, in;
  IntView to, from;  // empty: k
  KOKKOS_INLINE_FUNCTION void operator()(int k) const {
    const int i = to.extent(0) > 0 ? to(k) : k, j = from.extent(0) > 0 ? from(k) : k;
    for_each_sorted_field(out, in, [&](const auto& a, const auto& b) { copy_row(a, b, i, j); });
  }
};

// Gathers rows old_row(k) into scratch, then writes them back at rows(k): the rows of the rebuilt scenes
// in their new order (scratch's views are (re)allocated when they have too few rows or another shape).
void permute_sub(ParticleState& s, ParticleState& scratch, const IntView& rows, const IntView& old_row, int n) {
  for_each_sorted_field(scratch, s, [&](auto& buf, const auto& like) { fit_rows(buf, like, n, true); });
  Kokkos::parallel_for("sievelab::permute_sub_gather", Kokkos::RangePolicy<ExecSpace>(0, n),
                       CopySortedRows{scratch, s, IntView(), old_row});
  Kokkos::parallel_for("sievelab::permute_sub_scatter", Kokkos::RangePolicy<ExecSpace>(0, n),
                       CopySortedRows{s, scratch, rows, IntView()});
}

IntView to_device(const std::vector<int>& h, const char* label) {
  IntView d(std::string(label), h.size());
  auto m = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < h.size(); ++k) m(k) = h[k];
  Kokkos::deep_copy(d, m);
  return d;
}

// The first row of each scene: cell_start at each scene's first cell.
IntView first_rows(const View<const SortIndex*>& cell_start, int nscenes, int per_scene) {
  IntView first("scene_first_row", nscenes);
  Kokkos::parallel_for(
      "sievelab::scene_first_row", Kokkos::RangePolicy<ExecSpace>(0, nscenes),
      KOKKOS_LAMBDA(int s) { first(s) = static_cast<int>(cell_start(s * per_scene)); });
  return first;
}

// rows(k), local(k) of the rebuilt scenes' entries (range r: rows row0(r).., entries sub0(r)..); their
// periodic coordinates wrapped and taken as the new build positions.
void fill_sub_rows(const IntView& row0, const IntView& sub0, int nr, int n, const Box& box, const VecView& x,
                   const VecView& xb, const IntView& rows, const IntView& local) {
  Kokkos::parallel_for(
      "sievelab::sub_rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        int lo = 0, hi = nr - 1;  // the last range whose first entry is <= k
        while (lo < hi) {
          const int mid = (lo + hi + 1) / 2;
          if (sub0(mid) <= k) lo = mid;
          else hi = mid - 1;
        }
        const int i = row0(lo) + (k - sub0(lo));
        rows(k) = i;
        local(k) = lo;
        for (int a = 0; a < 3; ++a) {
          x(i, a) = box.wrap(a, x(i, a));
          xb(i, a) = x(i, a);
        }
      });
}

// old_row(k): the row whose particle becomes entry k.
struct OldRowOf {
  IntView rows;
  View<SortIndex*> perm;
  IntView old_row;
  KOKKOS_INLINE_FUNCTION void operator()(int k) const { old_row(k) = rows(static_cast<int>(perm(k))); }
};

// Carries each new pair's history from the old lists (still in `list`) into the sub-lists.
void carry_sub_history(const NeighborList& sub, const NeighborList& list, const IntView& local, const IntView& old_row,
                       const IntView& row0, const IntView& sub0, int n, bool carry) {
  const NeighborList sl = sub;
  const ListRows old_rows{list};
  Kokkos::parallel_for(
      "sievelab::sub_history", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        const int r = local(k);
        for (int s = 0; s < sl.nnum(k); ++s) {
          const int e = sl.entry(k, s);
          if (!carry) {
            sl.hist(e, 0) = sl.hist(e, 1) = sl.hist(e, 2) = 0.0;
            continue;
          }
          const int kj = sub0(r) + (sl.neigh(e) - row0(r));  // the partner's entry (same scene)
          carry_pair_history(old_rows, old_row(k), old_row(kj), sl.hist, e);
        }
      });
}

// A padded list: the sub-lists stored in the rebuilt rows of `list` (as wide as the widest sub-list row);
// the other rows are not touched.
void store_sub_lists_padded(const NeighborList& sub, const NeighborList& list, const IntView& rows, int n) {
  const NeighborList sl = sub, l = list;
  Kokkos::parallel_for(
      "sievelab::sub_list_store", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        const int i = rows(k);
        l.nnum(i) = sl.nnum(k);
        for (int s = 0; s < sl.nnum(k); ++s) {
          const int a = sl.entry(k, s), b = l.entry(i, s);
          l.neigh(b) = sl.neigh(a);
          for (int c = 0; c < 3; ++c) l.hist(b, c) = sl.hist(a, c);
        }
      });
}

// A compressed list: a new list of np rows, the rebuilt rows from the sub-lists and the others from `list`.
NeighborList merge_sub_lists_compressed(const NeighborList& sub, const NeighborList& list, const IntView& rows, int n,
                                        int np) {
  const IntView sub_of("sub_of_row", np);  // the sub-list entry of each rebuilt row, else −1
  Kokkos::deep_copy(sub_of, -1);
  Kokkos::parallel_for(
      "sievelab::sub_of_row", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) { sub_of(rows(k)) = k; });
  NeighborList merged;
  merged.compressed = true;
  merged.fit(np);
  const NeighborList sl = sub, l = list, m = merged;
  int widest = 0;
  Kokkos::parallel_reduce(
      "sievelab::merge_nnum", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int i, int& mx) {
        const int k = sub_of(i);
        m.nnum(i) = k >= 0 ? sl.nnum(k) : l.nnum(i);
        if (m.nnum(i) > mx) mx = m.nnum(i);
      },
      Kokkos::Max<int>(widest));
  place_compressed_rows(merged, np);
  merged.capacity = widest > 0 ? widest : 0;
  const NeighborList mm = merged;
  Kokkos::parallel_for(
      "sievelab::merge_rows", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        const int k = sub_of(i);
        for (int s = 0; s < mm.nnum(i); ++s) {
          const int a = k >= 0 ? sl.entry(k, s) : l.entry(i, s), b = mm.entry(i, s);
          mm.neigh(b) = k >= 0 ? sl.neigh(a) : l.neigh(a);
          for (int c = 0; c < 3; ++c) mm.hist(b, c) = k >= 0 ? sl.hist(a, c) : l.hist(a, c);
        }
      });
  return merged;
}

}  // namespace

void Simulation::record_scene_rows(const CellGrid& grid, const View<const SortIndex*>& cell_start) {
  scene_row0_.clear();
  if (nscenes_ < 2 || grid.nscenes != nscenes_) return;  // scenes share a grid: their rows interleave
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), first_rows(cell_start, nscenes_, grid.count()));
  scene_row0_.assign(h.data(), h.data() + nscenes_);
  scene_row0_.push_back(np_);
}

bool Simulation::rebuild_partial(const std::vector<int>& rebuild) {
  if (scene_row0_.size() != static_cast<std::size_t>(nscenes_) + 1) return false;
  std::vector<int> row0, sub0;
  int n = 0;
  for (int s = 0; s < nscenes_; ++s) {
    if (s >= static_cast<int>(rebuild.size()) || rebuild[s] == 0) continue;
    row0.push_back(scene_row0_[s]);
    sub0.push_back(n);
    n += scene_row0_[s + 1] - scene_row0_[s];
  }
  const int nr = static_cast<int>(row0.size());
  if (nr == 0 || nr == nscenes_ || n == 0) return false;  // all scenes (or none): the full rebuild
  sub0.push_back(n);
  const IntView d_row0 = to_device(row0, "sub_row0"), d_sub0 = to_device(sub0, "sub_first");

  // the rows of the rebuilt scenes, and of each its scene's local index
  const IntView rows(Kokkos::view_alloc(Kokkos::WithoutInitializing, "sub_rows"), n);
  const IntView local(Kokkos::view_alloc(Kokkos::WithoutInitializing, "sub_scene"), n);
  fill_sub_rows(d_row0, d_sub0, nr, n, box_, s_.x, s_.x_build, rows, local);
  const CellGrid grid = make_cell_grid(box_, s_.x_build, n, 2.0 * r_max_ + skin_, nr, rows);
  if (nr > 1 && grid.nscenes != nr) return false;  // they would share a grid: the full rebuild sorts them
  profile_.mark(StepProfile::RebuildGrid);
  const CellSort sorted = sort_by_cell(grid, s_.x_build, local, n, IntView(), rows);
  const IntView old_row(Kokkos::view_alloc(Kokkos::WithoutInitializing, "sub_old_row"), n);
  const auto perm = sorted.perm;
  Kokkos::parallel_for(  // a functor: CUDA allows no device lambda in a private member's body
      "sievelab::sub_old_row", Kokkos::RangePolicy<ExecSpace>(0, n), OldRowOf{rows, perm, old_row});
  profile_.mark(StepProfile::RebuildSort);

  permute_sub(s_, spare_, rows, old_row, n);  // spare_: scratch rows (kept between rebuilds on GPUs)
  // forces and torques are zero here (a step's kick-drift cleared them)
  if (!keep_spares_) spare_ = ParticleState{};
  profile_.mark(StepProfile::RebuildPermute);

  // the lists of the rebuilt rows, built aside (the old ones still hold the history to carry over)
  NeighborList& sub = sub_list_;
  sub.compressed = list_.compressed;
  sub.capacity = std::max(sub.capacity, list_.capacity);
  build_half_list(HalfListSearch{grid, box_, s_.x_build, s_.radius, s_.scene_id, skin_, sorted.cell_start,
                                 sorted.cell_count, rows, local},
                  n, sub, true);
  if (!list_.compressed && sub.capacity > list_.capacity) {  // wider rows for every row; rows kept
    NeighborList wide;
    wide.capacity = sub.capacity;
    copy_list_rows(list_, wide, np_);
    list_ = wide;
  }
  profile_.mark(StepProfile::RebuildList);

  carry_sub_history(sub, list_, local, old_row, d_row0, d_sub0, n, friction_);
  if (list_.compressed)
    list_ = merge_sub_lists_compressed(sub, list_, rows, n, np_);
  else
    store_sub_lists_padded(sub, list_, rows, n);
  if (!keep_spares_) sub.release();
  Kokkos::deep_copy(moved_, 0);
  ++rebuilds_;
  ++partial_rebuilds_;
  pair_blocks_planned_ = wall_rows_valid_ = false;
  profile_.mark(StepProfile::RebuildHistory);
  return true;
}

}  // namespace sievelab
