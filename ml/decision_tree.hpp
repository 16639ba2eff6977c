#pragma once
// Classification tree (CART, Gini's diversity index, binary splits at midpoints between sorted values), grown
// as MATLAB fitctree grows it: layer by layer until MaxNumSplits splits are made, MinParentSize = 10,
// MinLeafSize = 1. Presets of Table 6-3: fine 100, medium 20, coarse 4 splits. Optional sample weights
// (boosting) and bootstrap rows (bagging) are given by the ensembles in tree_ensembles.hpp.
#include "ml/class_labels.hpp"
#include "ml/learner.hpp"

namespace sievelab::ml {

struct TreeNode {
  int feature = -1;  // -1 = leaf
  double threshold = 0.0;
  int left = -1, right = -1;
  std::vector<double> probability;  // weighted class fractions at the node
};

// A fitted tree over class indices 0..K-1 (not labels).
struct Tree {
  std::vector<TreeNode> nodes;
  const TreeNode& leaf(const Eigen::RowVectorXd& x) const;
};

Tree grow_tree(const Eigen::MatrixXd& X, const std::vector<int>& y_index, int classes, const Eigen::VectorXd& weights,
               int max_splits, int min_parent = 10);
nlohmann::json tree_to_json(const Tree& t);
Tree tree_from_json(const nlohmann::json& j);

class DecisionTreeClassifier : public Classifier {
 public:
  DecisionTreeClassifier(std::string preset, int max_splits) : preset_(std::move(preset)), max_splits_(max_splits) {}
  std::string kind() const override { return preset_; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override { return {{"split_criterion", "gdi"}, {"max_splits", max_splits_}}; }
  nlohmann::json to_json() const override;
  static std::unique_ptr<DecisionTreeClassifier> from_json(const nlohmann::json& j);
  int split_count() const;

 private:
  std::string preset_;
  int max_splits_;
  ClassLabels classes_;
  Tree tree_;
};
}  // namespace sievelab::ml
