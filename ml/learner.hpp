#pragma once
// The two learner interfaces. Learners see standardised features (the Model in model_file.hpp owns the
// Standardizer); each one serialises its full state to JSON so that a model file is self-describing.
#include <Eigen/Dense>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sievelab::ml {

class Regressor {
 public:
  virtual ~Regressor() = default;
  virtual std::string kind() const = 0;  // registry id, e.g. "gpr_squared_exponential"
  virtual void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) = 0;
  virtual Eigen::VectorXd predict(const Eigen::MatrixXd& X) const = 0;
  // Predictive variance (GPR only); empty vector for learners without one.
  virtual Eigen::VectorXd predict_variance(const Eigen::MatrixXd&) const { return {}; }
  virtual nlohmann::json hyperparameters() const = 0;
  virtual nlohmann::json to_json() const = 0;  // full state; hyperparameters() is a part of it
};

class Classifier {
 public:
  virtual ~Classifier() = default;
  virtual std::string kind() const = 0;
  // labels are integer class labels (any values, e.g. 0 / 1)
  virtual void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) = 0;
  virtual std::vector<int> predict(const Eigen::MatrixXd& X) const = 0;
  // Binary problems: a score that grows with the likelihood of the larger label (for ROC / AUC).
  virtual Eigen::VectorXd score(const Eigen::MatrixXd& X) const = 0;
  virtual nlohmann::json hyperparameters() const = 0;
  virtual nlohmann::json to_json() const = 0;
};

// JSON helpers for Eigen objects (row-major nested arrays for matrices).
nlohmann::json to_json_vector(const Eigen::VectorXd& v);
Eigen::VectorXd vector_from_json(const nlohmann::json& j);
nlohmann::json to_json_matrix(const Eigen::MatrixXd& m);
Eigen::MatrixXd matrix_from_json(const nlohmann::json& j);
}  // namespace sievelab::ml
