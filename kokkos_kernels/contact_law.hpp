#pragma once
// The contact force law of the thesis, written once for particle-particle and particle-wall contacts.
//   normal:      Eq. 3.3 (Tsuji-type damping, dimensionless γn) or Eq. 4.3 (Brilliantov-type, γn in s)
//   tangential:  Eq. 4.4 (Mindlin–Deresiewicz, ξs,max = μs(2−σ)/(2(1−σ))·ξn), history ξ per contact
//   rolling:     Eq. 3.5 (M_r = −μr·R·|Fn|·ω̂)
// A wall is a particle of infinite radius and mass: R̄ = R_i, m* = m_i (chapter 3.2.1).
#include <type_traits>

#include "kokkos_kernels/types.hpp"

namespace sievelab {

enum class DampingLaw : int { Tsuji = 0, Brilliantov = 1 };

// Coefficients of one material pair, precomputed on the host (core/materials.cpp).
struct PairCoeffs {
  double e_eff = 0;        // E/(1−σ²) of the pair (for identical materials exactly the thesis's E/(1−σ²))
  double shear_ratio = 0;  // (2−σ)/(2(1−σ)), Eq. 4.4
  double gamma_n = 0;      // Eq. 3.3: dimensionless; Eq. 4.3: seconds
  double mu_s = 0;         // sliding friction
  double mu_r = 0;         // rolling friction (dimensionless, multiplies R_i, Eq. 3.5)
  double damping = 0;      // DampingLaw, as a double: the chunked pair kernel gathers it with the other fields

