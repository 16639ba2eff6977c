// Random non-overlapping insertion of spheres in a region (core/scene/insertion.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "tests/common/error_message.hpp"
#include "core/errors.hpp"
#include "core/scene/insertion.hpp"

namespace sievelab {
namespace {

using Vec = std::array<double, 3>;

SourceRef where() {
  SourceRef w;
  w.file = "beds/bed.toml";
  w.line = 12;
  w.key = "insert.bed.region";
  return w;
}

RegionSpec box(double x_lo, double x_hi, double y_lo, double y_hi, double z_lo, double z_hi) {
  RegionSpec r;
  r.shape = "box";
  r.x_lo = x_lo;
  r.x_hi = x_hi;
  r.y_lo = y_lo;
  r.y_hi = y_hi;
  r.z_lo = z_lo;
  r.z_hi = z_hi;
  r.where = where();
  return r;
}

RegionSpec cylinder(double cx, double cy, double radius, double z_lo, double z_hi) {
  RegionSpec r;
  r.shape = "cylinder";
  r.cx = cx;
  r.cy = cy;
  r.radius = radius;
  r.z_lo = z_lo;
  r.z_hi = z_hi;
  r.where = where();
  return r;
}

DomainBounds domain(Vec lo, Vec hi, std::array<bool, 3> periodic = {false, false, false}) {
  DomainBounds d;
  d.lo = lo;
  d.hi = hi;
  d.periodic = periodic;
  return d;
}

// Radii uniform in [lo, hi] (the test's own generator).
std::vector<double> radii_between(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> r(n);
  for (double& x : r) x = lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return r;
}

double dist(const Vec& a, const Vec& b, const DomainBounds* periodic_in = nullptr) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    double d = a[k] - b[k];
    if (periodic_in && periodic_in->periodic[k]) {
      const double L = periodic_in->hi[k] - periodic_in->lo[k];
      d -= L * std::round(d / L);
    }
    d2 += d * d;
  }
  return std::sqrt(d2);
}

// Counts overlapping pairs exactly (a sweep along x; no periodic images).
int overlapping_pairs(const std::vector<Vec>& x, const std::vector<double>& r) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a][0] < x[b][0]; });
  const double rmax = *std::max_element(r.begin(), r.end());
  int bad = 0;
  for (std::size_t p = 0; p < idx.size(); ++p)
    for (std::size_t q = p + 1; q < idx.size() && x[idx[q]][0] - x[idx[p]][0] < 2 * rmax; ++q)
      if (dist(x[idx[p]], x[idx[q]]) < r[idx[p]] + r[idx[q]]) ++bad;
  return bad;
}

TEST(Insertion, BoxAllInsideAndNoOverlaps) {
  const DomainBounds d = domain({-0.01, -0.01, 0}, {0.06, 0.06, 0.1});
  const RegionSpec region = box(0, 0.05, 0, 0.05, 0.01, 0.06);
  const std::vector<double> r = radii_between(3000, 1e-3, 1.5e-3, 7);  // packing fraction about 0.2
  const std::vector<Vec> x = generate_positions(region, r, {}, d, 42);
  ASSERT_EQ(x.size(), r.size());
  double lowest = 1, highest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_GE(x[i][0] - r[i], 0.0 - 1e-15);
    EXPECT_LE(x[i][0] + r[i], 0.05 + 1e-15);
    EXPECT_GE(x[i][1] - r[i], 0.0 - 1e-15);
    EXPECT_LE(x[i][1] + r[i], 0.05 + 1e-15);
    EXPECT_GE(x[i][2] - r[i], 0.01 - 1e-15);
    EXPECT_LE(x[i][2] + r[i], 0.06 + 1e-15);
    lowest = std::min(lowest, x[i][2] - r[i]);
    highest = std::max(highest, x[i][2] + r[i]);
  }
  EXPECT_EQ(overlapping_pairs(x, r), 0);
  // The whole region is used, not some part of it.
  EXPECT_LT(lowest, 0.0105);
  EXPECT_GT(highest, 0.0595);
}

TEST(Insertion, CylinderAllInsideAndNoOverlaps) {
  const DomainBounds d = domain({0, 0, 0}, {0.1, 0.1, 0.1});
  const RegionSpec region = cylinder(0.05, 0.04, 0.02, 0.01, 0.06);
  const std::vector<double> r = radii_between(1500, 0.8e-3, 1.2e-3, 3);
  const std::vector<Vec> x = generate_positions(region, r, {}, d, 5);
  double outermost = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double rho = std::hypot(x[i][0] - 0.05, x[i][1] - 0.04);
    EXPECT_LE(rho + r[i], 0.02 + 1e-12);
    EXPECT_GE(x[i][2] - r[i], 0.01 - 1e-15);
    EXPECT_LE(x[i][2] + r[i], 0.06 + 1e-15);
    outermost = std::max(outermost, rho + r[i]);
  }
  EXPECT_GT(outermost, 0.019);  // it reaches the cylinder wall
  EXPECT_EQ(overlapping_pairs(x, r), 0);
}

