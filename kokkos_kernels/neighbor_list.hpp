#pragma once
// Cell binning, sorting by cell and the half Verlet list (pairs i < j within r_i + r_j + skin).
// Rebuilt only when some particle moved more than skin/2 since the last build (see integrate.hpp).
#include <Kokkos_Sort.hpp>

#include "kokkos_kernels/box.hpp"

namespace sievelab {

// Index type of Kokkos::BinSort's permutation and offsets (size_t on the host, unsigned int on CUDA).
using SortIndex = MemSpace::size_type;

struct NeighborList {
  View<int**> neigh;  // (particle, slot) → partner index, partner > particle
  IntView nnum;       // partners per particle
  HistoryView hist;   // tangential displacement per (particle, slot), Eq. 4.4
  int capacity = 0;
  // Arrays for n rows (at least n with at_least) of `capacity` slots, reallocated only when they differ.
  void fit(int n, bool at_least = false) {
    const std::size_t rows = static_cast<std::size_t>(n);
    const bool fits = (at_least ? neigh.extent(0) >= rows : neigh.extent(0) == rows) &&
                      neigh.extent(1) == static_cast<std::size_t>(capacity);
    if (fits) return;
    release();  // the old arrays go before the new ones come (their contents are rebuilt anyway)
    neigh = View<int**>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neigh"), n, capacity);
    nnum = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "nnum"), n);
    hist = HistoryView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "pair_hist"), n, capacity);
  }
  // Frees the arrays and keeps the width (a spare list on the host, where spares are not kept).
  void release() {
    neigh = View<int**>();
    nnum = IntView();
    hist = HistoryView();
  }
};

// A regular grid of cells at least one cut-off wide (cut-off = 2·r_max + skin), one copy per scene: the
// cell of a particle is (its scene, its place), so that scenes batched in one world (each particle
// carries its scene_id) never share a cell and a search never looks at another scene's particles.
// Worlds of very many tiny scenes (one sphere each: a test of independent drops) would make too many
// cells; they share one grid (nscenes = 1 here) and the search skips other scenes' particles.
//
// Along a non-periodic axis the cells lie on a fixed lattice (anchored at the box's lower end, or at 0 for
// an unbounded axis, exactly one cut-off wide) and the grid covers the lattice cells the particles
// occupy, so a particle's cell, and the order of cells, do not depend on where the other particles (or
// other scenes) are. A scene's sort order and neighbour list then depend on its own particles only: a
// batched scene runs bit for bit as it runs alone (Serial). Only a very sparse, tall world (more than
// 1024 cells along an axis) widens its cells and leaves the lattice.
struct CellGrid {
  double lo[3] = {0, 0, 0};      // lower end of cell 0 (lattice anchor; periodic: the box)
  double size[3] = {1, 1, 1};
  int first[3] = {0, 0, 0};      // lattice index of cell 0 (non-periodic axes)
  int n[3] = {1, 1, 1};
  int periodic[3] = {0, 0, 0};
  int nscenes = 1;

  KOKKOS_INLINE_FUNCTION int coord(int a, double c) const {
    int k = static_cast<int>(Kokkos::Experimental::floor((c - lo[a]) / size[a]));
    if (periodic[a]) {
      k %= n[a];
      if (k < 0) k += n[a];
    } else {
      k -= first[a];
      k = k < 0 ? 0 : (k >= n[a] ? n[a] - 1 : k);
    }
    return k;
  }
  KOKKOS_INLINE_FUNCTION int index(int cx, int cy, int cz) const { return (cz * n[1] + cy) * n[0] + cx; }
  // Cells of one scene; the cell of (scene, cx, cy, cz) is scene · count() + index(cx, cy, cz).
  int count() const { return n[0] * n[1] * n[2]; }
  int total() const { return nscenes * count(); }
  KOKKOS_INLINE_FUNCTION int scene_base(int scene) const { return nscenes > 1 ? scene * n[0] * n[1] * n[2] : 0; }
};

