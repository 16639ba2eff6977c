#pragma once
// Walls: infinite plane, finite rectangle (face, edges and corners by its closest point), inside of a
// cylinder, and the perforated screen deck (core/screen/deck_geometry.hpp). Any wall may vibrate
// sinusoidally: offset A·sin(2πf(t − t0))·dir + A2·sin(2πf(t − t0) + φ2)·dir2 for t ≥ t0 (chapter 3.2.1:
// a bed floor along z; chapter 4.2.1.2: a deck "sinusoidal, both along y and z"); its position and
// velocity at time t enter the contact.
//
// A wall has `nslots()` contact slots, each with its own overlap, normal and tangential history: one for
// the smooth walls; five for a deck, since a sphere can touch several features of it at once (a sphere
// wider than an aperture rests on its four rims):
//   slot 0     the top or bottom face where the centre lies over solid plate, or the plate's ends
//   slots 1–4  where the centre lies over an aperture: the solid on each of its four sides, by its
//              closest point, which is on an aperture wall (the sphere is level with the plate) or on a
//              rim edge (above or below it), so edge contacts get the edge's normal
#include "core/screen/deck_geometry.hpp"
#include "kokkos_kernels/contact_law.hpp"

namespace sievelab {

enum class WallType : int { Plane = 0, Rectangle = 1, CylinderInside = 2, Deck = 3 };
constexpr int kMaxWallSlots = 5;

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
  DeckGeometry deck;              // deck (its origin is relative to p, which holds the world origin)
  int slot = 0;                   // first tangential-history column of this wall (set by the Simulation)
  // vibration
  double amplitude = 0, frequency = 0, start_time = 0;
  Vec3 dir{0, 0, 1};
  double amplitude2 = 0, phase2 = 0;  // second component: amplitude (m) and phase lead (rad) along dir2
  Vec3 dir2{0, 0, 1};

  KOKKOS_INLINE_FUNCTION int nslots() const { return type == static_cast<int>(WallType::Deck) ? kMaxWallSlots : 1; }
  KOKKOS_INLINE_FUNCTION bool vibrates() const { return amplitude > 0.0 || amplitude2 > 0.0; }

  KOKKOS_INLINE_FUNCTION bool acts_on(int scene, int cls) const {
    return (scene_id < 0 || scene_id == scene) && ((class_mask >> cls) & 1u) != 0u;
  }
  KOKKOS_INLINE_FUNCTION double phase(double t) const {
    return 2.0 * 3.14159265358979323846 * frequency * (t - start_time);
  }
  KOKKOS_INLINE_FUNCTION Vec3 offset(double t) const {
    if (!vibrates() || t < start_time) return {0, 0, 0};
    const Vec3 one = (amplitude * Kokkos::Experimental::sin(phase(t))) * dir;
    if (amplitude2 == 0.0) return one;
    return one + (amplitude2 * Kokkos::Experimental::sin(phase(t) + phase2)) * dir2;
  }
  KOKKOS_INLINE_FUNCTION Vec3 velocity(double t) const {
    if (!vibrates() || t < start_time) return {0, 0, 0};
    const double omega = 2.0 * 3.14159265358979323846 * frequency;
    const Vec3 one = (amplitude * omega * Kokkos::Experimental::cos(phase(t))) * dir;
    if (amplitude2 == 0.0) return one;
    return one + (amplitude2 * omega * Kokkos::Experimental::cos(phase(t) + phase2)) * dir2;
  }