TEST(Insertion, PeriodicAxesWrapWhenTheRegionSpansThem) {
  // Periodic in x and y; the region spans both, so centres are anywhere in [lo, hi) and spheres near a
  // face are kept apart from those near the opposite face by the minimum image.
  const DomainBounds d = domain({0, 0, 0}, {0.02, 0.02, 0.1}, {true, true, false});
  const RegionSpec region = box(0, 0.02, 0, 0.02, 0, 0.03);
  const double rad = 1e-3;
  const std::vector<double> r(800, rad);  // packing fraction 0.28
  const std::vector<Vec> x = generate_positions(region, r, {}, d, 11);
  int near_faces = 0, across = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int a = 0; a < 2; ++a) {
      EXPECT_GE(x[i][a], 0.0);
      EXPECT_LT(x[i][a], 0.02);
      if (x[i][a] < rad || x[i][a] > 0.02 - rad) ++near_faces;
    }
    EXPECT_GE(x[i][2], rad - 1e-15);  // z is not periodic: the faces hold
    EXPECT_LE(x[i][2], 0.03 - rad + 1e-15);
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dm = dist(x[i], x[j], &d);
      EXPECT_GE(dm, 2 * rad) << i << " " << j;
      if (dm < 2.5 * rad && dist(x[i], x[j]) > 0.01) ++across;  // neighbours only through the boundary
    }
  }
  EXPECT_GT(near_faces, 20);  // spheres do straddle the periodic faces
  EXPECT_GT(across, 10);      // and are separated from their neighbours across them
}

TEST(Insertion, PeriodicImagesOfExistingSpheresAreAvoided) {
  // Periodic in x; the region does not span x, so centres stay r inside its faces, but an existing sphere
  // just below the domain's hi x reaches across the boundary into the region's lo x corner.
  const DomainBounds d = domain({0, 0, 0}, {0.02, 0.004, 0.004}, {true, false, false});
  const RegionSpec region = box(0, 0.01, 0, 0.004, 0, 0.004);
  const Sphere wall_crosser{{0.0195, 0.002, 0.002}, 1.5e-3};  // covers x < 0.001 through the boundary
  const std::vector<double> r(60, 0.5e-3);
  double closest_gap = 1;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Vec> x = generate_positions(region, r, {wall_crosser}, d, seed);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_GE(x[i][0], 0.5e-3 - 1e-15);
      EXPECT_LE(x[i][0], 0.0095 + 1e-15);
      const double gap = dist(x[i], wall_crosser.x, &d) - (r[i] + wall_crosser.r);
      EXPECT_GE(gap, 0.0) << "seed " << seed << " sphere " << i;
      closest_gap = std::min(closest_gap, gap);
    }
    EXPECT_EQ(overlapping_pairs(x, r), 0);
  }
  EXPECT_LT(closest_gap, 0.3e-3);  // the corner next to the image was filled up to it
}

TEST(Insertion, DeterministicForASeed) {
  const DomainBounds d = domain({0, 0, 0}, {0.05, 0.05, 0.05});
  const RegionSpec region = box(0, 0.05, 0, 0.05, 0, 0.05);
  const std::vector<double> r = radii_between(500, 1e-3, 2e-3, 1);
  const std::vector<Vec> a = generate_positions(region, r, {}, d, 99);
  const std::vector<Vec> b = generate_positions(region, r, {}, d, 99);
  const std::vector<Vec> c = generate_positions(region, r, {}, d, 100);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  int moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) moved += a[i] != c[i];
  EXPECT_GT(moved, 490);
}

TEST(Insertion, ExistingSpheresAreAvoided) {
  const DomainBounds d = domain({0, 0, 0}, {0.04, 0.04, 0.1});
  // A "bed" in the lower half, then new spheres in a region that covers the bed and the space above it.
  const std::vector<double> rb = radii_between(300, 1.5e-3, 2e-3, 2);  // packing fraction about 0.21
  const std::vector<Vec> xb = generate_positions(box(0, 0.04, 0, 0.04, 0, 0.02), rb, {}, d, 1);
  std::vector<Sphere> bed;
  for (std::size_t i = 0; i < xb.size(); ++i) bed.push_back({xb[i], rb[i]});
  const std::vector<double> r = radii_between(2000, 0.5e-3, 1e-3, 4);
  const std::vector<Vec> x = generate_positions(box(0, 0.04, 0, 0.04, 0, 0.04), r, bed, d, 2);
  std::vector<Vec> all = xb;
  std::vector<double> rall = rb;
  all.insert(all.end(), x.begin(), x.end());
  rall.insert(rall.end(), r.begin(), r.end());
  EXPECT_EQ(overlapping_pairs(all, rall), 0);
  int among_bed = 0;
  for (const Vec& p : x) among_bed += p[2] < 0.02;
  EXPECT_GT(among_bed, 200);  // new spheres went into the bed's gaps too, and still avoided it
}

