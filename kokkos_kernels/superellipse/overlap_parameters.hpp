#pragma once
// The overlap parameters of one orientation (theta, phi) in the body frame of particle i (thesis 7.2.3, ODDS):
// h_max (centre distance at the onset of contact), n0 (normal at delta_h = 0) and n1 (normal at delta_h = 5 %),
// computed exactly with the common-normal solver. The Fourier table stores these on a 1-degree grid, and also the
// onset contact point c0 (not in the thesis: it lets the linearised table lookup skip Eq. 7.7).
#include <Kokkos_Macros.hpp>

#include "kokkos_kernels/superellipse/common_normal.hpp"

namespace sievelab::superellipse {

// delta_h = (h_max - L_ij) / h_max at which n1 is taken (thesis: 5 %).
constexpr double kReferenceOverlapRatio = 0.05;

struct OverlapParameters {
  ContactStatus status;
  double h_max;
  Vec2 n0;  // body frame of i
  Vec2 n1;  // body frame of i
  Vec2 c0;  // contact point at the onset (P_i = P_j), body frame of i
  KOKKOS_INLINE_FUNCTION bool ok() const { return status == ContactStatus::converged; }
};

KOKKOS_INLINE_FUNCTION OverlapParameters exact_overlap_parameters(const Shape& si, const Shape& sj, double theta,
                                                                  double phi) {
  OverlapParameters r{ContactStatus::converged, 0.0, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  const OnsetResult onset = onset_contact(si, sj, theta, phi);
  if (!onset.ok()) {
    r.status = onset.status;
    return r;
  }
  r.h_max = onset.h_max;
  r.n0 = onset.normal;
  r.c0 = surface_point_from_normal(si, onset.normal);  // Eq. 7.7
  const Body bi{si, {0.0, 0.0}, 0.0};
  const Body bj{sj, ((1.0 - kReferenceOverlapRatio) * onset.h_max) * unit_from_angle(theta), phi};
  const ContactGeometry g = solve_common_normal(bi, bj);
  if (!g.ok()) {
    r.status = g.status;
    return r;
  }
  r.n1 = g.normal;
  return r;
}

}  // namespace sievelab::superellipse
