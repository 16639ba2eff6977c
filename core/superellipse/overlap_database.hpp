#pragma once
// The overlap database of thesis 7.2.3 (ODDS): h_max, n0 and n1 at every (theta, phi) node of a 1-degree grid,
// computed with the exact common-normal solver.
#include <vector>

#include "kokkos_kernels/superellipse/shape.hpp"

namespace sievelab::superellipse {

// Ordered shape pair: the table is built in the body frame of particle i.
struct ShapePair {
  Shape i;
  Shape j;
};

// One grid per overlap parameter, row-major [theta_index * n + phi_index], angle = index * 360 / n degrees.
struct OverlapGrids {
  int n = 0;
  std::vector<double> h_max, n0x, n0y, n1x, n1y, c0x, c0y;
};

// Builds the n x n database (n even; 360 in the thesis). Throws std::runtime_error naming the node if a solve fails.
OverlapGrids build_overlap_database(const ShapePair& pair, int n = 360);

}  // namespace sievelab::superellipse
