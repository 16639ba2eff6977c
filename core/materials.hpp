#pragma once
// Materials and the material-pair table (the thesis uses different values particle–particle and
// particle–wall, Table 4-2).
#include <string>
#include <vector>

#include "kokkos_kernels/contact_law.hpp"

namespace sievelab {

struct Material {
  std::string name;
  double density = 0;         // kg/m³
  double youngs_modulus = 0;  // Pa
  double poisson = 0;         // (−1, 0.5)
};

struct PairLaw {
  DampingLaw damping = DampingLaw::Tsuji;
  double gamma_n = 0;  // Eq. 3.3: dimensionless; Eq. 4.3: s
  double mu_s = 0;
  double mu_r = 0;
};

class MaterialTable {
 public:
  // Validates and adds a material; returns its index.
  int add(const Material& m);
  // Sets the law of a pair (symmetric). Pairs never set use `default_law`.
  void set_pair(int a, int b, const PairLaw& law);
  void set_default(const PairLaw& law);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int i) const { return materials_.at(i); }
  PairLaw law(int a, int b) const;
  PairCoeffs coeffs(int a, int b) const;

 private:
  std::vector<Material> materials_;
  std::vector<std::vector<int>> law_index_;
  std::vector<PairLaw> laws_;
  PairLaw default_{};
};

}  // namespace sievelab
