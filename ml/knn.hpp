#pragma once
// k-nearest-neighbour classifiers of Table 6-3 (MATLAB presets, on standardised features):
//   fine k = 1, medium k = 10, coarse k = 100 (Euclidean); cosine k = 10 (1 - cos angle);
//   cubic k = 10 (Minkowski, p = 3); weighted k = 10 (Euclidean, weights 1 / d^2).
// Votes are summed per class; ties go to the smallest label. k is capped at the training size.
#include "ml/class_labels.hpp"
#include "ml/learner.hpp"

namespace sievelab::ml {

enum class KnnDistance { euclidean, cosine, minkowski3 };

class KnnClassifier : public Classifier {
 public:
  KnnClassifier(std::string preset, int k, KnnDistance distance, bool inverse_square_weights)
      : preset_(std::move(preset)), k_(k), distance_(distance), weighted_(inverse_square_weights) {}
  std::string kind() const override { return preset_; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override;
  nlohmann::json to_json() const override;
  static std::unique_ptr<KnnClassifier> from_json(const nlohmann::json& j);

 private:
  std::vector<double> class_votes(const Eigen::RowVectorXd& x) const;
  std::string preset_;
  int k_;
  KnnDistance distance_;
  bool weighted_;
  ClassLabels classes_;
  Eigen::MatrixXd X_;
  std::vector<int> y_;
};
}  // namespace sievelab::ml
