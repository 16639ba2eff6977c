// Percolation analyses (thesis chapter 3): Vp (Eq. 3.6), residence times, Er (Eq. 3.7), Vb, unwrapping.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tests/common/error_message.hpp"
#include "core/analyses/percolation.hpp"
#include "core/errors.hpp"

namespace sievelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A record crossing `depth` in `duration`.
PassRecord pass(int id, double t_enter, double duration, double z_enter, double depth) {
  PassRecord r;
  r.id = id;
  r.t_enter = t_enter;
  r.t_exit = t_enter + duration;
  r.z_enter = z_enter;
  r.z_exit = z_enter - depth;
  return r;
}

TEST(PercolationVelocity, MeanOfPerParticleVelocitiesOverSqrtGD) {
  const double D = 0.0117;
  // v_p,i = 0.1, 0.2, 0.3 m/s (different depths and durations, so a ratio of sums would differ: 0.6/3.5).
  const std::vector<PassRecord> rec = {pass(1, 0.5, 1.0, 0.10, 0.1), pass(2, 0.7, 0.5, 0.12, 0.1),
                                       pass(3, 0.2, 2.0, 0.65, 0.6)};
  const PercolationVelocity v = percolation_velocity(rec, D);
  const double scale = std::sqrt(9.81 * D);  // 0.3387875 m/s
  EXPECT_EQ(v.n, 3);
  EXPECT_NEAR(v.mean_velocity, 0.2, 1e-12);
  EXPECT_NEAR(v.vp, 0.2 / scale, 1e-12);
  // Sample standard deviation of {0.1, 0.2, 0.3} is 0.1.
  EXPECT_NEAR(v.vp_std, 0.1 / scale, 1e-12);
  EXPECT_NEAR(v.vp_sem, 0.1 / scale / std::sqrt(3.0), 1e-12);
  // Another g scales Vp by sqrt(9.81/g).
  EXPECT_NEAR(percolation_velocity(rec, D, 1.0).vp, 0.2 / std::sqrt(D), 1e-12);
}

TEST(PercolationVelocity, SingleParticleHasNoSpread) {
  const PercolationVelocity v = percolation_velocity({pass(7, 0, 0.25, 0.05, 0.05)}, 0.01);
  EXPECT_EQ(v.n, 1);
  EXPECT_NEAR(v.mean_velocity, 0.2, 1e-12);
  EXPECT_EQ(v.vp_std, 0.0);
  EXPECT_EQ(v.vp_sem, 0.0);
}

TEST(PercolationVelocity, NoPassedParticleGivesZeroCount) {
  const PercolationVelocity v = percolation_velocity({}, 0.0117);
  EXPECT_EQ(v.n, 0);
  EXPECT_EQ(v.vp, 0.0);
  EXPECT_EQ(v.mean_velocity, 0.0);
}

TEST(PercolationVelocity, BadInputNamesTheValue) {
  EXPECT_NE(test::error_message([] { percolation_velocity({}, 0.0); }).find("bed_diameter = 0"), std::string::npos);
  EXPECT_THROW(percolation_velocity({}, 0.01, -9.81), InputError);
  PassRecord backwards = pass(42, 1.0, 0.5, 0.1, 0.05);
  backwards.t_exit = 0.9;
  const std::string m = test::error_message([&] { percolation_velocity({backwards}, 0.01); });
  EXPECT_NE(m.find("particle id 42"), std::string::npos) << m;
  EXPECT_NE(m.find("t_exit = 0.9"), std::string::npos) << m;
  PassRecord upwards = pass(5, 1.0, 0.5, 0.1, -0.05);
  EXPECT_NE(test::error_message([&] { percolation_velocity({upwards}, 0.01); }).find("z_exit"), std::string::npos);
  PassRecord nan = pass(6, 1.0, 0.5, 0.1, 0.05);
  nan.z_enter = std::nan("");
  EXPECT_THROW(percolation_velocity({nan}, 0.01), InputError);
}

