// Porosity by voxelisation (issue 7 section 3): a single sphere's volume and the simple-cubic solid
// fraction pi/6 within 1 %, a random packing against an independent Monte Carlo estimate within 1 %,
// profiles that add up to the total, box clipping, periodic images, the coarse-voxel warning.
#include <gtest/gtest.h>

#include <cmath>

#include "core/porosity/monte_carlo.hpp"
#include "core/porosity/voxel_porosity.hpp"
#include "tests/common/error_message.hpp"
#include "tests/porosity/sphere_sets.hpp"

namespace sievelab {
namespace {

using porosity::Box;
using porosity::compute_porosity;
using porosity::PorosityOptions;
using porosity::SphereSet;

SphereSet one_sphere(const porosity::Vec3& c, double r, double box_half) {
  SphereSet s;
  s.centre = {c};
  s.radius = {r};
  s.box = {{c[0] - box_half, c[1] - box_half, c[2] - box_half}, {c[0] + box_half, c[1] + box_half, c[2] + box_half}};
  s.has_box = true;
  return s;
}

TEST(VoxelPorosity, SingleSphereVolumeWithinOnePercentAtFiveVoxelsPerRadius) {
  // Off-lattice centres so that the sphere does not sit symmetrically on the voxel grid.
  for (const porosity::Vec3 c : {porosity::Vec3{0.0123, -0.0456, 0.0789}, porosity::Vec3{0.31, 0.2, -0.17}}) {
    const double r = 0.0117 / 2;
    PorosityOptions o;
    o.voxels_per_radius = 5;  // the coarsest resolution without a warning
    const porosity::PorosityResult res = compute_porosity(one_sphere(c, r, 2 * r), o);
    EXPECT_NEAR(res.voxel, r / 5, 1e-15);
    const double exact = 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(res.solid_volume / exact, 1.0, 0.01) << "centre " << c[0] << "," << c[1] << "," << c[2];
    EXPECT_TRUE(res.warnings.empty());
  }
}

TEST(VoxelPorosity, SimpleCubicLatticeIsPiOverSixWithinOnePercentAtTheDefaultVoxel) {
  // Lattice on the voxel grid (centres on voxel centres, contact points on voxel centres: the worst case
  // for the contacts) and off it.
  for (const porosity::Vec3 lo : {porosity::Vec3{0, 0, 0}, porosity::Vec3{0.00137, -0.0021, 0.0005}}) {
    const SphereSet s = test::simple_cubic(4, 0.01, lo);
    const porosity::PorosityResult res = compute_porosity(s, PorosityOptions{});
    EXPECT_NEAR(res.voxel, 0.005 / 8, 1e-15);
    EXPECT_NEAR(res.solid_fraction / (M_PI / 6), 1.0, 0.01) << "lattice at " << lo[0];
    EXPECT_NEAR(res.porosity, 1 - res.solid_fraction, 1e-15);
    // OpenVDB's levelSetVolume is computed as a cross-check; it lies within a few per cent.
    EXPECT_NEAR(res.levelset_volume_solid_fraction / (M_PI / 6), 1.0, 0.05);
  }
}

TEST(VoxelPorosity, RandomPackingMatchesMonteCarloWithinOnePercent) {
  const SphereSet s = test::random_packing(0.05, 0.003, 0.006, 3000, 7);
  ASSERT_GT(s.size(), 50u);
  // A box inside the periodic cell, crossing no face, and one equal to the cell (periodic images needed).
  for (const Box& box : {Box{{0.004, 0.011, 0.002}, {0.043, 0.049, 0.037}}, s.box}) {
    PorosityOptions o;
    o.region = box;
    o.levelset_cross_check = false;
    const porosity::PorosityResult res = compute_porosity(s, o);
    const porosity::MonteCarloEstimate mc = porosity::monte_carlo_solid_fraction(s, box, 2'000'000, 11);
    ASSERT_GT(mc.solid_fraction, 0.15);
    EXPECT_LT(mc.standard_error / mc.solid_fraction, 0.003);  // the reference itself is good to 0.3 %
    EXPECT_NEAR(res.solid_fraction / mc.solid_fraction, 1.0, 0.01) << "MC " << mc.solid_fraction;
  }
}

TEST(VoxelPorosity, ProfileSlicesAddUpAndSeeALayer) {
  // Two lattice layers (z in [0, 2a]) in a box twice as tall: the lower half pi/6, the upper half empty.
  const double a = 0.01;
  SphereSet s = test::simple_cubic(2, a, {0, 0, 0});
  s.box.hi[2] = 4 * a;
  PorosityOptions o;
  o.profile_axis = 2;
  o.slices = 4;
  const porosity::PorosityResult res = compute_porosity(s, o);
  ASSERT_EQ(res.slices.size(), 4u);
  double sum = 0, region = 0;
  for (const porosity::Slice& sl : res.slices) {
    sum += sl.solid_volume;
    region += sl.region_volume;
  }
  EXPECT_NEAR(sum / res.solid_volume, 1.0, 1e-9);
  EXPECT_NEAR(region, s.box.volume(), 1e-15);
  EXPECT_NEAR(res.slices[0].solid_fraction() / (M_PI / 6), 1.0, 0.015);
  EXPECT_NEAR(res.slices[1].solid_fraction() / (M_PI / 6), 1.0, 0.015);
  // The interface is smeared over one voxel, so a little of the spheres' tops shows above z = 2a.
  EXPECT_LT(res.slices[2].solid_fraction(), 5e-3);
  EXPECT_EQ(res.slices[3].solid_fraction(), 0.0);
  EXPECT_NEAR(res.solid_fraction / (M_PI / 12), 1.0, 0.01);
}

TEST(VoxelPorosity, BoxClipsASphereInHalf) {
  const double r = 0.005;
  SphereSet s = one_sphere({0.0101, 0.0203, 0.0307}, r, 2 * r);
  PorosityOptions o;
  o.region = s.box;
  o.region.hi[2] = 0.0307;  // the plane through the centre, between voxel faces
  o.levelset_cross_check = false;
  const porosity::PorosityResult res = compute_porosity(s, o);
  EXPECT_NEAR(res.solid_volume / (2.0 / 3.0 * M_PI * r * r * r), 1.0, 0.01);
}

TEST(VoxelPorosity, PeriodicImagesCompleteASphereCrossingAFace) {
  const double r = 0.004;
  SphereSet s;
  s.box = {{0, 0, 0}, {0.02, 0.02, 0.02}};
  s.has_box = true;
  s.centre = {{0.0005, 0.019, 0.01}};  // sticks out through x = 0 and y = 0.02
  s.radius = {r};
  s.periodic = {true, true, false};
  PorosityOptions o;
  o.levelset_cross_check = false;
  const porosity::PorosityResult periodic = compute_porosity(s, o);
  EXPECT_EQ(periodic.periodic_images, 3u);
  EXPECT_NEAR(periodic.solid_volume / (4.0 / 3.0 * M_PI * r * r * r), 1.0, 0.01);
  s.periodic = {false, false, false};
  const porosity::PorosityResult walls = compute_porosity(s, o);
  EXPECT_EQ(walls.periodic_images, 0u);
  EXPECT_LT(walls.solid_volume, 0.5 * periodic.solid_volume);
}

TEST(VoxelPorosity, WarnsWhenTheVoxelIsTooCoarse) {
  const double r = 0.005;
  PorosityOptions o;
  o.voxel = r / 2;
  o.levelset_cross_check = false;
  const porosity::PorosityResult res = compute_porosity(one_sphere({0, 0, 0}, r, 2 * r), o);
  ASSERT_EQ(res.warnings.size(), 1u);
  EXPECT_NE(res.warnings[0].find("2 voxels"), std::string::npos) << res.warnings[0];
}

TEST(VoxelPorosity, BadInputIsAnError) {
  SphereSet s = one_sphere({0, 0, 0}, 0.01, 0.02);
  PorosityOptions o;
  o.profile_axis = 2;
  EXPECT_NE(test::error_message([&] { compute_porosity(s, o); }).find("at least 1 slice"), std::string::npos);
  o = PorosityOptions{};
  o.region = {{0, 0, 0}, {1, -1, 1}};
  EXPECT_NE(test::error_message([&] { compute_porosity(s, o); }).find("hi > lo"), std::string::npos);
  o = PorosityOptions{};
  o.max_band_voxels = 1000;  // a sphere of 8 voxels' radius needs about 3200
  EXPECT_NE(test::error_message([&] { compute_porosity(s, o); }).find("give a larger --voxel"), std::string::npos);
  s.has_box = false;
  s.box = {};
  EXPECT_NE(test::error_message([&] { compute_porosity(s, PorosityOptions{}); }).find("give --box"), std::string::npos);
  EXPECT_NE(test::error_message([&] { compute_porosity(SphereSet{}, PorosityOptions{}); }).find("no particles"),
            std::string::npos);
}

}  // namespace
}  // namespace sievelab
