#include "core/superellipse/table_contact_batch.hpp"

#include "kokkos_kernels/simd_loop.hpp"

namespace sievelab::superellipse {

namespace {

// Pair k's contact into the output arrays. The loop body below calls only this, with no local variable of its
// own: `omp simd` gives each local of the body one copy per lane in memory (before inlining), which GCC 12 cannot
// vectorise for structs; the locals of this function, inlined afterwards, stay in registers.
template <Squareness Qi, Squareness Qj>
[[gnu::always_inline]] inline void contact_into(const FourierTableView& tv, const Shape& si, const Shape& sj, int k,
                                                const PairBodies& in, const PairGeometries& out) {
  const ContactGeometry g =
      table_contact<Qi, Qj>(tv, OrientedBody(si, {in.xi[k], in.yi[k]}, in.angle_i[k], in.cos_i[k], in.sin_i[k]),
                            OrientedBody(sj, {in.xj[k], in.yj[k]}, in.angle_j[k], in.cos_j[k], in.sin_j[k]));
  out.depth[k] = g.depth;
  out.nx[k] = g.normal.x;
  out.ny[k] = g.normal.y;
  out.px[k] = g.point.x;
  out.py[k] = g.point.y;
}

// One loop per pair of forms of Eq. 7.7, so that the loop body has no branch on the shapes; a function of its own
// (core/superellipse/CMakeLists.txt: -fopenmp-simd, and -fno-trapping-math, which lets GCC evaluate both sides of
// the table lookup's selects).
template <Squareness Qi, Squareness Qj>
[[gnu::noinline]] void contacts(const FourierTableView tv, const Shape si, const Shape sj, const int count,
                                const PairBodies in, const PairGeometries out) {
  SIEVELAB_SIMD_LOOP()
  for (int k = 0; k < count; ++k) contact_into<Qi, Qj>(tv, si, sj, k, in, out);
}

template <Squareness Qi, Squareness Qj>
void run(const FourierTableView& tv, const Shape& si, const Shape& sj, int count, const PairBodies& in,
         const PairGeometries& out) {
  contacts<Qi, Qj>(tv, si, sj, count, in, out);
}

}  // namespace

void table_contacts(const FourierTableView& tv, const Shape& shape_i, const Shape& shape_j, int count,
                    const PairBodies& in, const PairGeometries& out) {
  const Squareness qi = squareness_of(shape_i), qj = squareness_of(shape_j);
  if (qi != qj) return run<Squareness::general, Squareness::general>(tv, shape_i, shape_j, count, in, out);
  switch (qi) {
    case Squareness::ellipse: return run<Squareness::ellipse, Squareness::ellipse>(tv, shape_i, shape_j, count, in, out);
    case Squareness::three_halves:
      return run<Squareness::three_halves, Squareness::three_halves>(tv, shape_i, shape_j, count, in, out);
    case Squareness::three: return run<Squareness::three, Squareness::three>(tv, shape_i, shape_j, count, in, out);
    default: return run<Squareness::general, Squareness::general>(tv, shape_i, shape_j, count, in, out);
  }
}

}  // namespace sievelab::superellipse