  // The farthest this wall's vibration takes it from rest (m).
  KOKKOS_INLINE_FUNCTION double max_offset() const {
    return Kokkos::Experimental::fabs(amplitude) + Kokkos::Experimental::fabs(amplitude2);
  }
  // Whether a sphere of radius r at c may touch this wall once it has moved by up to `margin` and the wall
  // by up to max_offset() from rest. Conservative, from distances at rest (each changes by no more than the
  // displacements): plane and rectangle by their exact distance; a cylinder by its radial distance within its
  // axial extent grown by the same reach; a deck by the slab of its plate (its apertures are ignored).
  KOKKOS_INLINE_FUNCTION bool may_touch(Vec3 c, double r, double margin) const {
    const double slack = margin + max_offset();
    const double reach = r + slack;
    const Vec3 q = c - p;
    if (type == static_cast<int>(WallType::Deck)) {
      double a, s, h;
      deck.to_local(q.x, q.y, q.z, a, s, h);
      return h < reach && h > -deck.thickness - reach;
    }
    if (type == static_cast<int>(WallType::CylinderInside)) {
      const double axial = dot(q, n);
      if (axial < axial_min - slack || axial > axial_max + slack) return false;
      return reach + norm(q - axial * n) - radius > 0.0;
    }
    Vec3 normal{0, 0, 0};
    return overlap_displaced(c, reach, Vec3{0, 0, 0}, normal) > 0.0;
  }

  // Overlaps δ[k] (> 0 in contact) and unit normals n[k] (from the wall towards the centre c) of the
  // nslots() contact slots; a slot not in contact gets δ <= 0.
  KOKKOS_INLINE_FUNCTION void contacts(Vec3 c, double r, double t, double* delta, Vec3* normal) const {
    contacts_displaced(c, r, offset(t), delta, normal);
  }
  // The same with the wall displaced by `off` (its offset at the current time, computed once per step).
  KOKKOS_INLINE_FUNCTION void contacts_displaced(Vec3 c, double r, Vec3 off, double* delta, Vec3* normal) const {
    if (type == static_cast<int>(WallType::Deck)) {
      deck_contacts(c - (p + off), r, delta, normal);
      return;
    }
    delta[0] = overlap_displaced(c, r, off, normal[0]);
  }

  // The largest overlap of any slot (and its normal): what overlap limits and contact counts look at.
  KOKKOS_INLINE_FUNCTION double max_overlap(Vec3 c, double r, double t, Vec3& normal) const {
    double delta[kMaxWallSlots] = {-1.0, -1.0, -1.0, -1.0, -1.0};
    Vec3 n[kMaxWallSlots] = {};
    contacts(c, r, t, delta, n);
    int best = 0;
    for (int k = 1; k < nslots(); ++k)
      if (delta[k] > delta[best]) best = k;
    normal = n[best];
    return delta[best];
  }

