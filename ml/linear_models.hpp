#pragma once
// Linear-model rows of Tables 3-4 / 4-4: linear, interaction linear, robust linear (bisquare IRLS).
// Stepwise linear is in stepwise_linear.hpp. Least squares by Eigen's column-pivoting QR.
#include "ml/learner.hpp"

namespace sievelab::ml {

// A model term: main effect x_a (b < 0) or interaction x_a * x_b. The intercept is always present.
struct LinearTerm {
  int a = 0;
  int b = -1;
};
std::vector<LinearTerm> main_effect_terms(int predictors);
std::vector<LinearTerm> interaction_terms(int predictors);  // main effects + all pairs a < b
Eigen::MatrixXd design_matrix(const Eigen::MatrixXd& X, const std::vector<LinearTerm>& terms);
Eigen::VectorXd least_squares(const Eigen::MatrixXd& H, const Eigen::VectorXd& y);
nlohmann::json terms_to_json(const std::vector<LinearTerm>& terms);
std::vector<LinearTerm> terms_from_json(const nlohmann::json& j);

// Ordinary least squares on a fixed term list (linear or interaction).
class LinearRegressor : public Regressor {
 public:
  explicit LinearRegressor(bool interactions) : interactions_(interactions) {}
  std::string kind() const override { return interactions_ ? "interaction_linear" : "linear"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  Eigen::VectorXd predict(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override { return {{"interactions", interactions_}}; }
  nlohmann::json to_json() const override;
  static std::unique_ptr<LinearRegressor> from_json(const nlohmann::json& j);
  const Eigen::VectorXd& coefficients() const { return beta_; }

 protected:
  bool interactions_;
  std::vector<LinearTerm> terms_;
  Eigen::VectorXd beta_;
};

// Robust fit with Tukey's bisquare weights by iteratively reweighted least squares (as MATLAB robustfit):
// w = (1 - u^2)^2 for |u| < 1, u = r / (c s sqrt(1 - h)), c = 4.685, s = MAD / 0.6745 of the
// leverage-adjusted residuals.
class RobustLinearRegressor : public LinearRegressor {
 public:
  RobustLinearRegressor() : LinearRegressor(false) {}
  std::string kind() const override { return "robust_linear"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  nlohmann::json hyperparameters() const override { return {{"weight", "bisquare"}, {"tune", tune_}}; }
  nlohmann::json to_json() const override;
  static std::unique_ptr<RobustLinearRegressor> from_json(const nlohmann::json& j);

 private:
  double tune_ = 4.685;
};
}  // namespace sievelab::ml
