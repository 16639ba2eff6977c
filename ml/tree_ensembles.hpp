#pragma once
// Tree ensembles of Table 6-3 (MATLAB Classification Learner presets):
//   bagged trees:  30 trees on bootstrap resamples, MaxNumSplits = n - 1, prediction by mean class probability;
//   boosted trees: 30 trees, MaxNumSplits = 20, learning rate 0.1, AdaBoost (SAMME; AdaBoost.M1 for two
//                  classes): err_t = sum w [miss], a_t = lr log((1 - err_t)/err_t) + lr log(K - 1),
//                  w <- w exp(a_t [miss]); prediction argmax_c sum_t a_t [h_t(x) = c].
#include <cstdint>

#include "ml/decision_tree.hpp"

namespace sievelab::ml {

class BaggedTreesClassifier : public Classifier {
 public:
  explicit BaggedTreesClassifier(int learners = 30, std::uint64_t seed = 1) : learners_(learners), seed_(seed) {}
  std::string kind() const override { return "bagged_trees"; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override { return {{"learners", learners_}, {"seed", seed_}, {"max_splits", "n-1"}}; }
  nlohmann::json to_json() const override;
  static std::unique_ptr<BaggedTreesClassifier> from_json(const nlohmann::json& j);

 private:
  std::vector<double> mean_probability(const Eigen::RowVectorXd& x) const;
  int learners_;
  std::uint64_t seed_;
  ClassLabels classes_;
  std::vector<Tree> trees_;
};

class BoostedTreesClassifier : public Classifier {
 public:
  explicit BoostedTreesClassifier(int learners = 30, int max_splits = 20, double learning_rate = 0.1)
      : learners_(learners), max_splits_(max_splits), rate_(learning_rate) {}
  std::string kind() const override { return "boosted_trees"; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override {
    return {{"learners", learners_}, {"max_splits", max_splits_}, {"learning_rate", rate_}, {"method", "AdaBoost (SAMME)"}};
  }
  nlohmann::json to_json() const override;
  static std::unique_ptr<BoostedTreesClassifier> from_json(const nlohmann::json& j);

 private:
  std::vector<double> votes(const Eigen::RowVectorXd& x) const;
  int learners_, max_splits_;
  double rate_;
  ClassLabels classes_;
  std::vector<Tree> trees_;
  std::vector<double> weights_;
};
}  // namespace sievelab::ml