  // Smooth walls (one slot): overlap δ (> 0 in contact) and the unit normal from the wall to the centre c.
  KOKKOS_INLINE_FUNCTION double overlap(Vec3 c, double r, double t, Vec3& normal) const {
    return overlap_displaced(c, r, offset(t), normal);
  }
  KOKKOS_INLINE_FUNCTION double overlap_displaced(Vec3 c, double r, Vec3 off, Vec3& normal) const {
    const Vec3 q = c - (p + off);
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

  // Deck slots for a centre at q from the deck's (moving) origin; see the comment at the top.
  KOKKOS_INLINE_FUNCTION void deck_contacts(Vec3 q, double r, double* delta, Vec3* normal) const {
    for (int k = 0; k < kMaxWallSlots; ++k) delta[k] = -1.0, normal[k] = {0, 0, 0};
    const DeckGeometry& g = deck;
    double a, s, h;
    g.to_local(q.x, q.y, q.z, a, s, h);
    if (h > r || h < -g.thickness - r) return;  // clear of the plate (most particles: bed and flight)
    const double hc = h < -g.thickness ? -g.thickness : (h > 0.0 ? 0.0 : h);  // h clamped to the plate
    const double dh = h - hc;
    double a_lo = 0, s_lo = 0;
    if (s < 0.0 || s > g.length) {  // beyond an end: the closest point of the plate's end face and edges
      const double ds = s < 0.0 ? s : s - g.length;
      set_deck_slot(0, 0.0, ds, dh, r, delta, normal);
    } else if (!g.aperture_at(a, s, a_lo, s_lo)) {  // over solid plate: the nearer face
      if (h >= -0.5 * g.thickness) {
        delta[0] = r - h;
        normal[0] = local_to_world(0.0, 0.0, 1.0);
      } else {
        delta[0] = r - (-g.thickness - h);
        normal[0] = local_to_world(0.0, 0.0, -1.0);
      }
    } else {  // over an aperture: the solid beyond each of its four sides
      set_deck_slot(1, a - a_lo, 0.0, dh, r, delta, normal);
      set_deck_slot(2, a - (a_lo + g.aperture_a), 0.0, dh, r, delta, normal);
      set_deck_slot(3, 0.0, s - s_lo, dh, r, delta, normal);
      set_deck_slot(4, 0.0, s - (s_lo + g.aperture_s), dh, r, delta, normal);
    }
  }
  // Slot k from the local vector (da, ds, dh) from the closest point of the plate to the centre.
  KOKKOS_INLINE_FUNCTION void set_deck_slot(int k, double da, double ds, double dh, double r, double* delta,
                                            Vec3* normal) const {
    const double dist = Kokkos::Experimental::sqrt(da * da + ds * ds + dh * dh);
    if (!(dist < r) || dist <= 0.0) return;
    delta[k] = r - dist;
    normal[k] = local_to_world(da / dist, ds / dist, dh / dist);
  }
  KOKKOS_INLINE_FUNCTION Vec3 local_to_world(double a, double s, double h) const {
    Vec3 v;
    deck.to_world(a, s, h, v.x, v.y, v.z);
    return v;
  }
};

template <bool Friction, bool Rolling, bool Moving>
struct TagWall {};

// A wall's displacement and velocity at the current time: the same for every particle, so computed once
// per step by a small kernel (sin and cos per particle and wall otherwise dominate a screen's step).
struct WallMotion {
  Vec3 offset{0, 0, 0}, velocity{0, 0, 0};
};

inline void compute_wall_motion(const View<Wall*>& walls, const View<WallMotion*>& motion, int nwalls, double t) {
  Kokkos::parallel_for(
      "sievelab::wall_motion", Kokkos::RangePolicy<ExecSpace>(0, nwalls),
      KOKKOS_LAMBDA(int k) { motion(k) = {walls(k).offset(t), walls(k).velocity(t)}; });
}

// The walls that act on each scene, in index order (compressed rows: those of scene s are
// scene_walls(start(s)) .. scene_walls(start(s + 1) − 1)): a particle loops over its own scene's walls
// and the shared ones (scene_id −1), not over the walls of every scene of a batch.
struct SceneWalls {
  View<int*> start;  // nscenes + 1
  View<int*> walls;
};

// The rows that may touch a wall before their scene's next neighbour rebuild (Wall::may_touch from their
// build positions, with the rebuild threshold skin/2 as the margin), in row order: the wall kernel visits
// only these. Every other row is certainly out of contact with every wall until then, so its wall history
// is cleared here, as the wall kernel would have cleared it on its next visit: the forces are the same, bit
// for bit, as a kernel over every row (tests/dem/test_wall_rows.cpp). Writes them into `out` (np entries at
// least) and returns how many.
inline int find_wall_rows(const VecView& x_build, const ScalarView& radius, const IntView& scene,
                          const IntView& class_id, const View<Wall*>& walls, const SceneWalls& scene_walls,
                          const HistoryView& hist, double margin, int np, const IntView& out) {
  const int slots = static_cast<int>(hist.extent(1));
  int n = 0;
  Kokkos::parallel_scan(
      "sievelab::wall_rows", Kokkos::RangePolicy<ExecSpace>(0, np),
      KOKKOS_LAMBDA(const int i, int& offset, const bool final) {
        const Vec3 c = load(x_build, i);
        const int si = scene(i), ci = class_id(i);
        bool near = false;
        for (int e = scene_walls.start(si); e < scene_walls.start(si + 1) && !near; ++e) {
          const Wall& wall = walls(scene_walls.walls(e));
          near = wall.acts_on(si, ci) && wall.may_touch(c, radius(i), margin);
        }
        if (near) {
          if (final) out(offset) = i;
          ++offset;
        } else if (final) {
          for (int k = 0; k < slots; ++k) forget_history(hist, i, k);
        }
      },
      n);
  return n;
}

// Particle–wall forces, one thread per row of `rows` (find_wall_rows), each looping over the (few) walls of
// its scene.
struct WallForceKernel {
  using value_type = double;  // the reduced largest overlap ratio
  IntView rows;  // the rows visited: those that may touch a wall
  VecView x, v, w, force, torque;
  ScalarView w_inv_norm;
  ScalarView radius, mass;
  IntView material, scene, class_id;
  View<Wall*> walls;
  View<WallMotion*> motion;  // of every wall at `time` (compute_wall_motion)
  SceneWalls scene_walls;
  HistoryView hist;  // (particle, wall slot)
  View<PairCoeffs**> coeffs;  // (particle material, wall material)
  double dt = 0;
  ScalarView scene_ratio;  // as in PairForceKernel: raised by overlaps past `limit`
  double limit = 1e300;

