// Superellipse geometry (Eq. 7.1-7.7, 7.17, ORACLES.md) against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/superellipse/geometry.hpp"
#include "kokkos_kernels/superellipse/fast_math.hpp"
#include "kokkos_kernels/superellipse/shape.hpp"
#include "support_reference.hpp"

namespace se = sievelab::superellipse;

// ORACLES.md lists A and J to 6 decimals, so 1e-6 is the reference's own resolution.
TEST(SuperellipseGeometry, AreaAndPolarMomentMatchOracles) {
  const se::Shape e2{1.0, 0.5, 2.0}, e4{1.0, 0.5, 4.0};
  EXPECT_NEAR(se::area(e2), 1.570796, 1e-6);
  EXPECT_NEAR(se::polar_moment(e2), 0.490874, 1e-6);
  EXPECT_NEAR(se::area(e4), 1.854075, 1e-6);
  EXPECT_NEAR(se::polar_moment(e4), 0.694200, 1e-6);
}

// Ellipse perimeter by the Gauss-Kummer series pi (a+b) sum_n binom(1/2, n)^2 h^n, h = ((a-b)/(a+b))^2,
// summed to machine precision; the polyline with a Richardson step is accurate to ~1e-10 relative.
TEST(SuperellipseGeometry, PerimeterOfEllipseMatchesGaussKummerSeries) {
  for (double alpha : {1.0, 2.0, 5.0}) {
    const double a = 1.0, b = 1.0 / alpha, h = std::pow((a - b) / (a + b), 2);
    double sum = 0.0, coef = 1.0, hn = 1.0;
    for (int n = 0; n < 400; ++n) {
      sum += coef * coef * hn;
      coef *= (0.5 - n) / (n + 1.0);  // binom(1/2, n+1) from binom(1/2, n)
      hn *= h;
    }
    const double exact = M_PI * (a + b) * sum;
    EXPECT_NEAR(se::perimeter(se::make_shape(2.0, alpha)), exact, 1e-9 * exact) << "alpha = " << alpha;
  }
}

// Eq. 7.17: psi = 1 for a circle. eta = 1 (the limit of the family) is a rhombus of perimeter 4 sqrt(a^2 + b^2),
// which the polyline represents exactly. For eta = 4 the perimeter is checked against an independent
// discretisation: 2e6 chords of the parametric curve of Eq. 7.5 (accurate to ~1e-8 here).
TEST(SuperellipseGeometry, PerimeterAndCircularityClosedForms) {
  EXPECT_NEAR(se::circularity(se::make_shape(2.0, 1.0)), 1.0, 1e-9);
  EXPECT_NEAR(se::perimeter({1.0, 0.5, 1.0}), 4.0 * std::sqrt(1.25), 1e-12);
  const se::Shape s = se::make_shape(4.0, 2.0);
  const int n = 2000000;
  double chords = 0.0;
  se::Vec2 prev = se::parametric_point(s, 0.0);
  for (int k = 1; k <= n; ++k) {
    const se::Vec2 p = se::parametric_point(s, 0.5 * M_PI * k / n);
    chords += std::hypot(p.x - prev.x, p.y - prev.y);
    prev = p;
  }
  EXPECT_NEAR(se::perimeter(s), 4.0 * chords, 1e-7);
  EXPECT_NEAR(se::circularity(s), 4.0 * M_PI * se::area(s) / (16.0 * chords * chords), 1e-7);
}

// Eq. 7.5-7.7: the point found from a normal lies on the surface (Eq. 7.1) and the gradient there (Eq. 7.4,
// computed here directly from |x/a|^eta + |y/b|^eta) is parallel to that normal. Rounding of pow: 1e-12.
TEST(SuperellipseGeometry, SurfacePointFromNormalHasThatNormal) {
  for (double eta : {1.2, 1.5, 2.0, 3.0, 10.0}) {
    const se::Shape s = se::make_shape(eta, 2.5, 1.3);
    for (int k = 0; k < 72; ++k) {
      const double beta = 0.0873 * k + 0.01;
      const se::Vec2 n{std::cos(beta), std::sin(beta)};
      const se::Vec2 p = se::surface_point_from_normal(s, n);
      EXPECT_NEAR(se::implicit_function(s, p), 0.0, 1e-12);
      const double gx = eta / s.a * std::pow(std::fabs(p.x / s.a), eta - 1) * (p.x < 0 ? -1 : 1);
      const double gy = eta / s.b * std::pow(std::fabs(p.y / s.b), eta - 1) * (p.y < 0 ? -1 : 1);
      const double g = std::hypot(gx, gy);
      EXPECT_NEAR(gx / g, n.x, 1e-9) << "eta " << eta << " beta " << beta;
      EXPECT_NEAR(gy / g, n.y, 1e-9) << "eta " << eta << " beta " << beta;
      // Support function against the closed form of ORACLES.md.
      EXPECT_NEAR(se::support_function(s, n), se::reference::support({s.a, s.b, eta}, 0.0, n.x, n.y), 1e-12);
    }
  }
}

// Eq. 7.5 and 7.6 agree with each other: the parametric normal is the normalised gradient at the parametric point.
TEST(SuperellipseGeometry, ParametricPointAndNormalAreConsistent) {
  const se::Shape s{1.0, 0.4, 2.7};
  for (int k = 0; k < 36; ++k) {
    const double varphi = 0.17 * k + 0.05;
    const se::Vec2 p = se::parametric_point(s, varphi);
    EXPECT_NEAR(se::implicit_function(s, p), 0.0, 1e-12);
    const se::Vec2 n = se::parametric_normal(s, varphi);
    const se::Vec2 q = se::surface_point_from_normal(s, n);  // Eq. 7.7 inverts Eq. 7.6
    EXPECT_NEAR(q.x, p.x, 1e-12);
    EXPECT_NEAR(q.y, p.y, 1e-12);
  }
}