// Chooses the grid: periodic axes span the box; other axes span the lattice cells of the particles'
// bounding box (of x, the positions the list is built from).
// With `rows`, the grid of rows(0 .. np−1) only (a partial rebuild, kokkos_kernels/partial_rebuild.hpp).
inline CellGrid make_cell_grid(const Box& box, const VecView& x, int np, double cutoff, int nscenes = 1,
                               const IntView& rows = IntView()) {
  const bool mapped = rows.extent(0) > 0;
  CellGrid g;
  for (int a = 0; a < 3; ++a) {
    g.periodic[a] = box.periodic[a];
    if (box.periodic[a]) {
      const double len = box.hi[a] - box.lo[a];
      int n = static_cast<int>(len / cutoff);
      if (n < 1) n = 1;
      if (n > 1024) n = 1024;
      g.lo[a] = box.lo[a];
      g.n[a] = n;
      g.size[a] = len / n;
      continue;
    }
    Kokkos::MinMaxScalar<double> mm;
    Kokkos::parallel_reduce(
        "sievelab::bbox", Kokkos::RangePolicy<ExecSpace>(0, np),
        KOKKOS_LAMBDA(int k, Kokkos::MinMaxScalar<double>& r) {
          const double c = x(mapped ? rows(k) : k, a);
          if (c < r.min_val) r.min_val = c;
          if (c > r.max_val) r.max_val = c;
        },
        Kokkos::MinMax<double>(mm));
    if (np == 0) mm.min_val = mm.max_val = 0.0;
    const double anchor = box.lo[a] > -1e300 && box.lo[a] < 1e300 ? box.lo[a] : 0.0;
    const double k0 = Kokkos::Experimental::floor((mm.min_val - anchor) / cutoff);
    const double k1 = Kokkos::Experimental::floor((mm.max_val - anchor) / cutoff);
    if (k1 - k0 < 1024 && k0 > -1e9 && k1 < 1e9) {  // on the lattice
      g.lo[a] = anchor;
      g.size[a] = cutoff;
      g.first[a] = static_cast<int>(k0);
      g.n[a] = static_cast<int>(k1 - k0) + 1;
    } else {  // very sparse, very tall: 1024 wider cells over the bounding box
      g.lo[a] = mm.min_val;
      g.n[a] = 1024;
      g.size[a] = (mm.max_val - mm.min_val) * (1.0 + 1e-12) / 1024.0;
      g.first[a] = 0;
    }
  }
  // a grid per scene unless that makes far more cells than particles
  const double cells = static_cast<double>(g.count()) * (nscenes < 1 ? 1 : nscenes);
  g.nscenes = nscenes > 1 && cells <= (8.0 * np > 1048576.0 ? 8.0 * np : 1048576.0) ? nscenes : 1;
  return g;
}

// The sort of particles by cell: the permutation (new row → old row) and each cell's range of rows.
struct CellSort {
  View<SortIndex*> perm;
  View<SortIndex*> cell_start;
  View<const int*> cell_count;
};

// Rows flagged in `drop` (non-zero; an empty view drops none) go to one extra bin after the last cell, so
// the first np − dropped rows of the permutation are the kept particles in cell order. The sort is stable
// on Serial (rows of a cell keep their order), which the bit-for-bit batching relies on.
// With `rows`, entry k is row rows(k) (a partial rebuild): x is read there, `scene` and `drop` at k.
inline CellSort sort_by_cell(const CellGrid& g, const VecView& x, const IntView& scene, int np,
                             const IntView& drop = IntView(), const IntView& rows = IntView()) {
  using KeyView = View<int*>;
  KeyView keys(Kokkos::view_alloc(Kokkos::WithoutInitializing, "sievelab::cell_key"), np);
  const bool any_drop = drop.extent(0) > 0;
  const bool mapped = rows.extent(0) > 0;
  const int dropped_bin = g.total();
  Kokkos::parallel_for(
      "sievelab::cell_key", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int k) {
        const int i = mapped ? rows(k) : k;
        keys(k) = any_drop && drop(k) != 0
                      ? dropped_bin
                      : g.scene_base(scene(k)) + g.index(g.coord(0, x(i, 0)), g.coord(1, x(i, 1)), g.coord(2, x(i, 2)));
      });
  Kokkos::BinSort<KeyView, Kokkos::BinOp1D<KeyView>> sorter(
      keys, Kokkos::BinOp1D<KeyView>(g.total() + 1, 0, g.total() + 1), false);
  sorter.create_permute_vector();
  return {sorter.get_permute_vector(), sorter.get_bin_offsets(), sorter.get_bin_count()};
}

