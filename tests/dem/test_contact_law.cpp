// Unit tests of the force law functions (kokkos_kernels/contact_law.hpp) against the thesis's formulas
// written out here by hand. They run on the host: the functions are KOKKOS_INLINE_FUNCTION.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/contact_law.hpp"

using namespace sievelab;

namespace {
PairCoeffs coeffs(double E, double s, double g, double mus, double mur, DampingLaw law) {
  PairCoeffs c;
  c.e_eff = E / (1 - s * s);
  c.shear_ratio = (2 - s) / (2 * (1 - s));
  c.gamma_n = g;
  c.mu_s = mus;
  c.mu_r = mur;
  c.damping = static_cast<double>(law);
  return c;
}
}  // namespace

TEST(ContactLaw, HertzElasticPartIsEq33) {
  const double E = 1e7, s = 0.3, R = 5e-4, d = 2e-5;
  const PairCoeffs c = coeffs(E, s, 0, 0, 0, DampingLaw::Tsuji);
  const double expected = 2 * E / (3 * (1 - s * s)) * std::sqrt(R) * std::pow(d, 1.5);
  EXPECT_NEAR(normal_force(c, R, 1e-5, d, 0.0), expected, 1e-12 * expected);
}

TEST(ContactLaw, TsujiDampingIsEq33) {
  const double E = 1e7, s = 0.3, R = 5e-4, d = 2e-5, m = 1e-5, g = 0.3, vn = -0.4;
  const PairCoeffs c = coeffs(E, s, g, 0, 0, DampingLaw::Tsuji);
  const double el = 2 * E / (3 * (1 - s * s)) * std::sqrt(R) * std::pow(d, 1.5);
  const double damp = g * std::sqrt(m * 3 * E / (1 - s * s) * std::sqrt(R) * std::sqrt(d)) * vn;
  EXPECT_NEAR(normal_force(c, R, m, d, vn), el - damp, 1e-12 * (el - damp));
}

TEST(ContactLaw, BrilliantovDampingIsEq43) {
  const double E = 1e7, s = 0.3, R = 5e-4, d = 2e-5, g = 2e-4, vn = -0.4;
  const PairCoeffs c = coeffs(E, s, g, 0, 0, DampingLaw::Brilliantov);
  const double el = 2 * E / (3 * (1 - s * s)) * std::sqrt(R) * std::pow(d, 1.5);
  const double damp = g * E / (1 - s * s) * std::sqrt(R) * std::sqrt(d) * vn;
  EXPECT_NEAR(normal_force(c, R, 1.0, d, vn), el - damp, 1e-12 * (el - damp));
}

TEST(ContactLaw, NormalForceIsClampedAtZero) {
  const PairCoeffs c = coeffs(1e7, 0.3, 0.9, 0, 0, DampingLaw::Tsuji);
  EXPECT_EQ(normal_force(c, 5e-4, 1e-5, 1e-8, 10.0), 0.0);  // separating fast: no attraction
}

TEST(ContactLaw, MindlinDeresiewiczEq44BelowAndAtTheLimit) {
  const double s = 0.3, mu = 0.3, fn = 2.0, d = 1e-5;
  const PairCoeffs c = coeffs(1e7, s, 0, mu, 0, DampingLaw::Tsuji);
  const double xi_max = mu * (2 - s) / (2 * (1 - s)) * d;
  const Vec3 n{0, 0, 1};
  // stick: |ξ| = 0.4 ξmax along x after one step of vt·dt from zero
  Vec3 xi{0, 0, 0};
  const double dt = 1e-6;
  Vec3 f = tangential_force(c, fn, d, n, {0.4 * xi_max / dt, 0, 0}, dt, xi);
  const double expected = mu * fn * (1 - std::pow(1 - 0.4, 1.5));
  EXPECT_NEAR(f.x, -expected, 1e-12 * expected);
  EXPECT_NEAR(f.y, 0.0, 1e-15);
  // slide: the spring is capped at ξmax and the force is μs·Fn
  f = tangential_force(c, fn, d, n, {5 * xi_max / dt, 0, 0}, dt, xi);
  EXPECT_NEAR(f.x, -mu * fn, 1e-12);
  EXPECT_NEAR(xi.x, xi_max, 1e-12 * xi_max);
}

// The FP32 law of the mixed-precision pair kernel: Eq. 4.4 to FP32 round-off where FP64 has it, and finite
// for a contact that has just begun in a touching lattice (δ = 1e-23 m, ξ = 1e-16 m: len·ξmax = 1e-39 is
// below FP32's range; the FP64 formula's 1/(len·ξmax) overflowed there and a dense bench run blew up).
TEST(ContactLaw, Fp32TangentialForceIsEq44AndFiniteForAJustBegunContact) {
  const double s = 0.3, mu = 0.3, fn = 2.0, d = 1e-5, dt = 1e-6;
  const PairCoeffs c = coeffs(1e7, s, 0, mu, 0, DampingLaw::Tsuji);
  const double xi_max = mu * (2 - s) / (2 * (1 - s)) * d;
  const Vec3f n{0, 0, 1};
  Vec3f xi{0, 0, 0};
  Vec3f f = tangential_force<float>(c, fn, d, n, {static_cast<float>(0.4 * xi_max / dt), 0, 0}, dt, xi);
  const double expected = mu * fn * (1 - std::pow(1 - 0.4, 1.5));
  EXPECT_NEAR(f.x, -expected, 1e-6 * expected);
  f = tangential_force<float>(c, fn, d, n, {static_cast<float>(5 * xi_max / dt), 0, 0}, dt, xi);
  EXPECT_NEAR(f.x, -mu * fn, 1e-6 * mu * fn);
  for (const float vt : {1e-10f, 1e-30f}) {  // sliding (ξ far above ξmax) and sticking (ξ below it)
    Vec3f tiny{0, 0, 0};
    const Vec3f g = tangential_force<float>(c, 1e-6f, 1e-23f, n, {vt, 0, 0}, 1e-6f, tiny);
    EXPECT_TRUE(std::isfinite(g.x) && std::isfinite(tiny.x)) << "vt = " << vt;
    EXPECT_LE(std::fabs(g.x), mu * 1e-6 * (1 + 1e-6)) << "vt = " << vt;  // |Ft| <= μs·Fn
  }
}

TEST(ContactLaw, HistoryIsRotatedOntoTheTangentPlaneKeepingItsLength) {
  const PairCoeffs c = coeffs(1e7, 0.3, 0, 0.3, 0, DampingLaw::Tsuji);
  Vec3 xi{3e-7, 0, 4e-7};  // has a normal component for n = z
  tangential_force(c, 1.0, 1e-5, {0, 0, 1}, {0, 0, 0}, 1e-6, xi);
  EXPECT_NEAR(xi.z, 0.0, 1e-20);
  EXPECT_NEAR(std::hypot(xi.x, xi.y), 5e-7, 1e-18);
}

TEST(ContactLaw, RollingTorqueIsEq35) {
  const PairCoeffs c = coeffs(1e7, 0.3, 0, 0, 0.01, DampingLaw::Tsuji);
  const Vec3 t = rolling_torque(c, 1e-3, 2.0, {0, 0.6, 0.8});  // ω̂ of ω = (0, 3, 4)
  EXPECT_NEAR(t.y, -0.01 * 1e-3 * 2.0 * 0.6, 1e-18);
  EXPECT_NEAR(t.z, -0.01 * 1e-3 * 2.0 * 0.8, 1e-18);
}
