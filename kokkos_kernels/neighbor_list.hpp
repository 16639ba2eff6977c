#pragma once
// Cell binning, sorting by cell and the half Verlet list (pairs i < j within r_i + r_j + skin).
// Rebuilt only when some particle moved more than skin/2 since the last build (see integrate.hpp).
#include <Kokkos_Sort.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "kokkos_kernels/box.hpp"

namespace sievelab {

// Index type of Kokkos::BinSort's permutation and offsets (size_t on the host, unsigned int on CUDA).
using SortIndex = MemSpace::size_type;

using PairHistoryView = View<double* [3]>;  // tangential displacement per list entry, Eq. 4.4

// The half list: row i's partners (each > i) and their tangential history, in one of two layouts.
//  - Compressed (the host's default): the rows packed one after another, row i at entries offset(i) ..
//    offset(i) + nnum(i) − 1. Memory follows the pairs present, 28 bytes (partner + ξ) per pair.
//  - Padded (the GPU's default): `capacity` slots per row, the widest row's count; slot s of row i is entry
//    i·capacity + s on the host, i + s·rows on a GPU (consecutive threads read consecutive entries). A
//    rebuild writes every row in one pass; a settled bed holds 12–16 slots a row for ~6 pairs.
// Kernels read slot s of row i at entry first(i) + s·stride(), whatever the layout (ListLayout, SimOptions).
enum class ListLayout : int { Padded = 0, Compressed = 1 };
constexpr bool kHostMemory = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
constexpr ListLayout kDefaultListLayout = kHostMemory ? ListLayout::Compressed : ListLayout::Padded;

// Compressed lists: partners a row keeps aside in the counting pass of a build (build_half_list).
constexpr int kListAside = 4;

struct NeighborList {
  IntView nnum;           // partners per row
  View<int*> offset;      // Compressed: row i's first entry (rows + 1 values); Padded: empty
  View<int*> neigh;       // partner of each entry
  PairHistoryView hist;   // ξ of each entry
  View<int* [kListAside]> aside;  // Compressed: a build's first partners of each row (16 bytes a row)
  int capacity = 0;       // Padded: slots per row; Compressed: the widest row when last built
  int rows = 0;
  bool compressed = false;

  KOKKOS_INLINE_FUNCTION int first(int i) const {
    return compressed ? offset(i) : (kHostMemory ? i * capacity : i);
  }
  KOKKOS_INLINE_FUNCTION int stride() const { return compressed || kHostMemory ? 1 : rows; }
  KOKKOS_INLINE_FUNCTION int entry(int i, int s) const { return first(i) + s * stride(); }
  int entries() const { return static_cast<int>(neigh.extent(0)); }

  // Padded: arrays for n rows (at least n with at_least) of `capacity` slots, reallocated only when they
  // differ. Compressed: the row arrays only (the entries come with the build).
  void fit(int n, bool at_least = false) {
    const std::size_t need = static_cast<std::size_t>(n);
    const std::size_t slots = compressed ? 0 : need * static_cast<std::size_t>(capacity);
    const bool fits = (at_least ? nnum.extent(0) >= need : nnum.extent(0) == need) &&
                      (compressed ? offset.extent(0) == nnum.extent(0) + 1 && aside.extent(0) == nnum.extent(0)
                                  : neigh.extent(0) == nnum.extent(0) * static_cast<std::size_t>(capacity));
    if (fits) return;
    release();  // the old arrays go before the new ones come (their contents are rebuilt anyway)
    rows = n;
    nnum = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "nnum"), n);
    if (compressed) {
      offset = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neigh_offset"), n + 1);
      aside = View<int* [kListAside]>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neigh_aside"), n);
    } else {
      neigh = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neigh"), slots);
      hist = PairHistoryView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "pair_hist"), slots);
    }
  }
  // Frees the arrays and keeps the layout and width (a spare list on the host, where spares are not kept).
  void release() {
    nnum = IntView();
    offset = View<int*>();
    neigh = View<int*>();
    hist = PairHistoryView();
    aside = View<int* [kListAside]>();
    rows = 0;
  }
  // An empty list of n rows (zero partners each).
  void make_empty(int n, ListLayout layout, int slots = 8) {
    compressed = layout == ListLayout::Compressed;
    capacity = slots;
    release();
    fit(n);
    Kokkos::deep_copy(nnum, 0);
    if (compressed) {
      Kokkos::deep_copy(offset, 0);
      neigh = View<int*>("neigh", 0);
      hist = PairHistoryView("pair_hist", 0);
    } else {
      Kokkos::deep_copy(hist, 0.0);
    }
  }
  // Rows rows .. n − 1 appended, empty (particles added; the next rebuild lists them).
  void add_empty_rows(int n);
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

