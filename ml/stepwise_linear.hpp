#pragma once
// Stepwise linear regression as MATLAB's Regression Learner runs it (stepwiselm): start from the linear
// model, upper model = all pairwise interactions, add the candidate term with the smallest F-test p-value
// while p < p_enter (0.05), otherwise remove the term with the largest p-value while p > p_remove (0.10).
// Hierarchy is kept: a main effect is not removed while an interaction containing it is in the model.
#include "ml/linear_models.hpp"

namespace sievelab::ml {

class StepwiseLinearRegressor : public LinearRegressor {
 public:
  StepwiseLinearRegressor() : LinearRegressor(false) {}
  std::string kind() const override { return "stepwise_linear"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  nlohmann::json hyperparameters() const override {
    return {{"start", "linear"}, {"upper", "interactions"}, {"p_enter", p_enter_}, {"p_remove", p_remove_}};
  }
  nlohmann::json to_json() const override;
  static std::unique_ptr<StepwiseLinearRegressor> from_json(const nlohmann::json& j);
  const std::vector<LinearTerm>& terms() const { return terms_; }

 private:
  double p_enter_ = 0.05;
  double p_remove_ = 0.10;
};

// p-value of the partial F-test for one term: F = (SSE_small - SSE_big) / (SSE_big / df), F(1, df).
double partial_f_pvalue(double sse_small, double sse_big, double df_big);
}  // namespace sievelab::ml
