#include "core/format_number.hpp"
#include "core/materials.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}
std::string num(double v) { return format_number(v, 6); }
void validate(const PairLaw& l) {
  require(std::isfinite(l.gamma_n) && l.gamma_n >= 0, "damping coefficient gamma_n = " + num(l.gamma_n) + " must be >= 0");
  require(std::isfinite(l.mu_s) && l.mu_s >= 0, "sliding friction mu_s = " + num(l.mu_s) + " must be >= 0");
  require(std::isfinite(l.mu_r) && l.mu_r >= 0, "rolling friction mu_r = " + num(l.mu_r) + " must be >= 0");
}
}  // namespace

int MaterialTable::add(const Material& m) {
  const std::string who = "material '" + m.name + "': ";
  require(std::isfinite(m.density) && m.density > 0, who + "density = " + num(m.density) + " must be > 0 (kg/m^3)");
  require(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0,
          who + "Young's modulus = " + num(m.youngs_modulus) + " must be > 0 (Pa)");
  require(std::isfinite(m.poisson) && m.poisson > -1.0 && m.poisson < 0.5,
          who + "Poisson ratio = " + num(m.poisson) + " must lie in (-1, 0.5)");
  materials_.push_back(m);
  for (auto& row : law_index_) row.push_back(-1);
  law_index_.emplace_back(materials_.size(), -1);
  return size() - 1;
}

void MaterialTable::set_pair(int a, int b, const PairLaw& law) {
  require(a >= 0 && a < size() && b >= 0 && b < size(), "material pair (" + std::to_string(a) + ", " +
                                                            std::to_string(b) + ") names an unknown material");
  validate(law);
  laws_.push_back(law);
  law_index_[a][b] = law_index_[b][a] = static_cast<int>(laws_.size()) - 1;
}

void MaterialTable::set_default(const PairLaw& law) {
  validate(law);
  default_ = law;
}

PairLaw MaterialTable::law(int a, int b) const {
  const int k = law_index_.at(a).at(b);
  return k < 0 ? default_ : laws_[k];
}

PairCoeffs MaterialTable::coeffs(int a, int b) const {
  const Material& ma = material(a);
  const Material& mb = material(b);
  const PairLaw l = law(a, b);
  PairCoeffs c;
  // E/(1−σ²) of the pair: 2 / ((1−σa²)/Ea + (1−σb²)/Eb), exactly E/(1−σ²) for one material (Eq. 3.3).
  c.e_eff = 2.0 / ((1 - ma.poisson * ma.poisson) / ma.youngs_modulus + (1 - mb.poisson * mb.poisson) / mb.youngs_modulus);
  const double s = 0.5 * (ma.poisson + mb.poisson);
  c.shear_ratio = (2.0 - s) / (2.0 * (1.0 - s));  // Eq. 4.4
  c.gamma_n = l.gamma_n;
  c.mu_s = l.mu_s;
  c.mu_r = l.mu_r;
  c.damping = static_cast<double>(l.damping);
  return c;
}

}  // namespace sievelab