// Radius of curvature of an ellipse at the vertices: b^2/a at (a, 0) and a^2/b at (0, b); a circle: its radius.
TEST(SuperellipseGeometry, RadiusOfCurvatureOfEllipseVertices) {
  const se::Shape e{2.0, 0.5, 2.0};
  EXPECT_NEAR(se::radius_of_curvature(e, {2.0, 0.0}), 0.125, 1e-12);
  EXPECT_NEAR(se::radius_of_curvature(e, {0.0, 0.5}), 8.0, 1e-12);
  const se::Shape c{1.5, 1.5, 2.0};
  const se::Vec2 p = se::parametric_point(c, 0.7);
  EXPECT_NEAR(se::radius_of_curvature(c, p), 1.5, 1e-12);
}

// Circumscribed radius: a for eta <= 2; for eta > 2 the maximum of the polar radius, found here by a dense scan
// (1e5 angles: the maximum is quadratic in the angle, so the scan is accurate to ~1e-9).
TEST(SuperellipseGeometry, CircumscribedRadius) {
  EXPECT_DOUBLE_EQ(se::circumscribed_radius(se::make_shape(1.5, 2.0)), 1.0);
  EXPECT_NEAR(se::circumscribed_radius(se::make_shape(4.0, 1.0)), std::pow(0.5, -0.25), 1e-12);
  for (double eta : {2.5, 3.0, 8.0}) {
    const se::Shape s = se::make_shape(eta, 2.5);
    double best = 0.0;
    for (int k = 0; k <= 100000; ++k) best = std::max(best, se::polar_radius(s, 0.5 * M_PI * k / 100000));
    EXPECT_NEAR(se::circumscribed_radius(s), best, 1e-8) << "eta " << eta;
  }
}

// fast_math.hpp: the table lookup's atan2 (Cephes rational form) against the library's over all quadrants, the axes
// and tiny arguments; x^y = exp2(y log2 x) against pow for the exponents of Eq. 7.7 (relative error about |y log2 x| units in the
// last place: 2e-14 at x = 1e-12, y = 5).
TEST(SuperellipseGeometry, FastAtan2AndPowMatchTheLibrary) {
  double worst = 0.0;
  for (int a = 0; a < 400; ++a)
    for (int r = 0; r < 50; ++r) {
      const double angle = -M_PI + 2 * M_PI * (a + 0.37) / 400, len = std::pow(10.0, -8.0 + 0.3 * r);
      const double y = len * std::sin(angle), x = len * std::cos(angle);
      worst = std::max(worst, std::fabs(se::fast_atan2(y, x) - std::atan2(y, x)));
    }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(se::fast_atan2(0.0, 1.0), 0.0);
  EXPECT_NEAR(se::fast_atan2(1.0, 0.0), M_PI / 2, 1e-16);
  EXPECT_NEAR(se::fast_atan2(-1.0, -1.0), -0.75 * M_PI, 1e-15);
  EXPECT_EQ(se::fast_atan2(0.0, 0.0), 0.0);
  for (double eta : {1.2, 1.5, 2.5, 3.0, 10.0})
    for (double x : {1e-12, 0.01, 0.3, 1.0, 2.0}) {
      EXPECT_NEAR(se::pow_nonnegative(x, 1.0 / (eta - 1.0)) / std::pow(x, 1.0 / (eta - 1.0)), 1.0, 1e-13);
      EXPECT_NEAR(se::pow_nonnegative(x, -1.0 / eta) / std::pow(x, -1.0 / eta), 1.0, 1e-13);
    }
  EXPECT_EQ(se::pow_nonnegative(0.0, 0.5), 0.0);
  EXPECT_EQ(se::pow_nonnegative(1e-310, 0.5), 0.0);  // below the normal range
}

// The written-out ln and e^z (fast_math.hpp, fdlibm's reductions and polynomials, each documented within one unit
// in the last place) against the library, allowing two units (the library's own rounding): ln over 1e-300..1e300
// and densely over [1/2, 2], where its value passes through 0; e^z over its whole range [-708, 709].
TEST(SuperellipseGeometry, FastLogAndExpMatchTheLibraryWithinTwoUlp) {
  constexpr double eps = 2.220446049250313e-16;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> decade(-300.0, 300.0), near_one(0.5, 2.0), exponent(-708.0, 709.0);
  double worst_log = 0.0, worst_exp = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double x = k % 2 ? std::pow(10.0, decade(rng)) : near_one(rng);
    const double ref = std::log(x);
    if (ref != 0.0) worst_log = std::max(worst_log, std::fabs(se::fast_log(x) - ref) / (std::fabs(ref) * eps));
    const double z = exponent(rng), e = std::exp(z);
    worst_exp = std::max(worst_exp, std::fabs(se::fast_exp(z) - e) / (e * eps));
  }
  EXPECT_LE(worst_log, 2.0);
  EXPECT_LE(worst_exp, 2.0);
  EXPECT_EQ(se::fast_log(1.0), 0.0);
  EXPECT_EQ(se::fast_exp(0.0), 1.0);
  EXPECT_EQ(se::fast_exp(-709.0), 0.0);
}