  template <bool Friction, bool Rolling, bool Moving>
  KOKKOS_INLINE_FUNCTION void operator()(TagWall<Friction, Rolling, Moving>, const int k_row,
                                         double& max_ratio) const {
    const int i = rows(k_row);
    const Vec3 xi = load(x, i);
    const double ri = radius(i);
    Vec3 f{0, 0, 0}, t{0, 0, 0};
    bool touched = false;
    const int si = scene(i);
    for (int e = scene_walls.start(si); e < scene_walls.start(si + 1); ++e) {
      const int k = scene_walls.walls(e);
      const Wall& wall = walls(k);
      if (!wall.acts_on(si, class_id(i))) continue;
      const Vec3 off = !Moving ? Vec3{0, 0, 0} : motion(k).offset;
      if (wall.type != static_cast<int>(WallType::Deck)) {
        // one slot: the overlap directly, no slot arrays (most walls; the common case of every step)
        Vec3 n{0, 0, 0};
        const double delta = wall.overlap_displaced(xi, ri, off, n);
        slot_contact<Friction, Rolling, Moving>(i, k, wall, wall.slot, delta, n, ri, f, t, touched, max_ratio);
        continue;
      }
      double deltas[kMaxWallSlots];
      Vec3 normals[kMaxWallSlots];
      wall.contacts_displaced(xi, ri, off, deltas, normals);
      for (int slot = 0; slot < kMaxWallSlots; ++slot)
        slot_contact<Friction, Rolling, Moving>(i, k, wall, wall.slot + slot, deltas[slot], normals[slot], ri, f, t, touched,
                                                max_ratio);
    }
    if (!touched) return;
    add_to(force, i, f);
    add_to(torque, i, t);
  }

  // The force and torque of one contact slot (history column hs) of wall k on particle i, added to f and t;
  // a slot out of contact forgets its history.
  template <bool Friction, bool Rolling, bool Moving>
  KOKKOS_INLINE_FUNCTION void slot_contact(int i, int k, const Wall& wall, int hs, double delta, Vec3 n, double ri,
                                           Vec3& f, Vec3& t, bool& touched, double& max_ratio) const {
    if (delta <= 0.0) {
      if (Friction) forget_history(hist, i, hs);
      return;
    }
    if (delta > max_ratio * 2.0 * ri) max_ratio = delta / (2.0 * ri);
    if (delta > limit * 2.0 * ri) Kokkos::atomic_fetch_max(&scene_ratio(scene(i)), delta / (2.0 * ri));
    touched = true;
    const Vec3 vi = load(v, i);  // loaded only for particles that touch a wall
    const Vec3 wi = load(w, i);
    const PairCoeffs c = coeffs(material(i), wall.material);
    const Vec3 vw = !Moving ? Vec3{0, 0, 0} : motion(k).velocity;
    const Vec3 vrel = vi - vw - ri * cross(wi, n);
    const double vn = dot(vrel, n);
    const double fn = normal_force(c, ri, mass(i), delta, vn);
    f = f + fn * n;
    if (Friction) {
      Vec3 xs = load(hist, i, hs);
      const Vec3 ft = tangential_force(c, fn, delta, n, vrel - vn * n, dt, xs);
      store(hist, i, hs, xs);
      f = f + ft;
      t = t - ri * cross(n, ft);
    }
    if (Rolling) t = t + rolling_torque(c, ri, fn, w_inv_norm(i) * wi);
  }
};

}  // namespace sievelab