// Bins of the cell sort: the key is the bin. Kokkos::BinSort places a bin's rows by atomics, so on a
// multi-threaded host backend they land in any order; there each bin's few rows are then sorted by their
// index (operator(): BinSort's within-bin sort compares row indices), so that the order, and every sum taken
// in it afterwards, is the same in every run. (Serial places them in index order already; on a GPU the force
// sums use atomics anyway, so the extra pass would buy nothing there.)
struct CellBins {
  int bins;
  template <class Keys>
  KOKKOS_INLINE_FUNCTION int bin(Keys& keys, const int& i) const {
    return keys(i);
  }
  KOKKOS_INLINE_FUNCTION int max_bins() const { return bins; }
  template <class Keys, class I1, class I2>
  KOKKOS_INLINE_FUNCTION bool operator()(Keys&, I1& i1, I2& i2) const {
    return i1 < i2;
  }
};

// Rows flagged in `drop` (non-zero; an empty view drops none) go to one extra bin after the last cell, so
// the first np − dropped rows of the permutation are the kept particles in cell order. The sort is stable
// (rows of a cell keep their order) on host backends (CellBins), which the bit-for-bit batching relies on.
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
  const bool threads_race = kHostMemory && ExecSpace().concurrency() > 1;
  // (bins: the cells, the dropped rows' bin and one empty bin, as many as BinOp1D gave before)
  Kokkos::BinSort<KeyView, CellBins> sorter(keys, CellBins{g.total() + 2}, threads_race);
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

// The search of the half list for particles already sorted by cell: entry k's partners j > i (i = k, or
// rows(k) in a partial rebuild, whose cells hold entries k of the sorted sub-range, cell_scene giving each
// entry's scene in the grid, and whose partners are rows) within r_i + r_j + skin, in cell order.
struct HalfListSearch {
  CellGrid g;
  Box box;
  VecView x;
  ScalarView radius;
  IntView scene;
  double skin = 0;
  View<const SortIndex*> cell_start;
  View<const int*> cell_count;
  IntView rows, cell_scene;  // empty: not a partial rebuild

