#include "ml/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "ml/error.hpp"

namespace sievelab::ml {

double rmse(const Eigen::VectorXd& truth, const Eigen::VectorXd& predicted) {
  if (truth.size() != predicted.size() || truth.size() == 0) throw MlError("rmse: sizes differ or are empty");
  return std::sqrt((truth - predicted).squaredNorm() / static_cast<double>(truth.size()));
}

double r_squared(const Eigen::VectorXd& truth, const Eigen::VectorXd& predicted) {
  if (truth.size() != predicted.size() || truth.size() == 0) throw MlError("r_squared: sizes differ or are empty");
  const double ss_res = (truth - predicted).squaredNorm();
  const double ss_tot = (truth.array() - truth.mean()).square().sum();
  return 1.0 - ss_res / ss_tot;
}

Confusion confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted) {
  if (truth.size() != predicted.size() || truth.empty()) throw MlError("confusion matrix: sizes differ or are empty");
  std::set<int> labels(truth.begin(), truth.end());
  labels.insert(predicted.begin(), predicted.end());
  Confusion c;
  c.classes.assign(labels.begin(), labels.end());
  const auto k = static_cast<Eigen::Index>(c.classes.size());
  c.counts = Eigen::MatrixXi::Zero(k, k);
  auto index = [&](int label) {
    return static_cast<Eigen::Index>(std::lower_bound(c.classes.begin(), c.classes.end(), label) - c.classes.begin());
  };
  for (std::size_t i = 0; i < truth.size(); ++i) ++c.counts(index(truth[i]), index(predicted[i]));
  return c;
}

double Confusion::accuracy() const {
  return static_cast<double>(counts.trace()) / static_cast<double>(counts.sum());
}

double Confusion::ppv(int c) const {
  const double tp = counts(c, c);
  const double predicted_positive = counts.col(c).sum();
  return predicted_positive > 0 ? tp / predicted_positive : 0.0;
}

double Confusion::tpr(int c) const {
  const double tp = counts(c, c);
  const double actual_positive = counts.row(c).sum();
  return actual_positive > 0 ? tp / actual_positive : 0.0;
}

double accuracy(const std::vector<int>& truth, const std::vector<int>& predicted) {
  return confusion_matrix(truth, predicted).accuracy();
}
}  // namespace sievelab::ml
