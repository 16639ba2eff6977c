#pragma once
// Small systems shared by the DEM tests. References are computed in the tests from closed forms, never from
// the engine.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/simulation.hpp"

namespace sievelab::test {

constexpr double kPi = 3.14159265358979323846;

// The options every DEM test runs with: FP64, or with SIEVELAB_TEST_PRECISION=mixed the FP32 pair-force
// arithmetic (ctest runs the suite both ways: the physics bounds must hold in mixed precision too, issue 9).
inline SimOptions test_options() {
  SimOptions o;
  const char* p = std::getenv("SIEVELAB_TEST_PRECISION");
  if (p && std::strcmp(p, "mixed") == 0) o.precision = Precision::Mixed;
  else if (p && std::strcmp(p, "double") != 0) throw std::runtime_error("SIEVELAB_TEST_PRECISION must be double or mixed");
  // SIEVELAB_TEST_PAIR_BLOCKS=1: the pair forces in colors of blocks of rows wherever the list allows it, also
  // on Serial; =regions: in two regions of rows (SimOptions::pair_blocks, pair_regions; tests/CMakeLists.txt
  // runs the many-particle tests so a second and a third time)
  const char* b = std::getenv("SIEVELAB_TEST_PAIR_BLOCKS");
  if (b && std::strcmp(b, "1") == 0) o.pair_blocks = 1, o.pair_regions = 0;
  else if (b && std::strcmp(b, "regions") == 0) o.pair_blocks = 1, o.pair_regions = 2;
  else if (b && std::strcmp(b, "0") != 0) throw std::runtime_error("SIEVELAB_TEST_PAIR_BLOCKS must be 0, 1 or regions");
  // SIEVELAB_TEST_LIST_LAYOUT=padded|compressed: the neighbour list's layout instead of the backend's choice
  // (SimOptions::compressed_list; tests/CMakeLists.txt runs the list and many-particle tests with the other one)
  const char* l = std::getenv("SIEVELAB_TEST_LIST_LAYOUT");
  if (l && std::strcmp(l, "padded") == 0) o.compressed_list = 0;
  else if (l && std::strcmp(l, "compressed") == 0) o.compressed_list = 1;
  else if (l) throw std::runtime_error("SIEVELAB_TEST_LIST_LAYOUT must be padded or compressed");
  // SIEVELAB_TEST_REDUCTIONS_AS_FOR=1: the step's kernels launched as parallel_for with threshold atomics,
  // as meant for GPUs, also on the host (SimOptions::reductions_as_for; the host's chunked and blocked
  // variants reduce, so they are switched off)
  const char* r = std::getenv("SIEVELAB_TEST_REDUCTIONS_AS_FOR");
  if (r && std::strcmp(r, "1") == 0) o.reductions_as_for = 1, o.pair_chunks = 0, o.kick_drift_chunks = 0, o.pair_blocks = 0;
  else if (r && std::strcmp(r, "0") != 0) throw std::runtime_error("SIEVELAB_TEST_REDUCTIONS_AS_FOR must be 0 or 1");
  return o;
}

struct Props {
  double radius = 1e-3, density = 2500, E = 1e7, poisson = 0.3;
  double gamma_n = 0, mu_s = 0, mu_r = 0;
  DampingLaw law = DampingLaw::Tsuji;
};

inline double mass(const Props& p) { return p.density * 4.0 / 3.0 * kPi * std::pow(p.radius, 3); }
// K = 2E√R̄/(3(1−σ²)) written out independently of contact_law.hpp.
inline double hertz_K(const Props& p, double r_eff) {
  return 2.0 * p.E * std::sqrt(r_eff) / (3.0 * (1.0 - p.poisson * p.poisson));
}

// An open box (no periodic axes) with one material whose every pair uses the law in `p`.
inline SystemSpec empty_system(const Props& p, double half = 0.05) {
  SystemSpec s;
  s.set_box({-half, -half, -half}, {half, half, half}, {false, false, false});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({p.law, p.gamma_n, p.mu_s, p.mu_r});
  s.gravity = {0, 0, 0};
  return s;
}

inline ParticleSpec sphere(const Props& p, std::array<double, 3> x, std::array<double, 3> v = {0, 0, 0}) {
  ParticleSpec q;
  q.x = x;
  q.v = v;
  q.radius = p.radius;
  return q;
}

// The largest |component| of per-row 3-vectors (forces, torques of a snapshot).
inline double largest(const std::vector<std::array<double, 3>>& f) {
  double m = 0;
  for (const auto& r : f)
    for (double c : r) m = std::max(m, std::fabs(c));
  return m;
}

// Largest |a - b| over rows and components, relative to the largest |a|.
inline double relative_difference(const std::vector<std::array<double, 3>>& a,
                                  const std::vector<std::array<double, 3>>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(a[i][c] - b[i][c]));
  return d / largest(a);
}

// 1500 spheres (eleven work items of 128 rows of the host's chunked kick-drift, and a partial one) falling
// onto a floor with random velocities and spins.
inline SystemSpec falling_spheres_on_a_floor() {
  Props p;
  const double side = 0.02;
  SystemSpec s;
  s.set_box({0, 0, 0}, {side, side, 0.04}, {true, true, false});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({DampingLaw::Tsuji, 0.3, 0.3, 0.02});
  s.gravity = {0, 0, -9.81};
  s.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, 0));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1), vel(-0.5, 0.5);
  for (int i = 0; i < 1500; ++i) {
    ParticleSpec q;
    q.radius = 0.4e-3;
    q.x = {side * ((i % 20) + 0.5) / 20, side * (((i / 20) % 20) + 0.5) / 20, 1e-3 + 1e-3 * (i / 400) + 1e-4 * u(rng)};
    q.v = {vel(rng), vel(rng), vel(rng)};
    q.w = {vel(rng) * 200, vel(rng) * 200, vel(rng) * 200};
    s.add_particle(q);
  }
  return s;
}

}  // namespace sievelab::test
