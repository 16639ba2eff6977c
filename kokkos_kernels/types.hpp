#pragma once
// Views, execution space and small 3-vector helpers shared by all kernels.
#include <Kokkos_Core.hpp>

namespace sievelab {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using DeviceType = Kokkos::Device<ExecSpace, MemSpace>;

template <class T>
using View = Kokkos::View<T, DeviceType>;

using VecView = View<double* [3]>;   // x, v, ω, F, T (structure of arrays per component on GPUs)
using ScalarView = View<double*>;
using IntView = View<int*>;
using HistoryView = View<double** [3]>;  // tangential displacement per (particle, slot)
// One double in device memory, e.g. where a reduction leaves its result without the host waiting for it.
using DeviceScalar = Kokkos::View<double, MemSpace>;

struct Vec3 {
  double x, y, z;
};

KOKKOS_INLINE_FUNCTION Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
KOKKOS_INLINE_FUNCTION double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
KOKKOS_INLINE_FUNCTION Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
KOKKOS_INLINE_FUNCTION double norm(Vec3 a) { return Kokkos::Experimental::sqrt(dot(a, a)); }

// A solid sphere: moment of inertia I = 2/5 m R², kinetic energy ½ m v² + ½ I ω².
KOKKOS_INLINE_FUNCTION double sphere_inertia(double m, double r) { return 0.4 * m * r * r; }
KOKKOS_INLINE_FUNCTION double sphere_kinetic_energy(double m, double inertia, Vec3 v, Vec3 w) {
  return 0.5 * m * dot(v, v) + 0.5 * inertia * dot(w, w);
}

template <class V>
KOKKOS_INLINE_FUNCTION Vec3 load(const V& v, int i) {
  return {v(i, 0), v(i, 1), v(i, 2)};
}
template <class V>
KOKKOS_INLINE_FUNCTION void store(const V& v, int i, Vec3 a) {
  v(i, 0) = a.x;
  v(i, 1) = a.y;
  v(i, 2) = a.z;
}

template <class V>
KOKKOS_INLINE_FUNCTION void add_to(const V& v, int i, Vec3 a) {
  v(i, 0) += a.x;
  v(i, 1) += a.y;
  v(i, 2) += a.z;
}
// Rows of a (particle, slot, 3) history view.
template <class H>
KOKKOS_INLINE_FUNCTION Vec3 load(const H& h, int i, int s) {
  return {h(i, s, 0), h(i, s, 1), h(i, s, 2)};
}
template <class H>
KOKKOS_INLINE_FUNCTION void store(const H& h, int i, int s, Vec3 a) {
  h(i, s, 0) = a.x;
  h(i, s, 1) = a.y;
  h(i, s, 2) = a.z;
}

}  // namespace sievelab
