// The perforated deck (kokkos_kernels/walls.hpp, core/screen/deck_geometry.hpp).
//
// Geometry: the reference is the plate written out as a union of axis-aligned boxes in the deck frame
// (solid rows across the deck between the aperture rows, and bars along it between the aperture columns);
// the distance from a centre to the solid is the smallest distance to any box. That shares nothing with
// the kernel's slot logic (which locates the aperture and looks at its four sides), so faces, rim edges,
// aperture walls, corners and the plate's ends are all checked against it.
//
// Passing: spheres released at rest at uniformly random horizontal positions above the deck, falling
// vertically, pass without touching it with probability
//   horizontal deck:        ((a − d)/(a + w))²                                 (Gaudin, ORACLES.md)
//   deck inclined at φ:     [(a+w)cos φ − w − d](a − d) / ((a+w)² cos φ)       (Eq. 2.14)
// Eq. 2.14 is for a mesh of round wires of diameter w. A plate of thickness t with square bars
// projects each bar onto the horizontal as w cos φ + t sin φ, the aperture along the slope as
// a cos φ − t sin φ, which gives
//   thick plate at φ:       (a − d)/(a + w) · (a cos φ − t sin φ − d)/((a + w) cos φ)
// and both agree exactly when t = w·tan(φ/2) (then w cos φ + t sin φ = w). The test checks Eq. 2.14 with
// that thickness and the thick-plate form with the thesis's 2 mm plate, each for three diameters, within
// 3.5 binomial standard errors (a false alarm about once in 2000 runs of a check; the seeds are fixed).
// "Without touching" is read from the state: a sphere that never touched the deck falls exactly
// vertically (vx = vy = 0 and ω = 0 to the last bit), any contact with a rim or wall deflects it.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/screen/deck_geometry.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {

constexpr double kA = 3.5e-3, kW = 3.0e-3;  // thesis apertures and bars (chapter 4.2.1.2)

struct Box3 {
  double lo[3], hi[3];
};

// The plate's solid as boxes in (a, s, h), for the across periods k0..k1.
std::vector<Box3> solid_boxes(const DeckGeometry& g, int k0, int k1) {
  std::vector<Box3> out;
  const double t = g.thickness, big = 1.0;
  // solid rows spanning the whole width: before the first row, between rows, after the last
  double s = 0;
  for (int j = 0; j <= g.rows; ++j) {
    const double end = j < g.rows ? g.first_s + j * g.pitch_s() : g.length;
    out.push_back({{-big, s, -t}, {big, end, 0}});
    s = end + (j < g.rows ? g.aperture_s : 0);
  }
  // bars along the deck between the aperture columns, centred at a = k·pitch_a
  for (int k = k0; k <= k1; ++k)
    out.push_back({{k * g.pitch_a() - 0.5 * g.bar, 0, -t}, {k * g.pitch_a() + 0.5 * g.bar, g.length, 0}});
  return out;
}

// Distance from p to the union of boxes and the closest point.
double distance_to(const std::vector<Box3>& boxes, const double p[3], double closest[3]) {
  double best = 1e300;
  for (const Box3& b : boxes) {
    double q[3], d2 = 0;
    for (int i = 0; i < 3; ++i) {
      q[i] = std::min(std::max(p[i], b.lo[i]), b.hi[i]);
      d2 += (p[i] - q[i]) * (p[i] - q[i]);
    }
    if (d2 < best) {
      best = d2;
      for (int i = 0; i < 3; ++i) closest[i] = q[i];
    }
  }
  return std::sqrt(best);
}

DeckGeometry deck(double phi, double length, double thickness, double aperture_s = kA) {
  const double origin[3] = {0, 0, 0};
  return make_deck_geometry(origin, phi, length, thickness, kA, aperture_s, kW);
}

Vec3 world(const DeckGeometry& g, double a, double s, double h) {
  Vec3 v;
  g.to_world(a, s, h, v.x, v.y, v.z);
  return v;
}

}  // namespace

TEST(DeckGeometry, LayoutKeepsABarOfSolidAtBothEnds) {
  double first = 0;
  // the thesis deck: 91 rows of 6.5 mm pitch take 91·6.5 − 3 = 588.5 mm of the 600 mm, 5.75 mm left at
  // each end (92 rows would need 595 mm plus two 3 mm bars)
  const int rows = layout_rows(0.6, kA, kW, first);
  EXPECT_EQ(rows, 91);
  EXPECT_NEAR(first, 5.75e-3, 1e-15);
  EXPECT_GE(first, kW);
  EXPECT_EQ(layout_rows(2 * kW + kA - 1e-6, kA, kW, first), 0);
}

