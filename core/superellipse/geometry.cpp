#include "core/superellipse/geometry.hpp"

#include <cmath>

namespace sievelab::superellipse {

double area(const Shape& s) {  // Eq. 7.2
  const double g1 = std::tgamma(1.0 + 1.0 / s.eta);
  return 4.0 * s.a * s.b * g1 * g1 / std::tgamma(1.0 + 2.0 / s.eta);
}

double polar_moment(const Shape& s) {  // ORACLES.md closed form
  return 4.0 / 3.0 * s.a * s.b * (s.a * s.a + s.b * s.b) * std::tgamma(1.0 + 1.0 / s.eta) *
         std::tgamma(1.0 + 3.0 / s.eta) / std::tgamma(1.0 + 4.0 / s.eta);
}

namespace {
// Length of one quadrant's polyline through n + 1 points equally spaced in polar angle.
double quadrant_polyline(const Shape& s, int n) {
  const double dt = 0.5 * M_PI / n;
  double length = 0.0;
  double px = s.a, py = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    const double r = polar_radius(s, t);
    const double x = r * std::cos(t), y = r * std::sin(t);
    length += std::hypot(x - px, y - py);
    px = x;
    py = y;
  }
  return length;
}
}  // namespace

double perimeter(const Shape& s) {
  const int n = 1 << 16;
  const double coarse = quadrant_polyline(s, n / 2), fine = quadrant_polyline(s, n);
  return 4.0 * (fine + (fine - coarse) / 3.0);  // symmetric quadrants; Richardson for the 1/N^2 error
}

double circularity(const Shape& s) {  // Eq. 7.17
  const double p = perimeter(s);
  return 4.0 * M_PI * area(s) / (p * p);
}

}  // namespace sievelab::superellipse
