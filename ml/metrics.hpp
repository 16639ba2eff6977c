#pragma once
// Regression and classification metrics of the comparison tables (Tables 3-4, 4-4, 6-3).
#include <Eigen/Dense>
#include <vector>

namespace sievelab::ml {

double rmse(const Eigen::VectorXd& truth, const Eigen::VectorXd& predicted);
// Coefficient of determination R^2 = 1 - SS_res / SS_tot (SS_tot about the mean of `truth`).
double r_squared(const Eigen::VectorXd& truth, const Eigen::VectorXd& predicted);

// Confusion matrix over the sorted class labels `classes`: entry (t, p) counts samples of true class t
// predicted as class p.
struct Confusion {
  std::vector<int> classes;
  Eigen::MatrixXi counts;
  double accuracy() const;
  // For class index c taken as "positive":
  double ppv(int c) const;  // Eq. 6.6: TP / (TP + FP)
  double tpr(int c) const;  // Eq. 6.7: TP / (TP + FN)
};
Confusion confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted);
double accuracy(const std::vector<int>& truth, const std::vector<int>& predicted);
}  // namespace sievelab::ml