TEST(DeckContact, ClosestPointOfThePlateAtAnyPositionAndInclination) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (double phi : {0.0, 0.2, 0.4}) {
    const DeckGeometry g = deck(phi, 0.03, 2e-3, phi > 0.3 ? 1.75e-3 : kA);
    Wall w = deck_wall(g, 0);
    const auto boxes = solid_boxes(g, -1, 5);
    int touching = 0, multi = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      const double r = 0.4e-3 + 1.6e-3 * u(rng);
      const double p[3] = {3 * g.pitch_a() * u(rng), -3e-3 + (g.length + 6e-3) * u(rng),
                           -g.thickness - r + (g.thickness + 2 * r) * u(rng)};
      double q[3] = {0, 0, 0};
      const double dist = distance_to(boxes, p, q);
      if (dist == 0.0) continue;  // centre inside the solid: no defined contact
      Vec3 n;
      const double delta = w.max_overlap(world(g, p[0], p[1], p[2]), r, 0.0, n);
      if (r - dist <= 0) {
        EXPECT_LE(delta, 0.0) << "phi " << phi << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
        continue;
      }
      ++touching;
      ASSERT_NEAR(delta, r - dist, 1e-12) << "phi " << phi << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      const Vec3 ref = world(g, (p[0] - q[0]) / dist, (p[1] - q[1]) / dist, (p[2] - q[2]) / dist);
      ASSERT_NEAR(dot(n, ref), 1.0, 1e-9) << "normal at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      double deltas[kMaxWallSlots] = {};
      Vec3 normals[kMaxWallSlots] = {};
      w.contacts(world(g, p[0], p[1], p[2]), r, 0.0, deltas, normals);
      int in_contact = 0;
      for (double d : deltas) in_contact += d > 0;
      multi += in_contact > 1;
    }
    EXPECT_GT(touching, 2000) << "the sample must exercise contacts";
    EXPECT_GT(multi, 100) << "and spheres touching several rims or walls at once";
  }
}

TEST(DeckContact, ASphereWiderThanTheApertureRestsOnItsFourRims) {
  const DeckGeometry g = deck(0.0, 0.03, 2e-3);
  const Wall w = deck_wall(g, 0);
  double a_lo = 0, s_lo = 0;
  const double a_c = 0.5 * kW + 0.5 * kA, s_c = g.first_s + 0.5 * kA;
  ASSERT_TRUE(g.aperture_at(a_c, s_c, a_lo, s_lo));
  const double r = 2e-3, h = std::sqrt(r * r - 0.25 * kA * kA) - 1e-5;  // 10 µm into each rim
  double deltas[kMaxWallSlots];
  Vec3 n[kMaxWallSlots];
  w.contacts({a_c, s_c, h}, r, 0.0, deltas, n);
  EXPECT_LT(deltas[0], 0.0);  // no face below the centre
  Vec3 sum{0, 0, 0};
  for (int k = 1; k < kMaxWallSlots; ++k) {
    const double expected = r - std::sqrt(0.25 * kA * kA + h * h);
    EXPECT_NEAR(deltas[k], expected, 1e-12) << "rim " << k;
    EXPECT_NEAR(n[k].z, h / std::sqrt(0.25 * kA * kA + h * h), 1e-12) << "rim " << k;
    sum = sum + n[k];
  }
  EXPECT_NEAR(sum.x, 0.0, 1e-12);
  EXPECT_NEAR(sum.y, 0.0, 1e-12);
}

TEST(DeckContact, ASphereDroppedOnAnApertureSettlesOnTheRims) {
  Props p;
  p.radius = 2e-3;
  p.density = 7500;
  p.E = 1e8;
  p.gamma_n = 0.5;
  p.mu_s = 0.3;
  SystemSpec s = empty_system(p, 0.05);
  s.gravity = {0, 0, -9.81};
  const DeckGeometry g = deck(0.0, 0.03, 2e-3);
  s.add_wall(deck_wall(g, 0));
  const double a_c = 0.5 * kW + 0.5 * kA, s_c = g.first_s + 2 * g.pitch_s() + 0.5 * kA;
  s.add_particle(sphere(p, {a_c + 1e-4, s_c - 2e-4, 3e-3}));
  Simulation sim(s, test_options());
  const long n = static_cast<long>(0.3 / sim.dt());
  sim.step(n);
  const auto h = sim.snapshot();
  // resting on four rim edges a/2 from the axis: centre at sqrt(r² − (a/2)²) above the top face, less the
  // static overlap (below 1 µm here: mg/4 per rim with E = 1e8 Pa)
  EXPECT_NEAR(h.x[0][2], std::sqrt(p.radius * p.radius - 0.25 * kA * kA), 2e-6);
  EXPECT_NEAR(h.x[0][0], a_c, 2e-5);
  EXPECT_NEAR(h.x[0][1], s_c, 2e-5);
}