TEST(Insertion, AboveTopShiftsTheRegion) {
  const DomainBounds d = domain({0, 0, 0}, {0.03, 0.03, 0.2});
  const std::vector<double> rb(300, 1.5e-3);
  const std::vector<Vec> xb = generate_positions(box(0, 0.03, 0, 0.03, 0, 0.03), rb, {}, d, 3);
  std::vector<Sphere> bed;
  for (std::size_t i = 0; i < xb.size(); ++i) bed.push_back({xb[i], rb[i]});
  const double top = insertion_top_base(bed, d);
  EXPECT_GT(top, 0.028);
  EXPECT_LE(top, 0.03 + 1e-15);
  EXPECT_EQ(insertion_top_base({}, d), 0.0);

  RegionSpec region = box(0, 0.03, 0, 0.03, 0.005, 0.025);
  region.above_top = true;
  const double rad = 0.5e-3;
  const std::vector<Vec> x = generate_positions(region, std::vector<double>(400, rad), bed, d, 8, top);
  double lowest = 1;
  for (const Vec& p : x) {
    EXPECT_GE(p[2], top + 0.005 + rad - 1e-15);
    EXPECT_LE(p[2], top + 0.025 - rad + 1e-15);
    lowest = std::min(lowest, p[2]);
  }
  EXPECT_LT(lowest, top + 0.005 + 2 * rad);
  // Without above_top the same bounds are absolute: the spheres go into (and around) the bed instead.
  region.above_top = false;
  const std::vector<Vec> y = generate_positions(region, std::vector<double>(50, rad), bed, d, 8, top);
  EXPECT_LT(std::min_element(y.begin(), y.end(), [](const Vec& a, const Vec& b) { return a[2] < b[2]; })->at(2),
            top);
}

TEST(Insertion, TooDenseIsAnErrorBeforeTrying) {
  // 5000 particles of 11.7 mm in 0.2 x 0.2 x 0.1718 m³: packing fraction 0.61.
  const DomainBounds d = domain({0, 0, 0}, {0.2, 0.2, 0.5});
  const RegionSpec region = box(0, 0.2, 0, 0.2, 0, 0.17184);
  const std::string m = test::error_message(
      [&] { generate_positions(region, std::vector<double>(5000, 0.0117 / 2), {}, d, 1); });
  EXPECT_NE(m.find("beds/bed.toml:12: insert.bed.region"), std::string::npos) << m;
  EXPECT_NE(m.find("5000 particles of 11.7 mm need a packing fraction of 0.61"), std::string::npos) << m;
  EXPECT_NE(m.find("taller"), std::string::npos) << m;
  EXPECT_EQ(m.find("placed"), std::string::npos) << m;  // refused up front, not after trying
}

TEST(Insertion, ExistingSpheresCountAgainstTheFreeVolume) {
  // New spheres of 0.36 of the region's volume would pass alone (0.36 < 0.45), but a bed of fraction 0.25
  // already in it leaves 0.75 of the volume: 0.36/0.75 = 0.48 is refused.
  const DomainBounds d = domain({0, 0, 0}, {0.04, 0.04, 0.04});
  const RegionSpec region = box(0, 0.04, 0, 0.04, 0, 0.04);
  const double vol = 0.04 * 0.04 * 0.04;
  const double rb = 2e-3, v1 = 4.0 / 3.0 * 3.14159265358979 * rb * rb * rb;
  const int nb = static_cast<int>(0.25 * vol / v1);
  const std::vector<Vec> xb = generate_positions(region, std::vector<double>(nb, rb), {}, d, 1);
  std::vector<Sphere> bed;
  for (const Vec& p : xb) bed.push_back({p, rb});
  const double r = 0.5e-3, v = 4.0 / 3.0 * 3.14159265358979 * r * r * r;
  const int n = static_cast<int>(0.36 * vol / v);
  const std::string m = test::error_message(
      [&] { generate_positions(region, std::vector<double>(n, r), bed, d, 1); });
  EXPECT_NE(m.find("besides the " + std::to_string(nb) + " particles already in it"), std::string::npos) << m;
  EXPECT_NE(m.find("packing fraction of 0.48"), std::string::npos) << m;
}

