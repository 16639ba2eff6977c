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
using HistoryView = View<double** [3]>;  // tangential displacement per (particle, wall slot)
// One double in device memory, e.g. where a reduction leaves its result without the host waiting for it.
using DeviceScalar = Kokkos::View<double, MemSpace>;

// A 3-vector of doubles (state, walls, observers) or of floats (the mixed-precision force arithmetic of
// TagPrecision<float>, pair_forces.hpp).
template <class T>
struct Vec3T {
  T x, y, z;
};
using Vec3 = Vec3T<double>;
using Vec3f = Vec3T<float>;

template <class T>
KOKKOS_INLINE_FUNCTION Vec3T<T> operator+(Vec3T<T> a, Vec3T<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
KOKKOS_INLINE_FUNCTION Vec3T<T> operator-(Vec3T<T> a, Vec3T<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
KOKKOS_INLINE_FUNCTION Vec3T<T> operator*(T s, Vec3T<T> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
KOKKOS_INLINE_FUNCTION T dot(Vec3T<T> a, Vec3T<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
KOKKOS_INLINE_FUNCTION Vec3T<T> cross(Vec3T<T> a, Vec3T<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
KOKKOS_INLINE_FUNCTION T norm(Vec3T<T> a) {
  return Kokkos::Experimental::sqrt(dot(a, a));
}
// Conversion between the precisions (identity for double).
template <class To, class From>
KOKKOS_INLINE_FUNCTION Vec3T<To> convert(Vec3T<From> a) {
  return {static_cast<To>(a.x), static_cast<To>(a.y), static_cast<To>(a.z)};
}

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
// Whether history slot (i, s) holds a tangential displacement, and its clearing when a contact ends (written
// only when there is something to forget: most slots out of contact are zero already).
template <class H>
KOKKOS_INLINE_FUNCTION bool history_live(const H& h, int i, int s) {
  return h(i, s, 0) != 0.0 || h(i, s, 1) != 0.0 || h(i, s, 2) != 0.0;
}
template <class H>
KOKKOS_INLINE_FUNCTION void forget_history(const H& h, int i, int s) {
  if (history_live(h, i, s)) h(i, s, 0) = h(i, s, 1) = h(i, s, 2) = 0.0;
}
// The same for entry e of an (entry, 3) history view (the pair history of a neighbour list).
template <class H>
KOKKOS_INLINE_FUNCTION bool history_live(const H& h, int e) {
  return h(e, 0) != 0.0 || h(e, 1) != 0.0 || h(e, 2) != 0.0;
}
template <class H>
KOKKOS_INLINE_FUNCTION void forget_history(const H& h, int e) {
  if (history_live(h, e)) h(e, 0) = h(e, 1) = h(e, 2) = 0.0;
}

}  // namespace sievelab
