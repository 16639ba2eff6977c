#pragma once
// Random non-overlapping insertion of spheres in a region (RegionSpec, core/scene/scene_spec.hpp): random
// sequential addition on a uniform hash grid, largest spheres first, deterministic for a given seed.
#include <array>
#include <cstdint>
#include <vector>

#include "core/scene/scene_spec.hpp"

namespace sievelab {

struct Sphere {
  std::array<double, 3> x{0, 0, 0};  // centre, m
  double r = 0;                      // radius, m
};

// The simulation box and its periodic axes ([domain] of the scene).
struct DomainBounds {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
};

// Random tries for one sphere before generate_positions gives up.
constexpr int kInsertionMaxAttempts = 2000;
// Highest packing fraction (sphere volume over free region volume) generate_positions tries at all: random
// sequential addition of equal spheres jams near 0.38, so anything above this cannot succeed. With
// kInsertionMaxAttempts tries a sphere, fills stall around 0.28–0.30 (20000 equal spheres, measured), so
// requests between that and this limit fail after trying (in about 0.1 s) with the count placed; size
// regions for 0.25 or less and let the particles settle.
constexpr double kInsertionMaxPackingFraction = 0.45;

// The z a region with above_top is measured from: the top of the particles present (max z + r), or the
// domain's lo z when there are none.
double insertion_top_base(const std::vector<Sphere>& existing, const DomainBounds& domain);

// Centres for spheres of the given radii inside `region`, not overlapping each other nor `existing`
// (|xi − xj| >= (ri + rj)(1 + 1e-9)), deterministic for a given seed (std::mt19937_64, with its own
// conversion to [0, 1), so no standard library distribution is involved). Returned in the order of `radii`.
//
// A centre lies at least r inside every face of the region (box: x_lo..x_hi, y_lo..y_hi, z_lo..z_hi;
// cylinder: the disc of `radius` about (cx, cy), z_lo..z_hi), except along a periodic axis of the domain
// that a box region spans from domain lo to domain hi: there the centre is anywhere in [lo, hi) and
// overlaps are checked with the minimum image. Along every periodic axis, overlaps with existing spheres
// are checked across the boundary as well. With region.above_top the region's z bounds are measured from
// `region_top_base` (pass insertion_top_base(existing, domain)).
//
// Throws InputError naming region.where (file:line: key), before trying anything, when the region is
// malformed or not inside the domain, a radius is not > 0, a particle's diameter does not fit the region
// in some dimension, or the spheres' total volume exceeds kInsertionMaxPackingFraction of the region's
// volume less that of the existing spheres whose centres lie in it; and, while placing, when a sphere
// finds no free place in kInsertionMaxAttempts random tries (saying how many were placed).
std::vector<std::array<double, 3>> generate_positions(const RegionSpec& region, const std::vector<double>& radii,
                                                      const std::vector<Sphere>& existing,
                                                      const DomainBounds& domain, std::uint64_t seed,
                                                      double region_top_base = 0);

}  // namespace sievelab