namespace {

// Fraction of spheres of diameter d released above the deck that fall through without touching it.
double untouched_fraction(double d, double phi, double thickness, int n, std::uint64_t seed) {
  Props p;
  p.radius = 0.5 * d;
  p.density = 7500;
  p.E = 1e6;  // only the spheres that touch feel it; soft keeps the step long
  p.gamma_n = 0.5;
  const DeckGeometry g = deck(phi, 0.2, thickness);
  const double width = 4 * g.pitch_a();
  SystemSpec s;
  s.set_box({0, -0.1, -0.2}, {width, 0.3, 0.1}, {true, false, false});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({p.law, p.gamma_n, 0.3, 0.0});
  s.gravity = {0, 0, -9.81};
  s.add_wall(deck_wall(g, 0));
  // release: normal height r + a + 1 mm above the top face (above the closest approach to every rim),
  // s uniform over whole pitches of the aperture rows, so that the vertical line crosses the top face
  // uniformly over whole pitches; a uniform across.
  const double h0 = p.radius + kA + 1e-3;
  const double s0 = g.first_s + 2 * g.pitch_s() - h0 * std::tan(phi), span = 20 * g.pitch_s();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    ParticleSpec q = sphere(p, {0, 0, 0});
    const Vec3 x = world(g, width * u(rng), s0 + span * u(rng), h0);
    q.x = {x.x, x.y, x.z};
    q.scene_id = i;  // one sphere per scene: they never meet
    s.add_particle(q);
  }
  Simulation sim(s, test_options());
  // fall until a free sphere is 5 mm below the bottom face
  const double drop = (h0 + thickness + 5e-3) / std::cos(phi) + d;
  sim.step(static_cast<long>(std::sqrt(2 * drop / 9.81) / sim.dt()) + 1);
  const auto h = sim.snapshot();
  int clean = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const bool vertical = h.v[i][0] == 0.0 && h.v[i][1] == 0.0 && h.w[i][0] == 0.0 && h.w[i][1] == 0.0 && h.w[i][2] == 0.0;
    double a, sl, hl;
    g.to_local(h.x[i][0], h.x[i][1], h.x[i][2], a, sl, hl);
    if (vertical && hl < -thickness - p.radius) ++clean;
  }
  return static_cast<double>(clean) / n;
}

void expect_binomial(double measured, double p, int n, const std::string& what) {
  const double sigma = std::sqrt(p * (1 - p) / n);
  std::printf("%s: passed untouched %.4f, expected %.4f +- %.4f\n", what.c_str(), measured, p, sigma);
  EXPECT_NEAR(measured, p, 3.5 * sigma + 1e-12) << what << ": expected " << p << " +- " << sigma;
}

}  // namespace

TEST(DeckPassing, HorizontalDeckGaudinProbability) {
  const int n = 1500;
  for (double d : {1.1e-3, 2.0e-3, 3.1e-3}) {
    const double expected = std::pow((kA - d) / (kA + kW), 2);  // ORACLES.md
    expect_binomial(untouched_fraction(d, 0.0, 2e-3, n, 11), expected, n, "d = " + std::to_string(d));
  }
}

TEST(DeckPassing, InclinedDeckEq214AndThickPlate) {
  const int n = 1500;
  const double phi = 15.0 * kPi / 180.0, c = std::cos(phi), s = std::sin(phi);
  for (double d : {1.1e-3, 2.0e-3, 2.5e-3}) {
    // Eq. 2.14 (round wires), matched by a plate of thickness w·tan(φ/2)
    const double eq214 = ((kA + kW) * c - kW - d) * (kA - d) / ((kA + kW) * (kA + kW) * c);
    expect_binomial(untouched_fraction(d, phi, kW * std::tan(0.5 * phi), n, 12), eq214, n,
                    "Eq. 2.14, d = " + std::to_string(d));
    // the thesis's 2 mm plate
    const double t = 2e-3;
    const double thick = (kA - d) / (kA + kW) * (kA * c - t * s - d) / ((kA + kW) * c);
    expect_binomial(untouched_fraction(d, phi, t, n, 13), thick, n, "thick plate, d = " + std::to_string(d));
  }
}
