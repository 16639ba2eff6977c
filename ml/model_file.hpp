#pragma once
// A trained model with everything needed to use it again: the learner and its hyperparameters, the feature
// names, units and training ranges, the feature standardisation, and one learner per target (multi-output
// targets P1..P6 are one model per output). Stored as JSON:
//   {"format": "sievelab-model", "version": 1, "task", "learner", "features": [{name, unit, min, max}],
//    "targets": [{name, unit}], "standardizer", "outputs": [learner state per target]}
#include <memory>
#include <string>
#include <vector>

#include "ml/learner_registry.hpp"
#include "ml/standardizer.hpp"
#include "ml/table.hpp"

namespace sievelab::ml {

constexpr int kModelFileVersion = 1;

struct FeatureInfo {
  std::string name, unit;
  double min = 0.0, max = 0.0;
};

struct ColumnInfo {
  std::string name, unit;
};

class Model {
 public:
  // Train `learner` on all rows of `table`.
  static Model train(Task task, const std::string& learner, const Table& table, const std::vector<std::string>& features,
                     const std::vector<std::string>& targets, const LearnerSettings& settings = {});
  static Model from_json(const nlohmann::json& j, const std::string& source);
  static Model load(const std::string& path);
  nlohmann::json to_json() const;
  void save(const std::string& path) const;  // atomic

  Task task() const { return task_; }
  const std::string& learner() const { return learner_; }
  const std::vector<FeatureInfo>& features() const { return features_; }
  const std::vector<ColumnInfo>& targets() const { return targets_; }

  // X holds raw (unstandardised) features in the model's feature order. Regression: one column per target.
  Eigen::MatrixXd predict(const Eigen::MatrixXd& X) const;
  Eigen::MatrixXd predict_std(const Eigen::MatrixXd& X) const;  // GPR predictive std; empty for others
  std::vector<int> classify(const Eigen::MatrixXd& X) const;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const;
  // One message per (row, feature) outside the training range.
  std::vector<std::string> range_warnings(const Eigen::MatrixXd& X) const;
  std::vector<std::string> feature_names() const;

 private:
  Task task_ = Task::regression;
  std::string learner_;
  std::vector<FeatureInfo> features_;
  std::vector<ColumnInfo> targets_;
  Standardizer standardizer_;
  std::vector<std::shared_ptr<Regressor>> regressors_;
  std::shared_ptr<Classifier> classifier_;
};

// Integer class labels from a target column; throws when a value is not an integer.
std::vector<int> labels_from_column(const Eigen::VectorXd& column, const std::string& name);
}  // namespace sievelab::ml