  // Calls visit(n, j) for the n-th partner j of entry k; returns the number of partners.
  template <class Visit>
  KOKKOS_INLINE_FUNCTION int operator()(int k, const Visit& visit) const {
    const bool mapped = rows.extent(0) > 0;
    const int i = mapped ? rows(k) : k;
    const Vec3 xi = load(x, i);
    const double ri = radius(i);
    const int si = scene(i);
    const int base = g.scene_base(mapped ? cell_scene(k) : si);
    const int c[3] = {g.coord(0, xi.x), g.coord(1, xi.y), g.coord(2, xi.z)};
    const int own = base + g.index(c[0], c[1], c[2]);  // the cell entry k was sorted into
    // the neighbouring cells along each axis (wrapped on a periodic axis, cut off at the grid's ends), in the
    // order of the offsets −1, 0, +1; worked out once per axis rather than once per cell
    int nc[3], cells[3][3];
    for (int a = 0; a < 3; ++a) {
      nc[a] = 0;
      if (g.periodic[a] && g.n[a] < 3) {  // every cell of a short periodic axis, each once
        for (int m = 0; m < g.n[a]; ++m) cells[a][nc[a]++] = m;
        continue;
      }
      for (int d = c[a] - 1; d <= c[a] + 1; ++d) {
        if (g.periodic[a]) cells[a][nc[a]++] = (d + g.n[a]) % g.n[a];
        else if (d >= 0 && d < g.n[a]) cells[a][nc[a]++] = d;
      }
    }
    int count = 0;
    for (int cz = 0; cz < nc[2]; ++cz)
      for (int cy = 0; cy < nc[1]; ++cy)
        for (int cx = 0; cx < nc[0]; ++cx) {
          const int cell = base + g.index(cells[0][cx], cells[1][cy], cells[2][cz]);
          // entries are sorted by cell, so a cell below k's own holds entries below k only, whose rows are
          // below i: none is a partner (j > i), and half of the 27 cells need no visit
          if (cell < own) continue;
          const int begin = static_cast<int>(cell_start(cell));
          const int end = begin + cell_count(cell);
          for (int e = begin; e < end; ++e) {
            const int j = mapped ? rows(e) : e;
            if (j <= i || scene(j) != si) continue;  // (other scenes only where they share the grid)
            const Vec3 d = box.min_image(xi - load(x, j));
            const double cut = ri + radius(j) + skin;
            if (dot(d, d) < cut * cut) visit(count++, j);
          }
        }
    return count;
  }
};

// A compressed list's offsets from its row counts (rows n .. of a larger allocation count as empty), and its
// entry arrays sized for the total (reallocated only when the total changed; their contents are not kept).
inline void place_compressed_rows(NeighborList& list, int n) {
  const IntView nnum = list.nnum;
  const View<int*> offset = list.offset;
  int total = 0;
  Kokkos::parallel_scan(
      "sievelab::list_offsets", Kokkos::RangePolicy<ExecSpace>(0, static_cast<int>(nnum.extent(0)) + 1),
      KOKKOS_LAMBDA(int k, int& sum, bool final) {
        if (final) offset(k) = sum;
        if (k < n) sum += nnum(k);
      },
      total);
  if (list.neigh.extent(0) == static_cast<std::size_t>(total) && list.hist.extent(0) == list.neigh.extent(0)) return;
  list.neigh = View<int*>();  // (the old arrays go before the new ones come)
  list.hist = PairHistoryView();
  list.neigh = View<int*>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neigh"), total);
  list.hist = PairHistoryView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "pair_hist"), total);
}

// Builds the half list of entries 0 .. n−1 into `list` (its arrays fitted to n rows, at least n with
// at_least; a list of the other layout keeps its layout). Padded: one pass, repeated with wider rows while
// some row does not fit. Compressed: a pass that counts (and keeps the first kListAside partners of each
// row aside: most rows of a bed have no more), the offsets, a pass that fills (copying the rows that fitted
// aside, searching the others again). The partners of a row come in the same order either way. Sets
// list.capacity to at least the widest row.
inline void build_half_list(const HalfListSearch& search, int n, NeighborList& list, bool at_least = false) {
  if (list.compressed) {
    list.fit(n, at_least);
    auto nnum = list.nnum;
    auto offset = list.offset;
    auto aside = list.aside;
    int widest = 0;
    Kokkos::parallel_reduce(
        "sievelab::half_list_count", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(int k, int& mx) {
          const int count = search(k, [&](int s, int j) {
            if (s < kListAside) aside(k, s) = j;
          });
          nnum(k) = count;
          if (count > mx) mx = count;
        },
        Kokkos::Max<int>(widest));
    place_compressed_rows(list, n);
    auto neigh = list.neigh;
    Kokkos::parallel_for(
        "sievelab::half_list_fill", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
          const int e0 = offset(k), count = nnum(k);
          if (count <= kListAside) {
            for (int s = 0; s < count; ++s) neigh(e0 + s) = aside(k, s);
          } else {
            search(k, [&](int s, int j) { neigh(e0 + s) = j; });
          }
        });
    list.capacity = widest > 0 ? widest : 0;
    return;
  }
  for (;;) {
    list.fit(n, at_least);
    const NeighborList l = list;
    const int cap = l.capacity;
    int widest = 0;
    Kokkos::parallel_reduce(
        "sievelab::half_list", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(int k, int& mx) {
          const int e0 = l.first(k), step = l.stride();
          const int count = search(k, [&](int s, int j) {
            if (s < cap) l.neigh(e0 + s * step) = j;
          });
          l.nnum(k) = count < cap ? count : cap;
          if (count > mx) mx = count;
        },
        Kokkos::Max<int>(widest));
    if (widest <= list.capacity) return;
    list.capacity = widest + widest / 4 + 1;
  }
}

