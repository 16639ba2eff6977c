#pragma once
// Linear discriminant analysis (Table 6-3 "Linear discriminant"): class means, one pooled covariance
// S = sum_c sum_{i in c} (x_i - m_c)(x_i - m_c)^T / (n - K), empirical priors; the class maximising
// log prior_c - 1/2 (x - m_c)^T S^-1 (x - m_c) wins. Score = posterior of the largest label.
#include "ml/class_labels.hpp"
#include "ml/learner.hpp"

namespace sievelab::ml {

class LinearDiscriminantClassifier : public Classifier {
 public:
  std::string kind() const override { return "linear_discriminant"; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override { return {{"covariance", "pooled"}}; }
  nlohmann::json to_json() const override;
  static std::unique_ptr<LinearDiscriminantClassifier> from_json(const nlohmann::json& j);

 private:
  Eigen::VectorXd log_posterior_unnormalised(const Eigen::RowVectorXd& x) const;
  ClassLabels classes_;
  Eigen::MatrixXd means_;          // K x d
  Eigen::MatrixXd inv_cov_;        // d x d
  Eigen::VectorXd log_priors_;
};
}  // namespace sievelab::ml
