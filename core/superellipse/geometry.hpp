#pragma once
// Host-side integral properties of a superellipse (closed forms with std::tgamma, and the perimeter by quadrature).
#include "kokkos_kernels/superellipse/shape.hpp"

namespace sievelab::superellipse {

// Eq. 7.2: A = 4ab Gamma(1 + 1/eta)^2 / Gamma(1 + 2/eta).
double area(const Shape& s);

// Polar second moment of area J = (4/3) ab (a^2 + b^2) Gamma(1+1/eta) Gamma(1+3/eta) / Gamma(1+4/eta)
// (ORACLES.md; the mass moment I_zz of Eq. 7.3 is rho J).
double polar_moment(const Shape& s);

// Perimeter P: length of the polyline through 2^16 points per quadrant of Eq. 7.1 in polar form, with one
// Richardson step (polyline error ~ 1/N^2).
double perimeter(const Shape& s);

// Eq. 7.17: circularity psi = 4 pi A / P^2 (1 for a circle).
double circularity(const Shape& s);

}  // namespace sievelab::superellipse
