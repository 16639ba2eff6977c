#include "core/porosity/voxel_porosity.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/ChangeBackground.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/ParticlesToLevelSet.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab::porosity {
namespace {

using openvdb::FloatGrid;

// The particle adaptor ParticlesToLevelSet reads spheres through.
class SphereList {
 public:
  using PosType = openvdb::Vec3R;
  explicit SphereList(const SphereSet& s) : s_(s) {}
  std::size_t size() const { return s_.size(); }
  void getPos(std::size_t n, openvdb::Vec3R& xyz) const {
    const Vec3& c = s_.centre[n];
    xyz = openvdb::Vec3R(c[0], c[1], c[2]);
  }
  void getPosRad(std::size_t n, openvdb::Vec3R& xyz, openvdb::Real& radius) const {
    getPos(n, xyz);
    radius = s_.radius[n];
  }

 private:
  const SphereSet& s_;
};

// Narrow band half-width in voxels: the interface voxels (|phi| < dx/2) and their 6 neighbours for the
// Laplacian lie within 1.5 voxels of the surface.
constexpr float kHalfWidth = 2.0f;

double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

// A value of the grid (voxel or tile) as a world-space cube.
struct Cell {
  Vec3 lo, hi;
};

Cell cell_of(const openvdb::CoordBBox& b, double dx) {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    c.lo[a] = (b.min()[a] - 0.5) * dx;  // voxel centres at integer indices
    c.hi[a] = (b.max()[a] + 0.5) * dx;
  }
  return c;
}

// The solid fraction of a voxel from the signed distances around it (see voxel_porosity.hpp).
float voxel_fraction(const FloatGrid::ConstAccessor& sdf, const openvdb::Coord& ijk, float phi, double dx) {
  const double h = std::clamp(0.5 - phi / dx, 0.0, 1.0);
  if (std::abs(phi) >= 0.5 * dx) return static_cast<float>(h);
  double lap = -6.0 * phi;
  for (int a = 0; a < 3; ++a) {
    openvdb::Coord p = ijk, m = ijk;
    p[a] += 1;
    m[a] -= 1;
    lap += sdf.getValue(p) + sdf.getValue(m);
  }
  lap /= dx * dx;
  return static_cast<float>(h - dx * lap / 24.0);
}

// Fog volume: every stored value of the level set replaced by its solid fraction, background 0.
FloatGrid::Ptr fog_volume(const FloatGrid& sdf) {
  const double dx = sdf.voxelSize()[0];
  FloatGrid::Ptr fog = sdf.deepCopy();
  openvdb::tools::changeBackground(fog->tree(), 0.0f);
  const FloatGrid::ConstAccessor acc = sdf.getConstAccessor();
  for (auto it = fog->tree().beginValueAll(); it; ++it) {
    const openvdb::Coord ijk = it.getCoord();
    const float phi = acc.getValue(ijk);
    it.setValue(it.isVoxelValue() ? voxel_fraction(acc, ijk, phi, dx) : (phi < 0 ? 1.0f : 0.0f));
  }
  fog->setGridClass(openvdb::GRID_FOG_VOLUME);
  return fog;
}

// Integrates the fog over the region, in total and per slice.
void integrate(const FloatGrid& fog, PorosityResult& r) {
  const double dx = fog.voxelSize()[0];
  const Box& box = r.region;
  const int axis = r.profile_axis;
  const std::size_t ns = r.slices.size();
  const double slice_len = ns ? (box.hi[axis] - box.lo[axis]) / static_cast<double>(ns) : 0;
  double total = 0;
  for (auto it = fog.tree().cbeginValueAll(); it; ++it) {
    const float f = *it;
    if (f == 0.0f) continue;
    openvdb::CoordBBox bb;
    it.getBoundingBox(bb);
    const Cell c = cell_of(bb, dx);
    double cross = 1;  // overlap with the box across the other axes
    for (int a = 0; a < 3; ++a)
      if (a != axis) cross *= overlap(c.lo[a], c.hi[a], box.lo[a], box.hi[a]);
    if (cross == 0) continue;
    if (axis < 0) {
      total += f * cross;
      continue;
    }
    const double along = overlap(c.lo[axis], c.hi[axis], box.lo[axis], box.hi[axis]);
    if (along == 0) continue;
    total += f * cross * along;
    const long first = std::max(0L, static_cast<long>(std::floor((c.lo[axis] - box.lo[axis]) / slice_len)));
    const long last = std::min(static_cast<long>(ns) - 1, static_cast<long>(std::floor((c.hi[axis] - box.lo[axis]) / slice_len)));
    for (long s = first; s <= last; ++s) {
      Slice& sl = r.slices[static_cast<std::size_t>(s)];
      sl.solid_volume += f * cross * overlap(c.lo[axis], c.hi[axis], sl.lo, sl.hi);
    }
  }
  r.solid_volume = total;
}