TEST(ResidenceTimes, StatisticsAndHistogram) {
  // Residence times 1, 2, 3, 4, 10 s (given out of order).
  const std::vector<PassRecord> rec = {pass(1, 0.0, 4, 0.1, 0.1), pass(2, 1.0, 10, 0.1, 0.1), pass(3, 0.5, 1, 0.1, 0.1),
                                       pass(4, 2.0, 3, 0.1, 0.1), pass(5, 0.0, 2, 0.1, 0.1)};
  const ResidenceTimes r = residence_time_distribution(rec, 3);
  EXPECT_EQ(r.n, 5);
  EXPECT_NEAR(r.mean, 4.0, 1e-12);
  EXPECT_NEAR(r.median, 3.0, 1e-12);
  EXPECT_NEAR(r.std, std::sqrt(50.0 / 4.0), 1e-12);  // squared deviations 9 + 4 + 1 + 0 + 36
  EXPECT_NEAR(r.min, 1.0, 1e-12);
  EXPECT_NEAR(r.max, 10.0, 1e-12);
  ASSERT_EQ(r.counts.size(), 3u);
  ASSERT_EQ(r.edges.size(), 4u);
  EXPECT_NEAR(r.edges[1], 4.0, 1e-12);
  EXPECT_NEAR(r.edges[2], 7.0, 1e-12);
  // [1, 4): 1, 2, 3; [4, 7): 4 (on the edge: goes up); [7, 10]: 10 (the last bin is closed).
  EXPECT_EQ(r.counts, (std::vector<int>{3, 1, 1}));
}

TEST(ResidenceTimes, AutomaticBinsAndEvenMedian) {
  std::vector<PassRecord> rec;
  for (int i = 0; i < 8; ++i) rec.push_back(pass(i, 0.0, 1.0 + i, 0.1, 0.1));  // 1..8 s
  const ResidenceTimes r = residence_time_distribution(rec);
  EXPECT_NEAR(r.median, 4.5, 1e-12);
  EXPECT_EQ(r.counts.size(), 4u);  // Sturges: ceil(log2 8) + 1
  int total = 0;
  for (int c : r.counts) total += c;
  EXPECT_EQ(total, 8);
  EXPECT_EQ(r.counts, (std::vector<int>{2, 2, 2, 2}));
}

TEST(ResidenceTimes, EqualTimesEmptyAndBadBins) {
  const ResidenceTimes same = residence_time_distribution({pass(1, 0, 2, 0.1, 0.1), pass(2, 1, 2, 0.1, 0.1)}, 5);
  EXPECT_EQ(same.counts, (std::vector<int>{2}));
  EXPECT_EQ(same.std, 0.0);
  EXPECT_NEAR(same.median, 2.0, 1e-12);
  const ResidenceTimes none = residence_time_distribution({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(none.counts.empty());
  EXPECT_NE(test::error_message([] { residence_time_distribution({}, -1); }).find("bins = -1"), std::string::npos);
}

TEST(RadialDispersion, HandComputedFit) {
  // Radii 0.1, 0.2, 0.3 m of n0 = 4 particles (one absent), Δt = 2 s: points k = 1..3,
  // x = ln(4/3), ln 2, ln 4; y = 0.01, 0.04, 0.09.
  const double x[3] = {std::log(4.0 / 3.0), std::log(2.0), std::log(4.0)};
  const double y[3] = {0.01, 0.04, 0.09};
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) {
    sxy += x[i] * y[i];
    sxx += x[i] * x[i];
  }
  const double s = sxy / sxx;
  const double ymean = (0.01 + 0.04 + 0.09) / 3;
  double res = 0, tot = 0;
  for (int i = 0; i < 3; ++i) {
    res += (y[i] - s * x[i]) * (y[i] - s * x[i]);
    tot += (y[i] - ymean) * (y[i] - ymean);
  }
  const RadialDispersion f = fit_radial_dispersion({0.3, 0.1, 0.2}, 4, 2.0);
  EXPECT_EQ(f.points, 3);
  EXPECT_NEAR(f.slope, s, 1e-14);
  EXPECT_NEAR(f.er_m2_per_s, s / 8.0, 1e-14);
  EXPECT_NEAR(f.er_cm2_per_s, s / 8.0 * 1e4, 1e-10);
  EXPECT_NEAR(f.r_squared, 1.0 - res / tot, 1e-12);
  EXPECT_LT(f.r_squared, 1.0);
  // All n0 present: the largest radius is dropped (ln(N0/0) is infinite).
  EXPECT_EQ(fit_radial_dispersion({0.1, 0.2, 0.3}, 3, 1.0).points, 2);
}

// Points from 2D isotropic diffusion with coefficient Er from a point source: per-axis variance 2·Er·Δt, so
// the fraction within r is 1 − exp(−r²/(4ErΔt)), Eq. 3.7 exactly. The fit must recover Er.
TEST(RadialDispersion, RecoversErOfSampledDiffusion) {
  const double er = 1.79e-4;  // m² / s (the thesis's 1.79 cm²/s, only as a realistic magnitude)
  const double dt = 1.89;     // s
  const int n0 = 2000;
  const double sigma = std::sqrt(2.0 * er * dt);
  const std::array<double, 2> centre = {0.3, -0.1};
  // Over 400 seeds the relative error of Er had mean −0.15 % and standard deviation 2.4 % (the slope is
  // governed by the sparse tail order statistics), and R² was never below 0.989. Tolerance 10 % is about
  // 4 standard deviations; R² > 0.95 as the brief asks.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<std::array<double, 3>> p;
    for (int i = 0; i < n0; ++i) {
      const double rho = std::sqrt(-2.0 * std::log(1.0 - u()));  // Box–Muller: two independent normals
      const double th = 2.0 * kPi * u();
      p.push_back({centre[0] + sigma * rho * std::cos(th), centre[1] + sigma * rho * std::sin(th), 0.05});
    }
    const RadialDispersion f = fit_radial_dispersion(horizontal_radii(p, centre), n0, dt);
    EXPECT_EQ(f.points, n0 - 1);
    EXPECT_NEAR(f.er_m2_per_s, er, 0.10 * er) << "seed " << seed;
    EXPECT_NEAR(f.er_cm2_per_s, f.er_m2_per_s * 1e4, 1e-12);
    EXPECT_GT(f.r_squared, 0.95) << "seed " << seed;
    // The cloud's centroid is the release point to within a few σ/√N0 (σ/√N0 ≈ 0.58 mm here).
    const std::array<double, 2> c = horizontal_centroid(p);
    EXPECT_NEAR(c[0], centre[0], 4 * sigma / std::sqrt(double(n0)));
    EXPECT_NEAR(c[1], centre[1], 4 * sigma / std::sqrt(double(n0)));
  }
}