// One row of a per-particle view (rank 1, 2 or 3), copied from row `src` of `in` to row `i` of `out`.
template <class V>
KOKKOS_INLINE_FUNCTION std::enable_if_t<V::rank == 1> copy_row(const V& out, const V& in, int i, int src) {
  out(i) = in(src);
}
template <class V>
KOKKOS_INLINE_FUNCTION std::enable_if_t<V::rank == 2> copy_row(const V& out, const V& in, int i, int src) {
  for (size_t c = 0; c < in.extent(1); ++c) out(i, c) = in(src, c);
}
template <class V>
KOKKOS_INLINE_FUNCTION std::enable_if_t<V::rank == 3> copy_row(const V& out, const V& in, int i, int src) {
  for (size_t c = 0; c < in.extent(1); ++c)
    for (size_t d = 0; d < in.extent(2); ++d) out(i, c, d) = in(src, c, d);
}

// Gathers rows of a per-particle view into the sorted order, into `spare`: spare(i) = v(perm(i)) for the
// perm.extent(0) rows (a permutation, or its leading part when particles are removed); then swaps them, so
// that v holds the sorted rows and spare the old ones, the next rebuild's target. spare is allocated only
// when its shape differs (particles added or removed): a rebuild allocates nothing on a GPU otherwise.
// On a GPU allocations are slow (cudaMalloc/cudaFree synchronise the device) and memory is plentiful, so
// by default the spare is kept; on the host it is freed at once (keep = false), so memory per particle
// stays that of one copy.
constexpr bool kKeepSpareRowsByDefault = !Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
// SimOptions::rebuild_join's default: scenes of a batch share rebuilds on GPUs (see there).
constexpr double kRebuildJoinByDefault = kKeepSpareRowsByDefault ? 0.5 : 1.0;

// Makes `buf` a view shaped like `like` with n rows (at least n with at_least), reallocating only when it
// is not already: the buffers a rebuild reuses.
template <class V>
void fit_rows(V& buf, const V& like, int n, bool at_least = false) {
  const std::size_t rows = static_cast<std::size_t>(n);
  bool fits = at_least ? buf.extent(0) >= rows : buf.extent(0) == rows;
  for (unsigned r = 1; r < V::rank; ++r) fits = fits && buf.extent(r) == like.extent(r);
  if (fits) return;
  auto layout = like.layout();
  layout.dimension[0] = rows;
  buf = V(Kokkos::view_alloc(Kokkos::WithoutInitializing, like.label()), layout);
}

template <class V, class P>
void permute_rows(V& v, V& spare, const P& perm, bool keep = kKeepSpareRowsByDefault) {
  const int np = static_cast<int>(perm.extent(0));
  fit_rows(spare, v, np);
  const V in = v, out = spare;
  Kokkos::parallel_for(
      "sievelab::permute", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int i) { copy_row(out, in, i, static_cast<int>(perm(i))); });
  std::swap(v, spare);
  if (!keep) spare = V();
}

// The sorted rows in a new view (what permute_rows does, without keeping a spare).
template <class V, class P>
V permuted(const V& in, const P& perm) {
  V v = in, spare;
  permute_rows(v, spare, perm, false);
  return v;
}