  // Every field (Simulation: one pair table for all materials lets the chunked kernel read it once)
  bool operator==(const PairCoeffs& o) const {
    return e_eff == o.e_eff && shear_ratio == o.shear_ratio && gamma_n == o.gamma_n && mu_s == o.mu_s &&
           mu_r == o.mu_r && damping == o.damping;
  }
};

// Hertz constant K in F = K·δ^1.5 (Eq. 3.3 / 4.3): K = 2E√R̄ / (3(1−σ²)).
KOKKOS_INLINE_FUNCTION double hertz_constant(const PairCoeffs& c, double r_eff) {
  return (2.0 / 3.0) * c.e_eff * Kokkos::Experimental::sqrt(r_eff);
}

// The laws below are written without branches: each case is computed and the taken one selected with `?:`
// on a comparison (no short-circuit `&&`/`||`, no bool locals), so that GCC vectorises a loop over contacts
// (the chunked pair kernel of pair_forces_chunked.hpp, 8 contacts per AVX-512 instruction) and a GPU thread
// takes no divergent path. The taken path does the same arithmetic, in the same order, as the branched form
// it replaced: results are bit for bit the same (checked by the pair-kernel test that compares the two
// kernels).

// Magnitude of the normal force along n (positive = repulsive), clamped at zero.
// delta > 0 overlap, vn = (v_i − v_j)·n with n pointing from j to i (negative while approaching).
// Real = double everywhere except the mixed-precision pair kernel (Real = float, pair_forces.hpp).
// (Forced inline, as tangential_force and pair_contact: the chunked kernel's loop is vectorised only with
// the whole law inlined into it, and GCC's inliner gives up on it once it has several instantiations.)
template <class Real>
KOKKOS_FORCEINLINE_FUNCTION Real normal_force(const PairCoeffs& c, Real r_eff, Real m_eff, Real delta, Real vn) {
  const Real e_eff = static_cast<Real>(c.e_eff);
  const Real gamma_n = static_cast<Real>(c.gamma_n);
  // √R̄·δ^½ = √(R̄δ): one square root serves the elastic term and both damping laws
  const Real sqrt_rd = Kokkos::Experimental::sqrt(r_eff * delta);
  const Real elastic = Real(2.0 / 3.0) * e_eff * delta * sqrt_rd;  // K δ^1.5
  // Eq. 3.3: γn·(m*·(3E/(1−σ²))·√R̄·δ^½)^½·(V·n)
  const Real tsuji = gamma_n * Kokkos::Experimental::sqrt(m_eff * Real(3.0) * e_eff * sqrt_rd) * vn;
  // Eq. 4.3: γn·(E/(1−σ²))·√R̄·√δ·(V·n)
  const Real brilliantov = gamma_n * e_eff * sqrt_rd * vn;
  const Real fn = elastic - (c.damping == static_cast<double>(DampingLaw::Tsuji) ? tsuji : brilliantov);
  return fn > Real(0) ? fn : Real(0);
}

// Elastic energy stored in a Hertz contact, ∫K δ^1.5 dδ = (2/5) K δ^2.5 (energy observer).
KOKKOS_INLINE_FUNCTION double hertz_energy(const PairCoeffs& c, double r_eff, double delta) {
  return 0.4 * hertz_constant(c, r_eff) * delta * delta * Kokkos::Experimental::sqrt(delta);
}

// a where the mask is not 0, else b, per component. Masks are 0 or 1 of the arithmetic's own type: GCC 12
// does not vectorise a loop with bool or int masks among doubles ("no vectype").
template <class Real>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<Real> select(Real mask, Vec3T<Real> a, Vec3T<Real> b) {
  return {mask != Real(0) ? a.x : b.x, mask != Real(0) ? a.y : b.y, mask != Real(0) ? a.z : b.z};
}

// Tangential force of Eq. 4.4 from the tangential displacement ξ (history), updated in place:
// ξ is first rotated onto the current tangent plane (magnitude kept), then advanced by vt·dt, and capped at
// ξs,max when sliding. Returns the force on particle i.
template <class Real>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<Real> tangential_force(const PairCoeffs& c, Real fn, Real delta, Vec3T<Real> n,
                                                    Vec3T<Real> vt, Real dt, Vec3T<Real>& xi) {
  // rotate the stored displacement onto the tangent plane, keeping its length (a zero ξ stays zero)
  const Real len0_2 = dot(xi, xi);
  const Real xn = dot(xi, n);
  const Real len1_2 = len0_2 - xn * xn;
  // scale by (1 − q)^−½, q = ξn²/|ξ|²: the series to q² is exact to round-off for the q < 1e-4 of normal
  // rotation between steps; a large rotation takes the square root
  const Real q = xn * xn / (len0_2 > Real(0) ? len0_2 : Real(1));
  const Real series = Real(1) + q * (Real(0.5) + Real(0.375) * q);
  const Real exact = Kokkos::Experimental::sqrt(len0_2 / (len1_2 > Real(0) ? len1_2 : Real(1)));
  const Real scale = q < Real(1e-4) ? series : (len1_2 > Real(0) ? exact : Real(1));
  xi = select(len0_2 > Real(0) ? Real(1) : Real(0), scale * (xi - xn * n), xi);
  xi = xi + dt * vt;
  const Real xi_len2 = dot(xi, xi);
  const Real mu_s = static_cast<Real>(c.mu_s);
  const Real xi_max = mu_s * static_cast<Real>(c.shear_ratio) * delta;  // Eq. 4.4
  // no force without a displacement, a friction limit and a normal force
  // (a count, not a chain of conditions: GCC turns the chain into bool logic that it cannot vectorise)
  const Real missing = (xi_len2 > Real(0) ? Real(0) : Real(1)) + (xi_max > Real(0) ? Real(0) : Real(1)) +
                       (fn > Real(0) ? Real(0) : Real(1));
  const Real live = missing == Real(0) ? Real(1) : Real(0);
  const Real len = Kokkos::Experimental::sqrt(xi_len2);
  // sliding: the spring does not stretch beyond ξs,max and |Ft| = μs·Fn
  const Real slide = len >= xi_max ? Real(1) : Real(0);
  Vec3T<Real> dir, stick;
  if constexpr (!std::is_same<Real, double>::value) {
    // FP32: the FP64 path's 1/(len·ξmax) overflows for a contact that has just begun (δ ~ 1e-20 m in a
    // touching lattice puts len·ξmax below 1e-38), so the quotients 1/len and len/ξmax are taken apart
    const Real inv_len = Real(1) / len;
    dir = inv_len * xi;
    Real one_minus = Real(1) - len / xi_max;
    one_minus = one_minus < Real(0) ? Real(0) : one_minus;
    const Real magnitude = mu_s * fn * (Real(1) - one_minus * Kokkos::Experimental::sqrt(one_minus));
    stick = (-magnitude * inv_len) * xi;
  } else {
    const Real inv = Real(1) / (len * xi_max);  // one division: 1/len = ξmax·inv, len/ξmax = len²·inv
    dir = (xi_max * inv) * xi;
    // 1 − |ξ|/ξmax, at least 0: just below sliding, rounding can put len²·inv above 1 although len < ξmax (in
    // FP32 a negative value under the square root gave NaN)
    Real one_minus = Real(1) - xi_len2 * inv;
    one_minus = one_minus < Real(0) ? Real(0) : one_minus;
    const Real magnitude = mu_s * fn * (Real(1) - one_minus * Kokkos::Experimental::sqrt(one_minus));
    stick = (-magnitude * xi_max * inv) * xi;
  }
  xi = select(live * slide, xi_max * dir, xi);
  return select(live, select(slide, (-mu_s * fn) * dir, stick), Vec3T<Real>{Real(0), Real(0), Real(0)});
}

// Rolling resistance torque of Eq. 3.5 on a particle of radius r, from its unit angular velocity ω̂
// (ω·(1/|ω|), zero when the particle does not spin; the kick-drift kernel keeps 1/|ω| per particle).
template <class Real>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<Real> rolling_torque(const PairCoeffs& c, Real r, Real fn, Vec3T<Real> w_hat) {
  return (-static_cast<Real>(c.mu_r) * r * fn) * w_hat;
}

}  // namespace sievelab