TEST(RadialDispersion, BadInput) {
  EXPECT_NE(test::error_message([] { fit_radial_dispersion({0.1, 0.2}, 5, 0.0); }).find("delta_t = 0"),
            std::string::npos);
  EXPECT_NE(test::error_message([] { fit_radial_dispersion({0.1}, 1, 1.0); }).find("n0 = 1"), std::string::npos);
  EXPECT_NE(test::error_message([] { fit_radial_dispersion({0.1}, 5, 1.0); }).find("at least 2"), std::string::npos);
  EXPECT_NE(test::error_message([] { fit_radial_dispersion({0.1, 0.2}, 2, 1.0); }).find("at least 2"),
            std::string::npos);  // n0 = 2: only k = 1
  EXPECT_THROW(fit_radial_dispersion({0.1, 0.2, 0.3}, 2, 1.0), InputError);  // more radii than n0
  EXPECT_NE(test::error_message([] { fit_radial_dispersion({0.1, -0.2, 0.3}, 9, 1.0); }).find("-0.2"),
            std::string::npos);
  EXPECT_THROW(horizontal_centroid({}), InputError);
}

TEST(VelocityAmplitude, HandComputedValue) {
  // A = 0.1 D, f = 10 Hz, D = 0.0117 m: Vb = 2π · 0.1 · 10 · √(0.0117 / 9.81)
  //   = 6.2831853 · √0.00119266055 = 6.2831853 · 0.03453492 = 0.216989.
  EXPECT_NEAR(velocity_amplitude_vb(0.1 * 0.0117, 10.0, 0.0117), 0.216989, 1e-6);
  EXPECT_EQ(velocity_amplitude_vb(0.0, 10.0, 0.0117), 0.0);
  EXPECT_NE(test::error_message([] { velocity_amplitude_vb(-1e-3, 10.0, 0.0117); }).find("amplitude = -0.001"),
            std::string::npos);
  EXPECT_THROW(velocity_amplitude_vb(1e-3, -1.0, 0.0117), InputError);
  EXPECT_THROW(velocity_amplitude_vb(1e-3, 10.0, 0.0), InputError);
}

