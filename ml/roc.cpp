#include "ml/roc.hpp"

#include <algorithm>
#include <numeric>

#include "ml/error.hpp"

namespace sievelab::ml {

RocCurve roc_curve(const std::vector<bool>& positive, const Eigen::VectorXd& score) {
  const std::size_t n = positive.size();
  if (n != static_cast<std::size_t>(score.size()) || n == 0) throw MlError("roc: sizes differ or are empty");
  const double P = static_cast<double>(std::count(positive.begin(), positive.end(), true));
  const double N = static_cast<double>(n) - P;
  if (P == 0 || N == 0) throw MlError("roc: needs both positive and negative samples");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return score(static_cast<Eigen::Index>(a)) > score(static_cast<Eigen::Index>(b));
  });
  RocCurve r;
  r.fpr.push_back(0.0);
  r.tpr.push_back(0.0);
  r.thresholds.push_back(score.maxCoeff() + 1.0);
  double tp = 0, fp = 0;
  for (std::size_t i = 0; i < n;) {
    const double s = score(static_cast<Eigen::Index>(order[i]));
    // consume all samples tied at this score: one ROC point (ties give a diagonal segment = half credit)
    while (i < n && score(static_cast<Eigen::Index>(order[i])) == s) {
      (positive[order[i]] ? tp : fp) += 1.0;
      ++i;
    }
    r.fpr.push_back(fp / N);
    r.tpr.push_back(tp / P);
    r.thresholds.push_back(s);
  }
  for (std::size_t k = 1; k < r.fpr.size(); ++k)
    r.auc += (r.fpr[k] - r.fpr[k - 1]) * 0.5 * (r.tpr[k] + r.tpr[k - 1]);
  return r;
}
}  // namespace sievelab::ml