TEST(Insertion, ParticleLargerThanTheRegionIsAnError) {
  const DomainBounds d = domain({0, 0, 0}, {0.2, 0.2, 0.5});
  const std::string m = test::error_message(
      [&] { generate_positions(box(0, 0.2, 0, 0.2, 0, 0.01), {0.005, 0.0117 / 2}, {}, d, 1); });
  EXPECT_NE(m.find("beds/bed.toml:12: insert.bed.region"), std::string::npos) << m;
  EXPECT_NE(m.find("diameter 11.7 mm does not fit the region's height"), std::string::npos) << m;
  const std::string c = test::error_message(
      [&] { generate_positions(cylinder(0.1, 0.1, 0.005, 0, 0.1), {0.0117 / 2}, {}, d, 1); });
  EXPECT_NE(c.find("insert.bed.region"), std::string::npos) << c;
  EXPECT_NE(c.find("diameter (2 × radius) of 10 mm"), std::string::npos) << c;
}

TEST(Insertion, JammedRegionReportsHowManyWerePlaced) {
  // Packing fraction 0.43: below the up-front limit 0.45, above what random sequential addition reaches.
  const DomainBounds d = domain({0, 0, 0}, {0.02, 0.02, 0.02});
  const double r = 1e-3;
  const int n = static_cast<int>(0.43 * 0.02 * 0.02 * 0.02 / (4.0 / 3.0 * 3.14159265358979 * r * r * r));
  const std::string m = test::error_message(
      [&] { generate_positions(box(0, 0.02, 0, 0.02, 0, 0.02), std::vector<double>(n, r), {}, d, 1); });
  EXPECT_NE(m.find("beds/bed.toml:12: insert.bed.region: placed "), std::string::npos) << m;
  EXPECT_NE(m.find(" of " + std::to_string(n) + " particles"), std::string::npos) << m;
  EXPECT_NE(m.find("2000 random tries"), std::string::npos) << m;
}

TEST(Insertion, RegionOutsideTheDomainOrMalformedIsAnError) {
  const DomainBounds d = domain({0, 0, 0}, {0.1, 0.1, 0.1});
  const std::vector<double> r(10, 1e-3);
  std::string m = test::error_message([&] { generate_positions(box(0, 0.2, 0, 0.1, 0, 0.1), r, {}, d, 1); });
  EXPECT_NE(m.find("insert.bed.region: x_lo = 0, x_hi = 0.2"), std::string::npos) << m;
  EXPECT_NE(m.find("inside the domain"), std::string::npos) << m;
  m = test::error_message([&] { generate_positions(cylinder(0.095, 0.05, 0.01, 0, 0.1), r, {}, d, 1); });
  EXPECT_NE(m.find("cx = 0.095"), std::string::npos) << m;
  RegionSpec high = box(0, 0.1, 0, 0.1, 0.0, 0.05);
  high.above_top = true;
  m = test::error_message([&] { generate_positions(high, r, {}, d, 1, 0.08); });
  EXPECT_NE(m.find("above the top of the particles present"), std::string::npos) << m;
  RegionSpec bad = box(0, 0.1, 0, 0.1, 0, 0.1);
  bad.shape = "sphere";
  EXPECT_NE(test::error_message([&] { generate_positions(bad, r, {}, d, 1); }).find("shape = \"sphere\""),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { generate_positions(box(0, 0.1, 0, 0.1, 0.05, 0.02), r, {}, d, 1); })
                .find("z_hi = 0.02 must be above z_lo = 0.05"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { generate_positions(box(0, 0.1, 0, 0.1, 0, 0.1), {1e-3, -1e-3}, {}, d, 1); })
                .find("particle 1 has radius -0.001"),
            std::string::npos);
  EXPECT_TRUE(generate_positions(box(0, 0.1, 0, 0.1, 0, 0.1), {}, {}, d, 1).empty());
}

TEST(Insertion, TwentyThousandSpheresInARoomyBox) {
  // Speed is checked by running it (a fraction of a second in a release build); correctness here.
  const DomainBounds d = domain({0, 0, 0}, {0.1, 0.1, 0.3}, {true, true, false});
  const RegionSpec region = box(0, 0.1, 0, 0.1, 0, 0.06);
  const std::vector<double> r = radii_between(20000, 0.8e-3, 1.2e-3, 9);  // packing fraction about 0.15
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Vec> x = generate_positions(region, r, {}, d, 2024);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ info ] 20000 spheres placed in %.3f s\n", seconds);
  ASSERT_EQ(x.size(), 20000u);
  EXPECT_EQ(overlapping_pairs(x, r), 0);  // direct distances (images are checked in the periodic test)
}

}  // namespace
}  // namespace sievelab
