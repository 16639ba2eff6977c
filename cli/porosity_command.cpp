// `sievelab porosity SNAPSHOT.h5`: solid fraction and porosity of a box of a packed bed (OpenVDB
// voxelisation, core/porosity), optionally a profile in slices along an axis; writes a CSV and prints the
// totals. Reads H5MD files of other tools too (positions, radius element or --radius, box group or --box).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/io/atomic_write.hpp"
#include "core/porosity/h5md_spheres.hpp"
#include "core/porosity/monte_carlo.hpp"
#include "core/porosity/porosity_csv.hpp"
#include "core/porosity/voxel_porosity.hpp"

namespace sievelab::cli {

namespace {

struct PorosityArgs {
  std::string snapshot, out, box, profile, group;
  int slices = 0;
  long frame = -1;
  double voxel = 0, voxels_per_radius = 8, radius = 0;
  std::uint64_t monte_carlo = 0;
  double max_voxels = 2.5e8;
  bool no_cross_check = false;
};

porosity::Box parse_box(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("--box: '" + item + "' is not a number (expected xlo,ylo,zlo,xhi,yhi,zhi in metres)");
    }
  }
  if (v.size() != 6) throw InputError("--box: expected 6 numbers xlo,ylo,zlo,xhi,yhi,zhi (got " + std::to_string(v.size()) + ")");
  porosity::Box b{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  if (!b.valid()) throw InputError("--box: hi must exceed lo on every axis (got '" + text + "')");
  return b;
}

void run_porosity(const PorosityArgs& a) {
  porosity::H5mdReadOptions ro;
  ro.group = a.group;
  ro.frame = a.frame;
  if (a.radius != 0) ro.radius = a.radius;
  const porosity::SphereSet spheres = porosity::read_h5md_spheres(a.snapshot, ro);

  porosity::PorosityOptions po;
  if (!a.box.empty()) po.region = parse_box(a.box);
  po.voxel = a.voxel;
  po.voxels_per_radius = a.voxels_per_radius;
  po.levelset_cross_check = !a.no_cross_check;
  po.max_band_voxels = a.max_voxels;
  if (!a.profile.empty()) {
    if (a.profile != "x" && a.profile != "y" && a.profile != "z")
      throw InputError("--profile: expected x, y or z (got '" + a.profile + "')");
    po.profile_axis = a.profile[0] - 'x';
    po.slices = a.slices;
  } else if (a.slices != 0) {
    throw InputError("--slices needs --profile x|y|z");
  }
  const porosity::PorosityResult r = porosity::compute_porosity(spheres, po);
  for (const std::string& w : r.warnings) std::cerr << "sievelab porosity: warning: " << w << "\n";

  std::string out = a.out;
  if (out.empty()) out = (std::filesystem::path(a.snapshot).replace_extension("").string()) + "_porosity.csv";
  write_file_atomic(out, porosity::porosity_csv(r, a.snapshot));

  std::cout.precision(6);
  std::cout << a.snapshot << " (/particles/" << spheres.group << ", step " << spheres.step << ", t = " << spheres.time
            << " s): " << r.spheres << " spheres";
  if (r.periodic_images) std::cout << " (+" << r.periodic_images << " periodic images)";
  std::cout << "\n  box [" << r.region.lo[0] << ", " << r.region.lo[1] << ", " << r.region.lo[2] << "] - [" << r.region.hi[0]
            << ", " << r.region.hi[1] << ", " << r.region.hi[2] << "] m, voxel " << r.voxel << " m (smallest radius "
            << r.min_radius_voxels << " voxels), " << r.active_voxels << " active voxels\n";
  std::cout << "  solid fraction " << r.solid_fraction << ", porosity " << r.porosity << "\n";
  if (r.levelset_volume_solid_fraction >= 0)
    std::cout << "  (OpenVDB levelSetVolume cross-check: solid fraction " << r.levelset_volume_solid_fraction << ")\n";
  if (a.monte_carlo > 0) {
    const porosity::MonteCarloEstimate mc = porosity::monte_carlo_solid_fraction(spheres, r.region, a.monte_carlo);
    std::cout << "  Monte Carlo (" << mc.points << " points): solid fraction " << mc.solid_fraction << " +- "
              << mc.standard_error << "\n";
  }
  std::cout << "  wrote " << out << (r.profile_axis >= 0 ? " (" + std::to_string(r.slices.size()) + " slices)" : "") << "\n";
}

}  // namespace

void add_porosity_command(CLI::App& app) {
  auto a = std::make_shared<PorosityArgs>();
  CLI::App* cmd = app.add_subcommand("porosity", "Solid fraction and porosity of a packed bed (OpenVDB voxelisation)");
  cmd->add_option("snapshot", a->snapshot, "H5MD file (sievelab snapshot or another tool's)")->required();
  cmd->add_option("--box", a->box, "xlo,ylo,zlo,xhi,yhi,zhi in m (default: the file's box)");
  cmd->add_option("--profile", a->profile, "axis of a solid-fraction profile: x, y or z");
  cmd->add_option("--slices", a->slices, "slices of the profile")->check(CLI::PositiveNumber);
  cmd->add_option("--voxel", a->voxel, "voxel size in m (default: smallest radius / --voxels-per-radius)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--voxels-per-radius", a->voxels_per_radius, "default resolution: voxel = smallest radius / this (8; a warning below 5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--radius", a->radius, "radius in m for every particle (files without a radius element)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--group", a->group, "particle group under /particles (default: the only one, or 'all')");
  cmd->add_option("--frame", a->frame, "frame index of time-dependent elements (default -1: the last)");
  cmd->add_option("--out", a->out, "CSV file (default: SNAPSHOT without .h5 + _porosity.csv)");
  cmd->add_option("--monte-carlo", a->monte_carlo, "also estimate the solid fraction from this many random points");
  cmd->add_option("--max-voxels", a->max_voxels, "refuse grids with more narrow-band voxels (2.5e8, about 2 GB)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-cross-check", a->no_cross_check, "skip OpenVDB's levelSetVolume cross-check");
  cmd->callback([a]() { run_porosity(*a); });
}

}  // namespace sievelab::cli