// Rows 0 .. n−1 of `in` copied to `out` of any layout (out's rows fitted for n rows; a padded `out` as wide
// as in's widest row, or wider). Used where a list changes layout or shape: a checkpoint, added rows.
inline void copy_list_rows(const NeighborList& in, NeighborList& out, int n) {
  out.fit(n, true);
  auto onum = out.nnum;
  const NeighborList src = in;
  Kokkos::parallel_for(
      "sievelab::copy_list_nnum", Kokkos::RangePolicy<ExecSpace>(0, static_cast<int>(onum.extent(0))),
      KOKKOS_LAMBDA(int i) { onum(i) = i < n ? src.nnum(i) : 0; });
  if (out.compressed) {
    place_compressed_rows(out, n);
  } else {
    Kokkos::deep_copy(out.hist, 0.0);  // (padding slots: zero, as a fresh list's)
  }
  const NeighborList dst = out;
  Kokkos::parallel_for(
      "sievelab::copy_list_rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int s = 0; s < src.nnum(i); ++s) {
          const int a = src.entry(i, s), b = dst.entry(i, s);
          dst.neigh(b) = src.neigh(a);
          for (int c = 0; c < 3; ++c) dst.hist(b, c) = src.hist(a, c);
        }
      });
}

inline void NeighborList::add_empty_rows(int n) {
  if (n <= rows) return;
  const int old = rows;
  if (compressed) {
    Kokkos::resize(nnum, n);  // (zero-filled new rows)
    Kokkos::resize(offset, n + 1);
    Kokkos::resize(aside, n);
    auto off = offset;
    Kokkos::parallel_for(
        "sievelab::list_new_offsets", Kokkos::RangePolicy<ExecSpace>(old + 1, n + 1),
        KOKKOS_LAMBDA(int k) { off(k) = off(old); });
    rows = n;
    return;
  }
  NeighborList grown;
  grown.capacity = capacity;
  grown.fit(n);
  copy_list_rows(*this, grown, old);
  *this = grown;
}

// The old list's rows as carry_pair_history reads them: entries begin(r) .. end(r) − 1 of row r, each a
// partner and its ξ. ListRows reads a list (either layout); PackedRows (contact_history.hpp) packed rows.
struct ListRows {
  NeighborList list;
  KOKKOS_INLINE_FUNCTION int begin(int) const { return 0; }
  KOKKOS_INLINE_FUNCTION int end(int r) const { return list.nnum(r); }
  KOKKOS_INLINE_FUNCTION int partner(int r, int e) const { return list.neigh(list.entry(r, e)); }
  KOKKOS_INLINE_FUNCTION double xi(int r, int e, int c) const { return list.hist(list.entry(r, e), c); }
};

// Carries the tangential history across a rebuild: the ξ the old rows hold for the pair of old rows (io, jo),
// found under either partner (ξ_ji = −ξ_ij), zero for a new pair; written to entry `to` of `nh`.
template <class Rows>
KOKKOS_INLINE_FUNCTION void carry_pair_history(const Rows& old, int io, int jo, const PairHistoryView& nh, int to) {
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
  for (int c = 0; c < 3; ++c) nh(to, c) = h[c];
}

