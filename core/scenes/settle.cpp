#include "core/scenes/settle.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace sievelab {

SystemSpec settle_scene(const SettleParams& p) {
  if (p.n <= 0) throw InputError("settle: n = " + std::to_string(p.n) + " must be > 0");
  if (!(p.spacing - 2 * p.jitter >= p.diameter))
    throw InputError("settle: lattice spacing minus jitter must be at least one diameter");
  const int per_row = static_cast<int>(std::floor(p.side / p.spacing + 1e-9));
  if (per_row < 1) throw InputError("settle: the box side is smaller than the lattice spacing");
  const int per_layer = per_row * per_row;
  const int layers = (p.n + per_layer - 1) / per_layer;
  SystemSpec s;
  const double top = 0.5 * p.spacing + layers * p.spacing;
  s.set_box({0, 0, 0}, {p.side, p.side, top}, {true, true, false});
  const int mat = s.materials.add({"glass", p.density, p.youngs_modulus, p.poisson});
  s.materials.set_default({DampingLaw::Tsuji, p.gamma_n, p.mu_s, p.mu_r});
  s.add_wall(plane_wall({0, 0, 0}, {0, 0, 1}, mat));
  for (int k = 0; k < p.n; ++k) {
    const int layer = k / per_layer, in_layer = k % per_layer;
    ParticleSpec q;
    auto frac = [](double v) { return v - std::floor(v); };
    q.x = {(in_layer % per_row + 0.5) * p.spacing + p.jitter * (2 * frac(0.7548776662466927 * k) - 1),
           (in_layer / per_row + 0.5) * p.spacing + p.jitter * (2 * frac(0.5698402909980532 * k) - 1),
           0.5 * p.spacing + layer * p.spacing};
    q.radius = 0.5 * p.diameter;
    s.add_particle(q);
  }
  return s;
}

}  // namespace sievelab
