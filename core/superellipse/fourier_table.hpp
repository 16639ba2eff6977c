#pragma once
// The explicit Fourier-table contact model of one ordered shape pair (thesis 7.2.3): the thesis's five truncated
// series (h_max, n0x, n0y, n1x, n1y) plus the onset contact point (c0x, c0y), their node values, and their errors
// against the exact solver.
#include <cstdint>
#include <string>
#include <vector>

#include "core/superellipse/fourier_series.hpp"
#include "core/superellipse/overlap_database.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace sievelab::superellipse {

struct FourierTableModel {
  ShapePair shapes;
  double lambda = 0.0;
  int n = 0;
  FourierSeries h_max, n0x, n0y, n1x, n1y;  // the thesis's five series
  FourierSeries c0x, c0y;                   // onset contact point (for table_contact_linearised)
  int thesis_terms() const;                 // kept terms of the five thesis series
  int total_terms() const;                  // all seven
};

// DFT of each database grid, truncated at lambda (Eq. 7.11, 7.13).
FourierTableModel make_fourier_table(const ShapePair& shapes, const OverlapGrids& database, double lambda);

// Node values of the truncated series (Eq. 7.13), ready for Eq. 7.14 lookups through view().
struct FourierTableGrids {
  OverlapGrids values;              // one grid per parameter
  // The nodes of one symmetry class (fourier_table_lookup.hpp: theta in [0, pi/2], phi in [0, pi)), interleaved
  // per node for FourierTableView: h_max, n0, n1 in `interleaved`, the onset point c0 in `onset`.
  std::vector<double> interleaved;
  std::vector<double> onset;
  FourierTableView view(double length_scale = 1.0) const;
};
FourierTableGrids evaluate_fourier_table(const FourierTableModel& model);

// Mean and worst errors of the table: h_max as |difference| / D (D = circumscribed diameter of particle i),
// normals as angles in degrees.
struct TableErrors {
  double mean_h_over_d = 0.0, max_h_over_d = 0.0;
  double mean_n0_deg = 0.0, max_n0_deg = 0.0;
  double mean_n1_deg = 0.0, max_n1_deg = 0.0;
  int samples = 0;
};

// At the grid nodes, against the database the table was built from (the comparison of thesis Figure 7-8).
TableErrors node_errors(const OverlapGrids& database, const FourierTableGrids& table, const Shape& shape_i);

// At `samples` random (theta, phi) between the nodes (uniform, fixed seed), table (Eq. 7.14) against fresh exact
// solves: the error a simulation sees.
TableErrors random_point_errors(const FourierTableModel& model, const FourierTableGrids& table, int samples,
                                std::uint64_t seed = 12345);

// Angle in degrees between two (not necessarily unit) vectors.
double angle_between_deg(Vec2 p, Vec2 q);

}  // namespace sievelab::superellipse
