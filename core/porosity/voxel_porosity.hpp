#pragma once
// Solid fraction and porosity of a box of a packed bed, by voxelising the spheres into an OpenVDB level
// set (tools::ParticlesToLevelSet; union of the spheres, so overlaps count once) and integrating a fog
// volume made from it:
//   each voxel's solid fraction is the smeared Heaviside H = clamp(1/2 - phi/dx, 0, 1) of its signed
//   distance phi, less the curvature term dx*lap(phi)/24 on the interface voxels (|phi| < dx/2). That term
//   removes the O(dx^2/R^2) bias of the smeared Heaviside: with A(phi) ~ A0 (1 + kappa phi) the bias is
//   A0 kappa * int phi (H_eps - H) dphi = A0 kappa dx^2/24 (kappa = lap(phi), the sum of the principal
//   curvatures of the surface). Voxels are clipped against the box by their exact overlap, so the box
//   faces (walls) need not fall on voxel faces. Slices along an axis integrate the same fog volume.
// OpenVDB's own tools::levelSetVolume of the level set intersected with the box (tools::csgIntersection)
// is reported alongside as a cross-check; it carries the O(dx^2/R^2) bias (about +2.7 % at 5 voxels per
// radius for a single sphere).
// Where two spheres touch, a voxel cut by both surfaces counts as about half solid, so contacts lose volume:
// a simple-cubic lattice comes out up to 1.3 % low at 5 voxels per radius, 0.6 % at 8 and 0.3 % at 10
// (docs/rendering.md, bench/results/porosity_convergence.json). Hence the default of 8 voxels per radius,
// and a warning below 5.
#include <string>
#include <vector>

#include "core/porosity/spheres.hpp"

namespace sievelab::porosity {

struct PorosityOptions {
  Box region;                          // the box measured; invalid (the default): the spheres' box
  double voxel = 0;                    // m; 0: the smallest radius / voxels_per_radius
  double voxels_per_radius = 8;        // default resolution (voxel = smallest radius / this)
  double warn_below_voxels_per_radius = 5;  // warn when the smallest radius spans fewer voxels
  int profile_axis = -1;               // 0, 1, 2 for x, y, z; -1: no profile
  int slices = 0;                      // slices of the profile
  bool levelset_cross_check = true;    // also compute OpenVDB's levelSetVolume of the clipped level set
  double max_band_voxels = 2.5e8;      // refuse finer grids (about 2 GB for the level set and the fog volume)
};

struct Slice {
  double lo = 0, hi = 0;          // m, along the profile axis
  double region_volume = 0;       // m^3
  double solid_volume = 0;        // m^3
  double solid_fraction() const { return region_volume > 0 ? solid_volume / region_volume : 0; }
};

struct PorosityResult {
  Box region;
  double voxel = 0;                  // m
  double min_radius_voxels = 0;      // smallest radius over the voxel size
  std::size_t spheres = 0;           // read from the file
  std::size_t periodic_images = 0;   // added across periodic faces
  std::size_t too_small = 0;         // spheres OpenVDB skipped (radius < 1.5 voxels)
  std::size_t active_voxels = 0;
  double region_volume = 0, solid_volume = 0;  // m^3
  double solid_fraction = 0, porosity = 0;
  double levelset_volume_solid_fraction = -1;  // OpenVDB levelSetVolume cross-check; -1: not computed
  int profile_axis = -1;
  std::vector<Slice> slices;
  std::vector<std::string> warnings;
};

// Throws InputError for an empty set, a non-positive voxel, no region (neither given nor in the file), a
// region with hi <= lo, a bad profile request, or a voxel so small that the grid would not fit in memory.
PorosityResult compute_porosity(const SphereSet& spheres, const PorosityOptions& options);

}  // namespace sievelab::porosity
