#pragma once
// Reads spheres from any H5MD file (https://www.nongnu.org/h5md/h5md.html), sievelab's or another tool's
// (LAMMPS `dump h5md`, ...):
//   positions  /particles/<group>/position: a time-dependent element (group with value (T,N,3), step, time)
//              or a fixed one (dataset (N,3));
//   radii      the element /particles/<group>/radius, time-dependent (value (T,N) or (T,N,1)) or fixed
//              (dataset (N), or a scalar for all), unless a radius is given, which then wins;
//   box        /particles/<group>/box: sievelab's box_lo/box_hi attributes when present, else `edges`
//              (fixed: dataset (3) or diagonal (3,3); time-dependent: value (T,3) or (T,3,3)) from
//              `offset` (same forms; default the origin); its `boundary` attribute gives the periodic axes.
#include <optional>
#include <string>

#include "core/porosity/spheres.hpp"

namespace sievelab::porosity {

struct H5mdReadOptions {
  std::string group;              // empty: the only group under /particles, or "all"
  long frame = -1;                // index into the time-dependent elements; negative counts from the end
  std::optional<double> radius;   // m; used for every particle instead of a radius element
};

// Throws InputError naming the path and the missing or malformed object.
SphereSet read_h5md_spheres(const std::string& path, const H5mdReadOptions& options = {});

}  // namespace sievelab::porosity
