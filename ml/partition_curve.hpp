#pragma once
// Partition (Tromp) curve utilities: the fraction of each size class reporting to the overflow,
// the cut sizes d25, d50, d75 by linear interpolation along the curve, and the probable error
// Ep = 0.5 (d75 - d25) (Eq. 2.6). Shared by the process models here and by the DEM analyses.
#include <Eigen/Dense>

namespace sievelab::ml {

// E_i = O_i / F_i; classes with no feed get NaN.
Eigen::VectorXd partition_curve(const Eigen::VectorXd& feed, const Eigen::VectorXd& overflow);

// Size at which the curve (sizes ascending) first reaches `level`, by linear interpolation between the two
// bracketing classes. Throws when the curve never crosses `level`. NaN entries are skipped.
double size_at_partition(const Eigen::VectorXd& sizes, const Eigen::VectorXd& curve, double level);

struct CutSizes {
  double d25 = 0.0, d50 = 0.0, d75 = 0.0;
  double ep = 0.0;  // Eq. 2.6
};
CutSizes cut_sizes(const Eigen::VectorXd& sizes, const Eigen::VectorXd& curve);
double probable_error(double d25, double d75);  // Eq. 2.6
}  // namespace sievelab::ml
