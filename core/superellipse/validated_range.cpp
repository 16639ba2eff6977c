#include "core/superellipse/validated_range.hpp"

#include <algorithm>
#include <cstdio>

namespace sievelab::superellipse {

bool ShapeRange::contains(const Shape& s) const {
  // A relative tolerance of 1e-9: a shape scaled to its circumscribed diameter (a/b = 3.0000000000000004 for
  // alpha = 3) is the shape the range was measured for.
  const double alpha = std::max(s.a, s.b) / std::min(s.a, s.b);
  const double tol = 1e-9;
  return s.eta >= eta_min * (1 - tol) && s.eta <= eta_max * (1 + tol) && alpha >= alpha_min * (1 - tol) &&
         alpha <= alpha_max * (1 + tol);
}

std::string ShapeRange::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "eta in [%g, %g] and aspect ratio in [%g, %g]", eta_min, eta_max, alpha_min,
                alpha_max);
  return buf;
}

ShapeRange table_validated_range() { return {1.5, 3.0, 1.0, 3.0}; }
ShapeRange solver_validated_range() { return {1.2, 10.0, 1.0, 5.0}; }

namespace {
std::string shape_text(const Shape& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(eta = %g, aspect ratio = %g)", s.eta, std::max(s.a, s.b) / std::min(s.a, s.b));
  return buf;
}
}  // namespace

ContactModelDecision choose_contact_model(const ShapePair& shapes, double lambda) {
  const std::string pair = "shape pair " + shape_text(shapes.i) + " / " + shape_text(shapes.j);
  const ShapeRange solver = solver_validated_range();
  if (!solver.contains(shapes.i) || !solver.contains(shapes.j))
    return {ContactModel::refused, "superellipse: " + pair +
                                       " is outside the range where the contact solver is "
                                       "validated (" +
                                       solver.describe() + ")"};
  const ShapeRange table = table_validated_range();
  char lam[32], lam_max[32];
  std::snprintf(lam, sizeof lam, "%g", lambda);
  std::snprintf(lam_max, sizeof lam_max, "%g", kTableValidatedLambdaMax);
  if (table.contains(shapes.i) && table.contains(shapes.j) && lambda > 0.0 && lambda <= kTableValidatedLambdaMax)
    return {ContactModel::fourier_table, ""};
  return {ContactModel::exact_solver, "superellipse: the Fourier table is validated only for " + table.describe() +
                                          " with lambda <= " + lam_max + "; " + pair + " at lambda = " + lam +
                                          " uses the exact common-normal solver for its contacts instead"};
}

}  // namespace sievelab::superellipse