double wrap(double x, double lo, double hi) {
  const double L = hi - lo;
  return x - L * std::floor((x - lo) / L);
}

TEST(PeriodicUnwrapper, FollowsCrossingsBothWays) {
  // Box [−0.5, 0.5) periodic in x and z, not in y. True path: x goes 0.2 → 3.5 → −2.6 → 0.3 (crossing the
  // x boundary several times each way) in steps of 0.07; z drifts down through two boundaries; y jumps
  // by 0.8 (more than half the box) each step, which on a non-periodic axis must pass through unchanged.
  PeriodicUnwrapper u({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, false, true});
  std::vector<double> xs;
  for (double x = 0.2; x < 3.5; x += 0.07) xs.push_back(x);
  for (double x = 3.5; x > -2.6; x -= 0.07) xs.push_back(x);
  for (double x = -2.6; x < 0.3; x += 0.07) xs.push_back(x);
  int crossings = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const std::array<double, 3> truth = {xs[i], 0.8 * static_cast<double>(i), 0.1 - 0.03 * static_cast<double>(i)};
    const std::array<double, 3> wrapped = {wrap(truth[0], -0.5, 0.5), truth[1], wrap(truth[2], -0.5, 0.5)};
    if (i > 0 && std::fabs(wrapped[0] - wrap(xs[i - 1], -0.5, 0.5)) > 0.5) ++crossings;
    const std::array<double, 3> got = u.update(11, wrapped);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(got[a], truth[a], 1e-9) << "step " << i << " axis " << a;
  }
  EXPECT_GE(crossings, 9);  // the path really crossed the boundary many times
  EXPECT_NEAR(u.unwrapped(11)[0], xs.back(), 1e-9);
}

TEST(PeriodicUnwrapper, ParticlesAppearAndDisappear) {
  PeriodicUnwrapper u({0, 0, 0}, {1, 1, 1}, {true, true, false});
  // Particle 1 from the start; particle 2 appears in the second sample near the hi x face.
  auto s0 = u.sample({1}, {{{0.95, 0.5, 0.2}}});
  EXPECT_NEAR(s0[0][0], 0.95, 1e-12);
  auto s1 = u.sample({1, 2}, {{{0.05, 0.5, 0.2}}, {{0.97, 0.02, 0.4}}});
  EXPECT_NEAR(s1[0][0], 1.05, 1e-12);  // crossed hi x
  EXPECT_NEAR(s1[1][0], 0.97, 1e-12);  // first seen: as given
  auto s2 = u.sample({2, 1}, {{{0.01, 0.98, 0.4}}, {{0.10, 0.5, 0.2}}});
  EXPECT_NEAR(s2[0][0], 1.01, 1e-12);
  EXPECT_NEAR(s2[0][1], -0.02, 1e-12);  // crossed lo y
  EXPECT_NEAR(s2[1][0], 1.10, 1e-12);
  // Particle 1 leaves (not in the sample), then comes back: it starts afresh from its wrapped position.
  u.sample({2}, {{{0.02, 0.97, 0.4}}});
  EXPECT_FALSE(u.tracks(1));
  EXPECT_TRUE(u.tracks(2));
  EXPECT_EQ(u.size(), 1u);
  EXPECT_THROW(u.unwrapped(1), InputError);
  EXPECT_NEAR(u.update(1, {0.3, 0.5, 0.2})[0], 0.3, 1e-12);
  u.forget(2);
  EXPECT_FALSE(u.tracks(2));
}

TEST(PeriodicUnwrapper, BadInput) {
  EXPECT_NE(test::error_message([] { PeriodicUnwrapper({0, 0, 0}, {1, 0, 1}, {false, true, false}); })
                .find("periodic axis y"),
            std::string::npos);
  PeriodicUnwrapper ok({0, 0, 0}, {1, 0, 1}, {true, false, false});  // y not periodic: its bounds do not matter
  EXPECT_THROW(ok.sample({1, 1}, {{{0.1, 0, 0}}, {{0.2, 0, 0}}}), InputError);
  EXPECT_THROW(ok.sample({1}, {}), InputError);
  EXPECT_THROW(ok.update(3, {std::nan(""), 0, 0}), InputError);
}

}  // namespace
}  // namespace sievelab
