#pragma once
// Which contact model a shape pair may use (issue 5, section 4). Measured by bench/superellipse
// (bench/results/superellipse_*.json):
//  - the Fourier table meets the thesis's accuracy (Figure 7-8: mean h_max error < 0.006 D and mean n1 error
//    < 2 degrees at lambda = 0.02) for eta in [1.5, 3] and aspect ratio in [1, 3]; outside it the mean n1 error
//    reaches 2-2.6 degrees (eta = 1.5 with alpha >= 4, eta >= 5) and the worst-case normal errors 20-60 degrees;
//  - the exact common-normal solver converged for every tested pair with eta in [1.2, 10] and aspect ratio in
//    [1, 5] (no failure in 50 000 random and aligned pairs), and was not tested beyond.
// Policy: the table inside its range; the exact solver, with a warning naming the table's range, outside it but
// inside the solver's range; refusal (an error naming the solver's range) beyond that.
#include <string>

#include "core/superellipse/overlap_database.hpp"

namespace sievelab::superellipse {

struct ShapeRange {
  double eta_min, eta_max;      // squareness
  double alpha_min, alpha_max;  // aspect ratio max(a, b) / min(a, b)
  bool contains(const Shape& s) const;
  std::string describe() const;
};

ShapeRange table_validated_range();   // eta in [1.5, 3], alpha in [1, 3]
ShapeRange solver_validated_range();  // eta in [1.2, 10], alpha in [1, 5]
constexpr double kTableValidatedLambdaMax = 0.02;

enum class ContactModel { fourier_table, exact_solver, refused };

struct ContactModelDecision {
  ContactModel model;
  std::string message;  // empty for the table; the warning (exact_solver) or the error (refused) otherwise
};

ContactModelDecision choose_contact_model(const ShapePair& shapes, double lambda);

}  // namespace sievelab::superellipse
