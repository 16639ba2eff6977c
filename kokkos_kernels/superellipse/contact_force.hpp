#pragma once
// Contact forces and torques between two superellipses in 2D (thesis Table 7-2), device-callable.
// The contact geometry (d_n, normal, contact point) comes from the exact solver or the Fourier table.
//
// Sign convention: `normal` points from i to j and v_ij is the velocity of i relative to j at the contact point,
// v_ij = (v_i + w_i x r_i) - (v_j + w_j x r_j). With it the damping and friction terms of Table 7-2, written with
// a leading minus sign, oppose the relative motion (with v_j - v_i they would feed energy in).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/shape.hpp"
#include "kokkos_kernels/superellipse/vec2.hpp"

namespace sievelab::superellipse {

struct ParticleState2D {
  Shape shape;
  Vec2 position;
  double angle;
  Vec2 velocity;
  double omega;  // angular velocity about z
  double mass;
};

// Material pair (Table 7-3 gives the thesis values: E = 1e7 Pa, nu = 0.29, gamma_n = gamma_t = 0.3,
// mu in {0.05, 0.3, 0.5}, mu_r = 0.005).
struct PairMaterial {
  double youngs_i, poisson_i;
  double youngs_j, poisson_j;
  double gamma_n;  // normal damping coefficient (dimensionless)
  double gamma_t;  // tangential damping coefficient (dimensionless)
  double mu;       // sliding friction
  double mu_r;     // rolling friction (length-free: multiplies |r_ij|)
};

struct ContactForce2D {
  Vec2 force_i;           // total force on i (on j: -force_i)
  double torque_i;        // z torque on i: r_i x F + rolling friction
  double torque_j;        // z torque on j: r_j x (-F) + rolling friction
  double elastic_normal;  // |F_cn|, for coordination numbers and stress
};

// Eq. 7.8 / Table 7-2 note: composite modulus E_c = ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)^-1.
KOKKOS_INLINE_FUNCTION double composite_modulus(const PairMaterial& m) {
  return 1.0 / ((1.0 - m.poisson_i * m.poisson_i) / m.youngs_i + (1.0 - m.poisson_j * m.poisson_j) / m.youngs_j);
}

// The constants of a pair type's contacts (shapes and material), computed once per run, not per contact.
struct PairConstants {
  double Ec;         // Eq. 7.8: composite modulus
  double Rm;         // 1/R_m = 1/R_i + 1/R_j, R the circumscribed radii (Table 7-2 note)
  double sqrt_Rm;
  double xi_factor;  // xi_t,max / d_n = mu (2 - nu) / (2 (1 - nu)) (Mindlin-Deresiewicz, Eq. 4.4), nu the mean
};

KOKKOS_INLINE_FUNCTION PairConstants pair_constants(const PairMaterial& m, double Ri, double Rj) {
  const double nu = 0.5 * (m.poisson_i + m.poisson_j);
  const double Rm = Ri * Rj / (Ri + Rj);
  return {composite_modulus(m), Rm, Kokkos::Experimental::sqrt(Rm), m.mu * (2.0 - nu) / (2.0 * (1.0 - nu))};
}

// Table 7-2. `tangential_displacement` is the contact's history xi_t along t = z x n (scalar in 2D, so it is
// projected on the current tangent plane by construction); it is advanced by (v_ij . t) dt, clamped at xi_t,max,
// and reset to zero when the particles separate or the geometry is not valid.
KOKKOS_INLINE_FUNCTION ContactForce2D contact_force(const ParticleState2D& i, const ParticleState2D& j,
                                                    const ContactGeometry& g, const PairMaterial& m,
                                                    const PairConstants& k, double dt,
                                                    double& tangential_displacement) {
  ContactForce2D f{{0.0, 0.0}, 0.0, 0.0, 0.0};
  if (!g.ok() || !(g.depth > 0.0)) {
    tangential_displacement = 0.0;
    return f;
  }
  const double dn = g.depth;
  const Vec2 n = g.normal;
  const Vec2 t{-n.y, n.x};
  const double Ec = k.Ec;
  const double Rm = k.Rm;
  const double mij = i.mass * j.mass / (i.mass + j.mass);
  const Vec2 ri = g.point - i.position, rj = g.point - j.position;
  const Vec2 vij = (i.velocity + spin(i.omega, ri)) - (j.velocity + spin(j.omega, rj));
  const double vn = dot(vij, n), vt = dot(vij, t);

  // Normal elastic force F_cn = -(4/3) E_c sqrt(R_m) d_n^(3/2) n.
  const double fcn = 4.0 / 3.0 * Ec * k.sqrt_Rm * dn * Kokkos::Experimental::sqrt(dn);
  // Normal damping force F_dn = -gamma_n (8 E_c sqrt(R_m d_n) m_ij)^(1/2) (v_ij . n) n.
  const double fdn = -m.gamma_n * Kokkos::Experimental::sqrt(8.0 * Ec * Kokkos::Experimental::sqrt(Rm * dn) * mij) * vn;
  double fn = -fcn + fdn;  // along n; a repulsive force on i points along -n
  if (fn > 0.0) fn = 0.0;  // no attraction (the damping may not pull the particles together)

  // Tangential: xi_t,max = mu (2 - nu)/(2 (1 - nu)) d_n (Mindlin-Deresiewicz, Eq. 4.4), nu the pair's mean.
  const double xi_max = k.xi_factor * dn;
  double xi = tangential_displacement + vt * dt;
  double ft = 0.0;
  if (xi_max > 0.0) {
    if (xi > xi_max) xi = xi_max;
    if (xi < -xi_max) xi = -xi_max;
    const double ratio = Kokkos::Experimental::fabs(xi) / xi_max;
    const double one_minus = 1.0 - ratio;
    // Tangential elastic force F_ct = -mu |F_cn| [1 - (1 - min(xi, xi_max)/xi_max)^(3/2)] t_hat, t_hat = sign(xi) t.
    const double fct =
        -m.mu * fcn * (1.0 - one_minus * Kokkos::Experimental::sqrt(one_minus)) * (xi < 0.0 ? -1.0 : 1.0);
    // Tangential damping F_dt = -gamma_t (6 mu m_ij |F_cn| sqrt(1 - min(xi, xi_max)/xi_max) / xi_max)^(1/2) (v_ij.t) t.
    const double fdt =
        -m.gamma_t *
        Kokkos::Experimental::sqrt(6.0 * m.mu * mij * fcn * Kokkos::Experimental::sqrt(one_minus) / xi_max) * vt;
    ft = fct + fdt;
  } else {
    xi = 0.0;  // frictionless
  }
  tangential_displacement = xi;

  f.force_i = fn * n + ft * t;
  f.elastic_normal = fcn;
  // Torque by contact forces T_ij = r_ij x (F_n + F_t); on j the reaction acts at the same point.
  f.torque_i = cross(ri, f.force_i);
  f.torque_j = cross(rj, -f.force_i);
  // Torque by rolling friction T_r = -mu_r |r_ij| |F_cn| omega_hat.
  const double wi_hat = i.omega > 0.0 ? 1.0 : (i.omega < 0.0 ? -1.0 : 0.0);
  const double wj_hat = j.omega > 0.0 ? 1.0 : (j.omega < 0.0 ? -1.0 : 0.0);
  f.torque_i += -m.mu_r * norm(ri) * fcn * wi_hat;
  f.torque_j += -m.mu_r * norm(rj) * fcn * wj_hat;
  return f;
}

// The same with the constants computed here (tests, one-off evaluations).
KOKKOS_INLINE_FUNCTION ContactForce2D contact_force(const ParticleState2D& i, const ParticleState2D& j,
                                                    const ContactGeometry& g, const PairMaterial& m, double dt,
                                                    double& tangential_displacement) {
  return contact_force(i, j, g, m, pair_constants(m, circumscribed_radius(i.shape), circumscribed_radius(j.shape)),
                       dt, tangential_displacement);
}

}  // namespace sievelab::superellipse
