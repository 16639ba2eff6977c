#pragma once
// Minimal 2D vector arithmetic for the superellipse kernels (device-callable, no std::).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

namespace sievelab::superellipse {

struct Vec2 {
  double x;
  double y;
};

KOKKOS_INLINE_FUNCTION Vec2 operator+(Vec2 p, Vec2 q) { return {p.x + q.x, p.y + q.y}; }
KOKKOS_INLINE_FUNCTION Vec2 operator-(Vec2 p, Vec2 q) { return {p.x - q.x, p.y - q.y}; }
KOKKOS_INLINE_FUNCTION Vec2 operator-(Vec2 p) { return {-p.x, -p.y}; }
KOKKOS_INLINE_FUNCTION Vec2 operator*(double s, Vec2 p) { return {s * p.x, s * p.y}; }
KOKKOS_INLINE_FUNCTION double dot(Vec2 p, Vec2 q) { return p.x * q.x + p.y * q.y; }
// z-component of the 3D cross product (p, 0) x (q, 0).
KOKKOS_INLINE_FUNCTION double cross(Vec2 p, Vec2 q) { return p.x * q.y - p.y * q.x; }
// (0, 0, w) x (p, 0): the velocity of a point at offset p on a body spinning at w.
KOKKOS_INLINE_FUNCTION Vec2 spin(double w, Vec2 p) { return {-w * p.y, w * p.x}; }
KOKKOS_INLINE_FUNCTION double norm(Vec2 p) { return Kokkos::Experimental::sqrt(dot(p, p)); }
KOKKOS_INLINE_FUNCTION Vec2 unit_from_angle(double angle) {
  return {Kokkos::Experimental::cos(angle), Kokkos::Experimental::sin(angle)};
}
// Rotation by the angle whose cosine and sine are c and s (body frame -> world frame).
KOKKOS_INLINE_FUNCTION Vec2 rotate(Vec2 p, double c, double s) { return {c * p.x - s * p.y, s * p.x + c * p.y}; }
// Inverse rotation (world frame -> body frame).
KOKKOS_INLINE_FUNCTION Vec2 rotate_back(Vec2 p, double c, double s) { return {c * p.x + s * p.y, -s * p.x + c * p.y}; }

}  // namespace sievelab::superellipse
