#pragma once
// Feature standardisation z = (x - mean) / std (sample std, n - 1), recorded in every model file.
// A constant column keeps std = 1 so that it maps to 0 rather than NaN.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace sievelab::ml {

struct Standardizer {
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd scale;

  static Standardizer fit(const Eigen::MatrixXd& X);
  static Standardizer identity(Eigen::Index columns);
  Eigen::MatrixXd apply(const Eigen::MatrixXd& X) const;
  nlohmann::json to_json() const;
  static Standardizer from_json(const nlohmann::json& j);
};

// Rows of X picked by index.
Eigen::MatrixXd take_rows(const Eigen::MatrixXd& X, const std::vector<int>& rows);
Eigen::VectorXd take_rows(const Eigen::VectorXd& y, const std::vector<int>& rows);
}  // namespace sievelab::ml
