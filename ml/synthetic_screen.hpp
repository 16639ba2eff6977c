#pragma once
// A synthetic vibrating screen whose passing follows a known probabilistic law, used to test the process
// models until DEM segment data exist. In a segment a particle of size d makes N attempts and is retained
// with probability Y_d = (1 - p)^N (Eq. 2.13); the single-attempt passage probability for a square aperture
// of edge a, wire diameter w, deck inclined at phi (Subasinghe et al. 1989, stated after Eq. 2.14):
//   p = [(a + w) cos(phi) - w - d] (a - d) / ((a + w)^2 cos(phi)),  0 for d >= a.
// The number of attempts grows with the vibration intensity: N = n_ref * (A f) / (A_ref f_ref).
// Passing of class i in a segment: P_i = I_i (1 - Y_di).
#include <Eigen/Dense>
#include <cstdint>

#include "ml/process_model.hpp"
#include "ml/table.hpp"

namespace sievelab::ml {

struct SyntheticScreen {
  double aperture = 2.6;   // a (mm)
  double wire = 0.5;       // w (mm)
  double attempts_ref = 3.0;  // N per segment at the reference vibration
  double amplitude_ref = 2.0, frequency_ref = 30.0;

  double passage_probability(double d, double inclination_deg) const;
  double attempts(const SegmentConditions& c) const;
  double retained_fraction(double d, const SegmentConditions& c) const;  // Eq. 2.13
  // The exact f_p of this screen.
  PassingFunction passing_function() const;
  // Exact overflow partition of a deck of segments: prod_j Y_d(c_j) per class (P_i depends on I_i only linearly).
  Eigen::VectorXd exact_partition(const Eigen::VectorXd& sizes, const std::vector<SegmentConditions>& segments) const;

  // Segment data: rows of d1..dK, I1..IK, A, f, theta, then P1..PK (rates) and p1..pK (P_i / I_i), with
  // A, f, theta and the I_i drawn uniformly within the given ranges (a seeded sample).
  Table segment_table(const Eigen::VectorXd& sizes, int rows, std::uint64_t seed, double a_min = 1.5, double a_max = 3.0,
                      double f_min = 20, double f_max = 60, double theta_min = 7, double theta_max = 22,
                      double input_min = 10, double input_max = 1000) const;
};
}  // namespace sievelab::ml
