// Bad input is refused with a message naming the cause; a run that blows up stops with the step, the
// particle ids and the cause.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(InputValidation, MaterialValues) {
  MaterialTable t;
  EXPECT_TRUE(has(error_of([&] { t.add({"a", -1, 1e7, 0.3}); }), "density"));
  EXPECT_TRUE(has(error_of([&] { t.add({"a", 2500, 0, 0.3}); }), "Young's modulus"));
  EXPECT_TRUE(has(error_of([&] { t.add({"a", 2500, 1e7, 0.5}); }), "Poisson ratio"));
  EXPECT_TRUE(has(error_of([&] { t.add({"a", 2500, 1e7, -1.0}); }), "Poisson ratio"));
  EXPECT_TRUE(has(error_of([&] { t.set_default({DampingLaw::Tsuji, -0.1, 0.3, 0}); }), "gamma_n"));
  EXPECT_EQ(error_of([&] { t.add({"a", 2500, 1e7, 0.49}); }), "");
}

TEST(InputValidation, ParticleRadius) {
  Props p;
  SystemSpec s = empty_system(p);
  ParticleSpec q = sphere(p, {0, 0, 0});
  q.radius = 0;
  EXPECT_TRUE(has(error_of([&] { s.add_particle(q); }), "radius"));
  q.radius = -1e-3;
  EXPECT_THROW(s.add_particle(q), InputError);
}

TEST(InputValidation, TimeStepAboveTheLimitIsRefusedUnlessForced) {
  Props p;
  SystemSpec s = empty_system(p);
  s.add_particle(sphere(p, {0, 0, 0}));
  const double rule = time_step_rule(s);
  SimOptions o = test_options();
  o.warn = false;
  o.dt = 3.5 * rule;
  const std::string msg = error_of([&] { Simulation sim(s, o); });
  EXPECT_TRUE(has(msg, "stability limit")) << msg;
  EXPECT_TRUE(has(msg, "dt_rule")) << msg;
  o.force_dt = true;
  EXPECT_EQ(error_of([&] { Simulation sim(s, o); }), "");
  o.force_dt = false;
  o.dt = 2.0 * rule;  // above the rule but under 3×: accepted with a warning
  EXPECT_EQ(error_of([&] { Simulation sim(s, o); }), "");
}

TEST(InputValidation, PeriodicBoxShorterThanTwoCutoffs) {
  Props p;
  SystemSpec s;
  s.set_box({0, 0, 0}, {0.004, 0.05, 0.05}, {true, false, false});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.add_particle(sphere(p, {0.002, 0.02, 0.02}));
  EXPECT_TRUE(has(error_of([&] { Simulation sim(s, test_options()); }), "periodic axis x"));
}

TEST(InputValidation, ExcessiveOverlapStopsWithTheParticleIds) {
  Props p;
  SystemSpec s = empty_system(p);
  s.add_particle(sphere(p, {0, 0, 0}));
  s.add_particle(sphere(p, {0.6 * 2 * p.radius, 0, 0}));  // overlap 40 % of a diameter
  const std::string msg = error_of([&] { Simulation sim(s, test_options()); });
  EXPECT_TRUE(has(msg, "overlap")) << msg;
  EXPECT_TRUE(has(msg, "particles 0 and 1")) << msg;
  EXPECT_TRUE(has(msg, "step 0")) << msg;
}

TEST(InputValidation, NonFiniteStateStopsTheRunNamingStepAndParticle) {
  Props p;
  SystemSpec s = empty_system(p);
  s.add_particle(sphere(p, {0, 0, 0}));
  s.add_particle(sphere(p, {0.01, 0, 0}));
  Simulation sim(s, test_options());
  sim.step(3);
  sim.set_velocity(1, {std::nan(""), 0, 0});
  const std::string msg = error_of([&] { sim.step(1); });
  EXPECT_TRUE(has(msg, "step 4")) << msg;
  EXPECT_TRUE(has(msg, "particle(s) 1")) << msg;
}

TEST(InputValidation, TimeStepBlowUpIsCaught) {
  // A forced dt 50× the rule makes a head-on impact overshoot: the monitor stops it by overlap or NaN.
  Props p;
  SystemSpec s = empty_system(p);
  s.add_particle(sphere(p, {-1.05e-3, 0, 0}, {1.0, 0, 0}));
  s.add_particle(sphere(p, {1.05e-3, 0, 0}, {-1.0, 0, 0}));
  SimOptions o = test_options();
  o.dt = 50 * time_step_rule(s);
  o.force_dt = true;
  o.warn = false;
  Simulation sim(s, o);
  EXPECT_THROW(sim.step(100), SimulationError);
}

TEST(InputValidation, OverlapNamesTheContactNotASphereOfAnotherScene) {
  // Spheres 0 and 1 (scene 0) overlap by 30 % of a diameter, above the 20 % limit; sphere 2 sits exactly on
  // sphere 0 but belongs to scene 1 (batched scenes share the space and never touch). The error names the
  // real contact, 0 and 1, with its overlap.
  Props p;
  SystemSpec s = empty_system(p);
  s.add_particle(sphere(p, {0, 0, 0}));
  s.add_particle(sphere(p, {1.4e-3, 0, 0}));
  ParticleSpec other = sphere(p, {0, 0, 0});
  other.scene_id = 1;
  s.add_particle(other);
  SimOptions o = test_options();
  o.warn = false;
  const std::string msg = error_of([&] { Simulation sim(s, o); });
  EXPECT_TRUE(has(msg, "overlap of 30 %")) << msg;
  EXPECT_TRUE(has(msg, "between particles 0 and 1")) << msg;
}
