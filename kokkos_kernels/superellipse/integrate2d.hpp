#pragma once
// Velocity Verlet of the 2D superellipse DEM (Eq. 7.15, 7.16 integrated as Eq. 4.1, 4.2): translation in x, y and
// rotation about z, with the particle's orientation theta and its cosine and sine (the body frame every contact of
// the step uses, computed once per particle and step instead of once per contact).
// The state lives in the sphere code's (particle, 3) views (z components stay zero; omega_z and the z torque in
// component 2) so that the sphere neighbour-list kernels apply to it.
#include <Kokkos_Core.hpp>

#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/types.hpp"

namespace sievelab::superellipse {

// Largest squared displacement since the last neighbour build and the number of non-finite rows: the sphere
// integrator's monitor (kokkos_kernels/integrate.hpp).
using Monitor2D = sievelab::StepMonitor;

// Orientation and its frame: theta, cos(theta), sin(theta).
struct Frames2D {
  ScalarView theta, c, s;
  KOKKOS_INLINE_FUNCTION void set(int i, double angle) const {
    theta(i) = angle;
    c(i) = Kokkos::Experimental::cos(angle);
    s(i) = Kokkos::Experimental::sin(angle);
  }
};

// The frames of the current orientations (at the start of a run).
struct SetFrames2DKernel {
  Frames2D frames;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { frames.set(i, frames.theta(i)); }
};

// Half kick with the last forces and torques, drift of the position and of the orientation (with the half-kicked
// omega), the new frame, then zero force and torque for this step's accumulation.
struct KickDrift2DKernel {
  VecView x, v, w, force, torque, x_build;
  ScalarView inv_mass, inv_inertia;
  Frames2D frames;
  double dt, gravity_y;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, Monitor2D& mon) const {
    const double h = 0.5 * dt;
    double d2 = 0.0;
    bool bad = false;
    for (int a = 0; a < 2; ++a) {
      const double va = v(i, a) + h * (force(i, a) * inv_mass(i) + (a == 1 ? gravity_y : 0.0));
      v(i, a) = va;
      const double xa = x(i, a) + dt * va;
      x(i, a) = xa;
      const double da = xa - x_build(i, a);
      d2 += da * da;
      if (!(xa == xa) || !(va == va) || Kokkos::Experimental::fabs(xa) > 1e30) bad = true;
      force(i, a) = 0.0;
    }
    const double wz = w(i, 2) + h * torque(i, 2) * inv_inertia(i);
    w(i, 2) = wz;
    torque(i, 2) = 0.0;
    frames.set(i, frames.theta(i) + dt * wz);
    if (!(wz == wz)) bad = true;
    if (d2 > mon.max_disp2) mon.max_disp2 = d2;
    if (bad) mon.nonfinite += 1;
  }
};

// The second half kick with this step's forces and torques.
struct Kick2DKernel {
  VecView v, w, force, torque;
  ScalarView inv_mass, inv_inertia;
  double dt, gravity_y;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const double h = 0.5 * dt;
    v(i, 0) += h * force(i, 0) * inv_mass(i);
    v(i, 1) += h * (force(i, 1) * inv_mass(i) + gravity_y);
    w(i, 2) += h * torque(i, 2) * inv_inertia(i);
  }
};

}  // namespace sievelab::superellipse
