#pragma once
// ROC curve (false positive rate against true positive rate, Eq. 6.7) and its area, for a binary problem
// with a real-valued score (larger = more likely positive).
#include <Eigen/Dense>
#include <vector>

namespace sievelab::ml {

struct RocCurve {
  std::vector<double> fpr;
  std::vector<double> tpr;
  std::vector<double> thresholds;
  double auc = 0.0;  // trapezoidal area; ties in the score count one half (equals the Mann-Whitney U / (P N))
};

RocCurve roc_curve(const std::vector<bool>& positive, const Eigen::VectorXd& score);
}  // namespace sievelab::ml
