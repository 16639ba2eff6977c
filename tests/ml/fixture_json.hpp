#pragma once
// Loading the JSON fixtures made by the scripts in fixtures/.
#include <Eigen/Dense>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "ml_fixture_dir.hpp"

namespace sievelab::ml::testing {

inline nlohmann::json load_fixture(const std::string& name) {
  const std::string path = std::string(SIEVELAB_ML_FIXTURES) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("missing fixture " + path);
  nlohmann::json j;
  in >> j;
  return j;
}

inline Eigen::MatrixXd matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = rows.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>();
  return m;
}

inline Eigen::VectorXd vector(const nlohmann::json& v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = v.at(static_cast<std::size_t>(i)).get<double>();
  return out;
}
}  // namespace sievelab::ml::testing
