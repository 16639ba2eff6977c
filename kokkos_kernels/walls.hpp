#pragma once
// Walls: infinite plane, finite rectangle (face, edges and corners by its closest point), inside of a
// cylinder. Any wall may vibrate sinusoidally along an axis: offset A·sin(2πf(t − t0)) for t ≥ t0; its
// position and velocity at time t enter the contact (chapter 3.2.1).
#include "kokkos_kernels/contact_law.hpp"

namespace sievelab {

enum class WallType : int { Plane = 0, Rectangle = 1, CylinderInside = 2 };

struct Wall {
  int type = 0;
  int material = 0;
  int scene_id = -1;  // −1: touches particles of every scene
  unsigned class_mask = ~0u;  // bit c set: touches particles of class c (a bed floor that fines pass through)
  Vec3 p{0, 0, 0};    // plane: a point; rectangle: centre; cylinder: a point on the axis
  Vec3 n{0, 0, 1};    // plane/rectangle: unit normal (particles on the + side of a plane); cylinder: unit axis
  Vec3 u{1, 0, 0}, w{0, 1, 0};  // rectangle: unit in-plane axes
  double half_u = 0, half_w = 0;  // rectangle half-lengths
  double radius = 0;              // cylinder radius
  double axial_min = -1e300, axial_max = 1e300;  // cylinder extent along n, measured from p
  // vibration
  double amplitude = 0, frequency = 0, start_time = 0;
  Vec3 dir{0, 0, 1};

  KOKKOS_INLINE_FUNCTION bool acts_on(int scene, int cls) const {
    return (scene_id < 0 || scene_id == scene) && ((class_mask >> cls) & 1u) != 0u;
  }
  KOKKOS_INLINE_FUNCTION double phase(double t) const {
    return 2.0 * 3.14159265358979323846 * frequency * (t - start_time);
  }
  KOKKOS_INLINE_FUNCTION Vec3 offset(double t) const {
    if (amplitude == 0.0 || t < start_time) return {0, 0, 0};
    return (amplitude * Kokkos::Experimental::sin(phase(t))) * dir;
  }
  KOKKOS_INLINE_FUNCTION Vec3 velocity(double t) const {
    if (amplitude == 0.0 || t < start_time) return {0, 0, 0};
    return (amplitude * 2.0 * 3.14159265358979323846 * frequency * Kokkos::Experimental::cos(phase(t))) * dir;
  }

  // Overlap δ (> 0 in contact) and the unit normal pointing from the wall to the particle centre c.
  KOKKOS_INLINE_FUNCTION double overlap(Vec3 c, double r, double t, Vec3& normal) const {
    const Vec3 q = c - (p + offset(t));
    if (type == static_cast<int>(WallType::Plane)) {
      normal = n;
      return r - dot(q, n);
    }
    if (type == static_cast<int>(WallType::Rectangle)) {
      double a = dot(q, u), b = dot(q, w);
      a = a < -half_u ? -half_u : (a > half_u ? half_u : a);
      b = b < -half_w ? -half_w : (b > half_w ? half_w : b);
      const Vec3 d = q - (a * u + b * w);  // from the closest point of the plate to the centre
      const double dist = norm(d);
      if (dist >= r) return -1.0;
      normal = dist > 0.0 ? (1.0 / dist) * d : n;
      return r - dist;
    }
    // inside of a cylinder
    const double axial = dot(q, n);
    if (axial < axial_min || axial > axial_max) return -1.0;
    const Vec3 radial = q - axial * n;
    const double rl = norm(radial);
    if (rl <= 0.0) return -1.0;
    normal = (-1.0 / rl) * radial;
    return r + rl - radius;
  }
};

template <bool Friction, bool Rolling, bool Moving>
struct TagWall {};

// Particle–wall forces, one thread per particle, each looping over the (few) walls.
struct WallForceKernel {
  using value_type = double;  // the reduced largest overlap ratio
  VecView x, v, w, force, torque;
  ScalarView w_inv_norm;
  ScalarView radius, mass;
  IntView material, scene, class_id;
  View<Wall*> walls;
  HistoryView hist;  // (particle, wall)
  View<PairCoeffs**> coeffs;  // (particle material, wall material)
  double time = 0, dt = 0;
  int nwalls = 0;

  template <bool Friction, bool Rolling, bool Moving>
  KOKKOS_INLINE_FUNCTION void operator()(TagWall<Friction, Rolling, Moving>, const int i,
                                         double& max_ratio) const {
    const Vec3 xi = load(x, i);
    const double ri = radius(i);
    Vec3 f{0, 0, 0}, t{0, 0, 0};
    bool touched = false;
    for (int k = 0; k < nwalls; ++k) {
      const Wall& wall = walls(k);
      if (!wall.acts_on(scene(i), class_id(i))) continue;
      Vec3 n;
      const double delta = wall.overlap(xi, ri, Moving ? time : -1.0, n);
      if (delta <= 0.0) {
        if (Friction && (hist(i, k, 0) != 0.0 || hist(i, k, 1) != 0.0 || hist(i, k, 2) != 0.0))
          hist(i, k, 0) = hist(i, k, 1) = hist(i, k, 2) = 0.0;
        continue;
      }
      if (delta > max_ratio * 2.0 * ri) max_ratio = delta / (2.0 * ri);
      touched = true;
      const Vec3 vi = load(v, i);  // loaded only for particles that touch a wall
      const Vec3 wi = load(w, i);
      const PairCoeffs c = coeffs(material(i), wall.material);
      const Vec3 vw = Moving ? wall.velocity(time) : Vec3{0, 0, 0};
      const Vec3 vrel = vi - vw - ri * cross(wi, n);
      const double vn = dot(vrel, n);
      const double fn = normal_force(c, ri, mass(i), delta, vn);
      f = f + fn * n;
      if (Friction) {
        Vec3 xs = load(hist, i, k);
        const Vec3 ft = tangential_force(c, fn, delta, n, vrel - vn * n, dt, xs);
        store(hist, i, k, xs);
        f = f + ft;
        t = t - ri * cross(n, ft);
      }
      if (Rolling) t = t + rolling_torque(c, ri, fn, w_inv_norm(i) * wi);
    }
    if (!touched) return;
    add_to(force, i, f);
    add_to(torque, i, t);
  }
};

}  // namespace sievelab
