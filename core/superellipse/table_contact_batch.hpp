#pragma once
// The table contact (fourier_table_lookup.hpp, thesis 7.2.3) of many pairs of one shape pair in one call, on the
// host: a vector loop over the pairs (AVX-512: 8 contacts at once). The explicit model has no iteration, so its
// contacts vectorise where the exact solver's cannot (each pair iterates a different number of times). The DEM
// (dem2d.cpp) computes its table contacts this way on host backends.
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace sievelab::superellipse {

// Pairs (i, j) as one array per component; the geometry of each pair as one array per component.
struct PairBodies {
  const double *xi, *yi, *angle_i, *cos_i, *sin_i;
  const double *xj, *yj, *angle_j, *cos_j, *sin_j;
};
struct PairGeometries {
  double *depth, *nx, *ny, *px, *py;
};

// Pair k's geometry = table_contact(tv, i_k, j_k) with the shapes shape_i and shape_j (the same values up to
// round-off: the vector loop may place fused multiply-adds differently; tests/superellipse/test_fourier_table.cpp).
void table_contacts(const FourierTableView& tv, const Shape& shape_i, const Shape& shape_j, int count,
                    const PairBodies& in, const PairGeometries& out);

}  // namespace sievelab::superellipse