// Writes the history of every slot of `list` (rows in the new order; perm maps new row → old row) from the
// old rows.
template <class Rows>
inline void remap_history(const Rows& old, const View<const SortIndex*>& perm, const NeighborList& list, int np) {
  const NeighborList l = list;
  Kokkos::parallel_for(
      "sievelab::remap_history", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(int i) {
        const int io = static_cast<int>(perm(i));
        for (int s = 0; s < l.nnum(i); ++s) {
          const int e = l.entry(i, s);
          carry_pair_history(old, io, static_cast<int>(perm(l.neigh(e))), l.hist, e);
        }
      });
}

inline void remap_history(const NeighborList& old_list, const View<const SortIndex*>& perm, const NeighborList& list,
                          int np) {
  remap_history(ListRows{old_list}, perm, list, np);
}

// The list on the host, packed row by row (checks, error messages, checkpoints and tests): row i's
// partners are partner[start[i]] .. partner[start[i + 1] − 1], each with its ξ.
struct HostListRows {
  std::vector<int> start, partner;
  std::vector<std::array<double, 3>> xi;
  int partners(int i) const { return start[i + 1] - start[i]; }
};
inline HostListRows host_rows(const NeighborList& list, int n) {
  NeighborList packed;
  packed.compressed = true;
  copy_list_rows(list, packed, n);
  const auto H = Kokkos::HostSpace();
  const auto off = Kokkos::create_mirror_view_and_copy(H, packed.offset);
  const auto neigh = Kokkos::create_mirror_view_and_copy(H, packed.neigh);
  const auto hist = Kokkos::create_mirror_view_and_copy(H, packed.hist);
  HostListRows h;
  h.start.assign(off.data(), off.data() + n + 1);
  h.partner.assign(neigh.data(), neigh.data() + neigh.extent(0));
  h.xi.resize(neigh.extent(0));
  for (std::size_t e = 0; e < h.xi.size(); ++e) h.xi[e] = {hist(e, 0), hist(e, 1), hist(e, 2)};
  return h;
}
// The list `h` describes, in the layout of `like` (compressed, or padded at least as wide as like).
inline NeighborList device_list(const HostListRows& h, const NeighborList& like) {
  const int n = static_cast<int>(h.start.size()) - 1;
  NeighborList packed;
  packed.compressed = true;
  packed.fit(n);
  const int total = static_cast<int>(h.partner.size());
  packed.neigh = View<int*>("neigh", total);
  packed.hist = PairHistoryView("pair_hist", total);
  auto hn = Kokkos::create_mirror_view(packed.nnum);
  auto ho = Kokkos::create_mirror_view(packed.offset);
  auto hp = Kokkos::create_mirror_view(packed.neigh);
  auto hx = Kokkos::create_mirror_view(packed.hist);
  int widest = 0;
  for (int i = 0; i <= n; ++i) ho(i) = h.start[i];
  for (int i = 0; i < n; ++i) widest = std::max(widest, hn(i) = h.partners(i));
  for (int e = 0; e < total; ++e) {
    hp(e) = h.partner[e];
    for (int c = 0; c < 3; ++c) hx(e, c) = h.xi[e][c];
  }
  Kokkos::deep_copy(packed.nnum, hn);
  Kokkos::deep_copy(packed.offset, ho);
  Kokkos::deep_copy(packed.neigh, hp);
  Kokkos::deep_copy(packed.hist, hx);
  packed.capacity = widest;
  if (like.compressed) return packed;
  NeighborList out;
  out.capacity = std::max(like.capacity, widest);
  copy_list_rows(packed, out, n);
  return out;
}

// Zero history in every entry (a list whose scene has no friction).
inline void clear_history(const NeighborList& list) { Kokkos::deep_copy(list.hist, 0.0); }

}  // namespace sievelab