// Fills the half list for particles already sorted by cell. Returns the largest partner count, so that
// the caller can grow the list and build again when it did not fit.
// With `rows` (a partial rebuild), list row k is for particle rows(k), the cells hold entries k of the
// sorted sub-range (cell_scene: each entry's scene in the grid) and partners are stored as rows.
inline int build_half_list(const CellGrid& g, const Box& box, const VecView& x, const ScalarView& radius,
                           const IntView& scene, int np, double skin, const View<const SortIndex*>& cell_start,
                           const View<const int*>& cell_count, NeighborList& list, const IntView& rows = IntView(),
                           const IntView& cell_scene = IntView()) {
  auto neigh = list.neigh;
  auto nnum = list.nnum;
  const int cap = list.capacity;
  const bool mapped = rows.extent(0) > 0;
  int max_count = 0;
  Kokkos::parallel_reduce(
      "sievelab::half_list", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(int k, int& mx) {
        const int i = mapped ? rows(k) : k;
        const Vec3 xi = load(x, i);
        const double ri = radius(i);
        const int si = scene(i);
        const int base = g.scene_base(mapped ? cell_scene(k) : si);
        const int c[3] = {g.coord(0, xi.x), g.coord(1, xi.y), g.coord(2, xi.z)};
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
          if (g.periodic[a] && g.n[a] < 3) {  // every cell of a short periodic axis, each once
            lo[a] = 0;
            hi[a] = g.n[a] - 1;
          } else {
            lo[a] = c[a] - 1;
            hi[a] = c[a] + 1;
          }
        }
        int count = 0;
        for (int dz = lo[2]; dz <= hi[2]; ++dz)
          for (int dy = lo[1]; dy <= hi[1]; ++dy)
            for (int dx = lo[0]; dx <= hi[0]; ++dx) {
              int cc[3] = {dx, dy, dz};
              bool inside = true;
              for (int a = 0; a < 3; ++a) {
                if (g.periodic[a] && g.n[a] >= 3) {
                  cc[a] = (cc[a] + g.n[a]) % g.n[a];
                } else if (cc[a] < 0 || cc[a] >= g.n[a]) {
                  inside = false;
                }
              }
              if (!inside) continue;
              const int cell = base + g.index(cc[0], cc[1], cc[2]);
              const int begin = static_cast<int>(cell_start(cell));
              const int end = begin + cell_count(cell);
              for (int e = begin; e < end; ++e) {
                const int j = mapped ? rows(e) : e;
                if (j <= i || scene(j) != si) continue;  // (other scenes only where they share the grid)
                const Vec3 d = box.min_image(xi - load(x, j));
                const double cut = ri + radius(j) + skin;
                if (dot(d, d) < cut * cut) {
                  if (count < cap) neigh(k, count) = j;
                  ++count;
                }
              }
            }
        nnum(k) = count < cap ? count : cap;
        if (count > mx) mx = count;
      },
      Kokkos::Max<int>(max_count));
  return max_count;
}

// The old list's rows as carry_pair_history reads them: entries begin(r) .. end(r) − 1 of row r, each a partner
// and its ξ. PaddedRows is a padded list (slot t of row r); PackedRows (contact_history.hpp) packed rows.
struct PaddedRows {
  View<int**> neigh;
  IntView nnum;
  HistoryView hist;
  KOKKOS_INLINE_FUNCTION int begin(int) const { return 0; }
  KOKKOS_INLINE_FUNCTION int end(int r) const { return nnum(r); }
  KOKKOS_INLINE_FUNCTION int partner(int r, int e) const { return neigh(r, e); }
  KOKKOS_INLINE_FUNCTION double xi(int r, int e, int c) const { return hist(r, e, c); }
};

// Carries the tangential history across a rebuild: the ξ the old rows hold for the pair of old rows (io, jo),
// found under either partner (ξ_ji = −ξ_ij), zero for a new pair; written to slot s of row k of `nh`.
template <class Rows>
KOKKOS_INLINE_FUNCTION void carry_pair_history(const Rows& old, int io, int jo, const HistoryView& nh, int k, int s) {
  double h[3] = {0, 0, 0};
  bool found = false;
  for (int e = old.begin(io); e < old.end(io) && !found; ++e)
    if (old.partner(io, e) == jo) {
      for (int c = 0; c < 3; ++c) h[c] = old.xi(io, e, c);
      found = true;
    }
  for (int e = old.begin(jo); e < old.end(jo) && !found; ++e)
    if (old.partner(jo, e) == io) {
      for (int c = 0; c < 3; ++c) h[c] = -old.xi(jo, e, c);
      found = true;
    }
  for (int c = 0; c < 3; ++c) nh(k, s, c) = h[c];
}

// Writes the history of every slot of `list` (rows in the new order; perm maps new row → old row) from the
// old rows.
template <class Rows>
inline void remap_history(const Rows& old, const View<const SortIndex*>& perm, NeighborList& list, int np) {
  auto nn = list.neigh;
  auto nnum = list.nnum;
  auto nh = list.hist;
  Kokkos::parallel_for(
      "sievelab::remap_history", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        const int io = static_cast<int>(perm(i));
        for (int s = 0; s < nnum(i); ++s) carry_pair_history(old, io, static_cast<int>(perm(nn(i, s))), nh, i, s);
      });
}

inline void remap_history(const NeighborList& old_list, const View<const SortIndex*>& perm, NeighborList& list,
                          int np) {
  remap_history(PaddedRows{old_list.neigh, old_list.nnum, old_list.hist}, perm, list, np);
}

}  // namespace sievelab