// OpenVDB's levelSetVolume of the level set intersected with a box level set of the region.
double levelset_volume_in_box(const FloatGrid& sdf, const Box& box) {
  FloatGrid::Ptr clipped = sdf.deepCopy();
  const openvdb::math::BBox<openvdb::Vec3s> bb(
      openvdb::Vec3s(static_cast<float>(box.lo[0]), static_cast<float>(box.lo[1]), static_cast<float>(box.lo[2])),
      openvdb::Vec3s(static_cast<float>(box.hi[0]), static_cast<float>(box.hi[1]), static_cast<float>(box.hi[2])));
  FloatGrid::Ptr cube = openvdb::tools::createLevelSetBox<FloatGrid>(bb, sdf.transform(), kHalfWidth);
  openvdb::tools::csgIntersection(*clipped, *cube);
  return openvdb::tools::levelSetVolume(*clipped);
}

void check_input(const SphereSet& s, const PorosityOptions& o, Box& region) {
  if (s.size() == 0) throw InputError("no particles to voxelise");
  region = o.region.valid() ? o.region : s.box;
  if (!o.region.valid() && !(o.region.lo == Vec3{0, 0, 0} && o.region.hi == Vec3{0, 0, 0}))
    throw InputError("the box must have hi > lo on every axis");
  if (!region.valid())
    throw InputError(s.has_box ? "the file's box is empty; give --box" : "the file has no box; give --box");
  if (o.voxel < 0 || !std::isfinite(o.voxel)) throw InputError("the voxel size must be > 0 (got " + std::to_string(o.voxel) + ")");
  if (!(o.voxels_per_radius > 0)) throw InputError("voxels per radius must be > 0 (got " + std::to_string(o.voxels_per_radius) + ")");
  if (o.profile_axis >= 0) {
    if (o.profile_axis > 2) throw InputError("the profile axis must be x, y or z");
    if (o.slices < 1) throw InputError("a profile needs at least 1 slice (got " + std::to_string(o.slices) + ")");
  }
}

}  // namespace

PorosityResult compute_porosity(const SphereSet& spheres, const PorosityOptions& options) {
  PorosityResult r;
  check_input(spheres, options, r.region);
  const SphereSet all = with_periodic_images(spheres);
  r.spheres = spheres.size();
  r.periodic_images = all.size() - spheres.size();
  const double rmin = *std::min_element(spheres.radius.begin(), spheres.radius.end());
  r.voxel = options.voxel > 0 ? options.voxel : rmin / options.voxels_per_radius;
  r.min_radius_voxels = rmin / r.voxel;
  // The narrow band holds about 4 pi (r/dx)^2 * 2 * half-width voxels per sphere (4 bytes each, in the
  // level set and again in the fog volume); refuse grids that would not fit in a few GB of memory.
  double band_voxels = 0;
  for (double radius : all.radius) band_voxels += 4 * M_PI * std::pow(radius / r.voxel, 2) * 2 * kHalfWidth;
  if (band_voxels > options.max_band_voxels) {
    std::ostringstream m;
    m.precision(3);
    m << "voxel size " << r.voxel << " m would need about " << band_voxels << " voxels (" << band_voxels * 8 / 1e9
      << " GB); give a larger --voxel (about " << r.voxel * std::sqrt(band_voxels / options.max_band_voxels)
      << " m fits) or raise the limit";
    throw InputError(m.str());
  }

  openvdb::initialize();
  FloatGrid::Ptr sdf = FloatGrid::create(static_cast<float>(kHalfWidth * r.voxel));
  sdf->setTransform(openvdb::math::Transform::createLinearTransform(r.voxel));
  sdf->setGridClass(openvdb::GRID_LEVEL_SET);
  {
    openvdb::tools::ParticlesToLevelSet<FloatGrid> raster(*sdf);
    raster.rasterizeSpheres(SphereList(all));
    raster.finalize(true);
    r.too_small = raster.getMinCount();
  }
  r.active_voxels = sdf->activeVoxelCount();

  if (r.min_radius_voxels < options.warn_below_voxels_per_radius) {
    std::ostringstream w;
    w.precision(3);
    w << "particles are small for the voxel size: the smallest radius spans " << r.min_radius_voxels
      << " voxels (< " << options.warn_below_voxels_per_radius
      << "); the solid fraction may be off by more than 1 %";
    r.warnings.push_back(w.str());
  }
  if (r.too_small > 0)
    r.warnings.push_back(std::to_string(r.too_small) +
                         " spheres are smaller than 1.5 voxels and were left out of the level set; use a smaller --voxel");

  r.profile_axis = options.profile_axis;
  if (r.profile_axis >= 0) {
    const int a = r.profile_axis;
    const double len = (r.region.hi[a] - r.region.lo[a]) / options.slices;
    double cross = 1;
    for (int b = 0; b < 3; ++b)
      if (b != a) cross *= r.region.hi[b] - r.region.lo[b];
    for (int s = 0; s < options.slices; ++s) {
      Slice sl;
      sl.lo = r.region.lo[a] + s * len;
      sl.hi = s + 1 == options.slices ? r.region.hi[a] : sl.lo + len;
      sl.region_volume = cross * (sl.hi - sl.lo);
      r.slices.push_back(sl);
    }
  }
  integrate(*fog_volume(*sdf), r);
  r.region_volume = r.region.volume();
  r.solid_fraction = r.solid_volume / r.region_volume;
  r.porosity = 1 - r.solid_fraction;
  if (options.levelset_cross_check) r.levelset_volume_solid_fraction = levelset_volume_in_box(*sdf, r.region) / r.region_volume;
  return r;
}

}  // namespace sievelab::porosity
