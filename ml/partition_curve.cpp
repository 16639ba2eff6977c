#include "ml/partition_curve.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "ml/error.hpp"

namespace sievelab::ml {

Eigen::VectorXd partition_curve(const Eigen::VectorXd& feed, const Eigen::VectorXd& overflow) {
  if (feed.size() != overflow.size()) throw MlError("partition curve: feed and overflow have different class counts");
  Eigen::VectorXd e(feed.size());
  for (Eigen::Index i = 0; i < feed.size(); ++i)
    e(i) = feed(i) > 0 ? overflow(i) / feed(i) : std::numeric_limits<double>::quiet_NaN();
  return e;
}

double size_at_partition(const Eigen::VectorXd& sizes, const Eigen::VectorXd& curve, double level) {
  if (sizes.size() != curve.size()) throw MlError("partition curve: sizes and curve differ in length");
  Eigen::Index prev = -1;
  for (Eigen::Index i = 0; i < curve.size(); ++i) {
    if (std::isnan(curve(i))) continue;
    if (curve(i) == level) return sizes(i);
    if (prev >= 0 && (curve(prev) - level) * (curve(i) - level) < 0) {
      const double t = (level - curve(prev)) / (curve(i) - curve(prev));
      return sizes(prev) + t * (sizes(i) - sizes(prev));
    }
    prev = i;
  }
  throw MlError("partition curve never reaches " + std::to_string(level) + " over the given size classes");
}

double probable_error(double d25, double d75) { return 0.5 * (d75 - d25); }  // Eq. 2.6

CutSizes cut_sizes(const Eigen::VectorXd& sizes, const Eigen::VectorXd& curve) {
  CutSizes c;
  c.d25 = size_at_partition(sizes, curve, 0.25);
  c.d50 = size_at_partition(sizes, curve, 0.50);
  c.d75 = size_at_partition(sizes, curve, 0.75);
  c.ep = probable_error(c.d25, c.d75);
  return c;
}
}  // namespace sievelab::ml
