#pragma once
// Independent, derivative-free reference for the superellipse contact tests (ORACLES.md, superellipse section).
// It shares no code with the library: its own support function h(n) = (|a n'x|^q + |b n'y|^q)^(1/q), q = eta/(eta-1),
// a dense scan of the normal angle and golden-section refinement of the best bracket.
#include <cmath>

namespace sievelab::superellipse::reference {

struct RefShape {
  double a, b, eta;
};

// Support function of a shape rotated by `angle`, in world direction (nx, ny).
inline double support(const RefShape& s, double angle, double nx, double ny) {
  const double c = std::cos(angle), sn = std::sin(angle);
  const double bx = c * nx + sn * ny, by = -sn * nx + c * ny;  // direction in the body frame
  const double q = s.eta / (s.eta - 1.0);
  return std::pow(std::pow(std::fabs(s.a * bx), q) + std::pow(std::fabs(s.b * by), q), 1.0 / q);
}

struct RefMinimum {
  double value;
  double beta;
};

// Minimum of f over beta in [lo, hi]: `samples` equally spaced values, then golden section around the best.
template <class F>
RefMinimum minimise(F f, double lo, double hi, int samples = 4000) {
  const double h = (hi - lo) / samples;
  int best = 0;
  double fbest = f(lo);
  for (int k = 1; k <= samples; ++k) {
    const double v = f(lo + h * k);
    if (v < fbest) {
      fbest = v;
      best = k;
    }
  }
  double a = lo + h * (best - 1), b = lo + h * (best + 1);
  const double g = 0.5 * (3.0 - std::sqrt(5.0));
  double x1 = a + g * (b - a), x2 = b - g * (b - a), f1 = f(x1), f2 = f(x2);
  while (b - a > 1e-11) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = a + g * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = b - g * (b - a);
      f2 = f(x2);
    }
  }
  const double x = 0.5 * (a + b);
  const double fx = f(x);
  return fx < fbest ? RefMinimum{fx, x} : RefMinimum{fbest, lo + h * best};
}

// ORACLES.md: h_max = min over n with n.u > 0 of [h_i(n) + h_j(-n)] / (n.u); i at angle 0, j at angle phi.
inline RefMinimum onset(const RefShape& si, const RefShape& sj, double theta, double phi) {
  auto f = [&](double beta) {
    const double nx = std::cos(beta), ny = std::sin(beta);
    return (support(si, 0.0, nx, ny) + support(sj, phi, -nx, -ny)) / std::cos(beta - theta);
  };
  const double half = 0.5 * M_PI - 1e-9;
  return minimise(f, theta - half, theta + half);
}

// Overlap along n minimised over all normals: min_beta h_i(n) + h_j(-n) - n.(x_j - x_i) (penetration depth
// when positive, minus the gap when negative), and the overlap function itself for checking a solver's normal.
inline double overlap_along(const RefShape& si, double ai, const RefShape& sj, double aj, double lx, double ly,
                            double beta) {
  const double nx = std::cos(beta), ny = std::sin(beta);
  return support(si, ai, nx, ny) + support(sj, aj, -nx, -ny) - (nx * lx + ny * ly);
}
inline RefMinimum penetration(const RefShape& si, double ai, const RefShape& sj, double aj, double lx, double ly) {
  auto f = [&](double beta) { return overlap_along(si, ai, sj, aj, lx, ly, beta); };
  return minimise(f, -M_PI, M_PI, 8000);
}

}  // namespace sievelab::superellipse::reference
