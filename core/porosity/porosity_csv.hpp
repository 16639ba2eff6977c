#pragma once
// The CSV `sievelab porosity` writes: a header of comment lines with the totals, then one row per slice
// (or a single row for the whole box when there is no profile).
#include <string>

#include "core/porosity/voxel_porosity.hpp"

namespace sievelab::porosity {

std::string porosity_csv(const PorosityResult& r, const std::string& source);

}  // namespace sievelab::porosity
