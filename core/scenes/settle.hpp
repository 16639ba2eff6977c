#pragma once
// Scene "settle" (issue 2, bench/): monodisperse spheres of 2.0 mm, 2500 kg/m³, E = 1e7 Pa, ν = 0.3,
// μs = 0.3, μr = 0.01, Eq. 3.3 damping γn = 0.3 (restitution 0.467), in a box periodic in x and y with a
// floor at z = 0, inserted on a loose simple-cubic lattice (spacing 2.5 mm, first layer at z = 1.25 mm,
// rows filled x fastest) and settled under gravity. bench/liggghts/settle.in mirrors it exactly.
// Sphere k (fill order) is shifted horizontally by A·(2 frac(0.7548776662466927 k) − 1,
// 2 frac(0.5698402909980532 k) − 1), A = 0.1 mm (the R2 low-discrepancy sequence; settle.in uses the same):
// without it, spheres fall straight onto each other and stand in perfect columns.
#include "core/system.hpp"

namespace sievelab {

struct SettleParams {
  int n = 10000;
  double side = 0.040;        // box side in x and y (m)
  double diameter = 0.002;    // m
  double spacing = 0.0025;    // lattice spacing (m)
  double jitter = 0.0001;     // amplitude A of the deterministic horizontal shift (m); 2A < spacing − diameter
  double density = 2500;      // kg/m³
  double youngs_modulus = 1e7;
  double poisson = 0.3;
  double gamma_n = 0.3;
  double mu_s = 0.3;
  double mu_r = 0.01;
};

SystemSpec settle_scene(const SettleParams& p);

}  // namespace sievelab
