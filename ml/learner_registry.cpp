#include "ml/learner_registry.hpp"

#include <cmath>

#include "ml/decision_tree.hpp"
#include "ml/discriminant.hpp"
#include "ml/error.hpp"
#include "ml/gpr.hpp"
#include "ml/knn.hpp"
#include "ml/libsvm_learner.hpp"
#include "ml/linear_models.hpp"
#include "ml/stepwise_linear.hpp"
#include "ml/tree_ensembles.hpp"

namespace sievelab::ml {

std::string task_name(Task t) { return t == Task::regression ? "regression" : "classification"; }

Task task_from_name(const std::string& name) {
  if (name == "regression") return Task::regression;
  if (name == "classification") return Task::classification;
  throw MlError("unknown task '" + name + "' (expected regression or classification)");
}

const std::vector<LearnerInfo>& learners(Task task) {
  static const std::vector<LearnerInfo> regression = {
      {"linear", "Linear regression"},
      {"interaction_linear", "Interaction linear regression"},
      {"robust_linear", "Robust linear regression"},
      {"stepwise_linear", "Stepwise linear regression"},
      {"gpr_rational_quadratic", "Rational quadratic GPR"},
      {"gpr_squared_exponential", "Squared exponential GPR"},
      {"gpr_matern52", "Matern 5/2 GPR"},
      {"gpr_exponential", "Exponential GPR"},
      {"svm_linear", "Linear SVM"},
      {"svm_quadratic", "Quadratic SVM"},
      {"svm_cubic", "Cubic SVM"},
      {"svm_fine_gaussian", "Fine Gaussian SVM"},
      {"svm_medium_gaussian", "Medium Gaussian SVM"},
      {"svm_coarse_gaussian", "Coarse Gaussian SVM"},
  };
  static const std::vector<LearnerInfo> classification = {
      {"linear_discriminant", "Linear discriminant"},
      {"tree_fine", "Fine Tree"},
      {"tree_medium", "Medium Tree"},
      {"tree_coarse", "Coarse Tree"},
      {"svm_linear", "Linear SVM"},
      {"svm_quadratic", "Quadratic SVM"},
      {"svm_cubic", "Cubic SVM"},
      {"svm_fine_gaussian", "Fine Gaussian SVM"},
      {"svm_medium_gaussian", "Medium Gaussian SVM"},
      {"svm_coarse_gaussian", "Coarse Gaussian SVM"},
      {"knn_fine", "Fine KNN"},
      {"knn_medium", "Medium KNN"},
      {"knn_coarse", "Coarse KNN"},
      {"knn_cosine", "Cosine KNN"},
      {"knn_cubic", "Cubic KNN"},
      {"knn_weighted", "Weighted KNN"},
      {"boosted_trees", "Ensemble Boosted Trees"},
      {"bagged_trees", "Ensemble Bagged Trees"},
  };
  return task == Task::regression ? regression : classification;
}

const LearnerInfo& learner_info(Task task, const std::string& id) {
  std::string known;
  for (const auto& l : learners(task)) {
    if (l.id == id) return l;
    known += (known.empty() ? "" : ", ") + l.id;
  }
  throw MlError("unknown " + task_name(task) + " learner '" + id + "' (known: " + known + ")");
}

namespace {
// MATLAB presets for the SVM rows; P = number of predictors.
SvmOptions svm_preset(const std::string& id, int P) {
  SvmOptions o;
  o.preset = id;
  const double rp = std::sqrt(static_cast<double>(P));
  if (id == "svm_linear") o.kernel = SvmKernel::linear;
  else if (id == "svm_quadratic") o.kernel = SvmKernel::polynomial, o.degree = 2;
  else if (id == "svm_cubic") o.kernel = SvmKernel::polynomial, o.degree = 3;
  else if (id == "svm_fine_gaussian") o.kernel_scale = rp / 4.0;
  else if (id == "svm_medium_gaussian") o.kernel_scale = rp;
  else if (id == "svm_coarse_gaussian") o.kernel_scale = 4.0 * rp;
  else throw MlError("unknown SVM preset '" + id + "'");
  return o;
}
}  // namespace

std::unique_ptr<Regressor> make_regressor(const std::string& id, int predictors, const LearnerSettings& s) {
  learner_info(Task::regression, id);
  if (id == "linear") return std::make_unique<LinearRegressor>(false);
  if (id == "interaction_linear") return std::make_unique<LinearRegressor>(true);
  if (id == "robust_linear") return std::make_unique<RobustLinearRegressor>();
  if (id == "stepwise_linear") return std::make_unique<StepwiseLinearRegressor>();
  if (id.rfind("gpr_", 0) == 0) {
    GprOptions o;
    o.kernel = kernel_from_name(id.substr(4));
    o.restarts = s.gpr_restarts;
    o.seed = s.seed;
    return std::make_unique<GaussianProcessRegressor>(o);
  }
  return std::make_unique<SvmRegressor>(svm_preset(id, predictors));
}

std::unique_ptr<Classifier> make_classifier(const std::string& id, int predictors, const LearnerSettings& s) {
  learner_info(Task::classification, id);
  if (id == "linear_discriminant") return std::make_unique<LinearDiscriminantClassifier>();
  if (id == "tree_fine") return std::make_unique<DecisionTreeClassifier>(id, 100);
  if (id == "tree_medium") return std::make_unique<DecisionTreeClassifier>(id, 20);
  if (id == "tree_coarse") return std::make_unique<DecisionTreeClassifier>(id, 4);
  if (id == "knn_fine") return std::make_unique<KnnClassifier>(id, 1, KnnDistance::euclidean, false);
  if (id == "knn_medium") return std::make_unique<KnnClassifier>(id, 10, KnnDistance::euclidean, false);
  if (id == "knn_coarse") return std::make_unique<KnnClassifier>(id, 100, KnnDistance::euclidean, false);
  if (id == "knn_cosine") return std::make_unique<KnnClassifier>(id, 10, KnnDistance::cosine, false);
  if (id == "knn_cubic") return std::make_unique<KnnClassifier>(id, 10, KnnDistance::minkowski3, false);
  if (id == "knn_weighted") return std::make_unique<KnnClassifier>(id, 10, KnnDistance::euclidean, true);
  if (id == "boosted_trees") return std::make_unique<BoostedTreesClassifier>();
  if (id == "bagged_trees") return std::make_unique<BaggedTreesClassifier>(30, s.seed);
  return std::make_unique<SvmClassifier>(svm_preset(id, predictors));
}

std::unique_ptr<Regressor> regressor_from_json(const nlohmann::json& j) {
  const auto id = j.at("kind").get<std::string>();
  learner_info(Task::regression, id);
  if (id == "linear" || id == "interaction_linear") return LinearRegressor::from_json(j);
  if (id == "robust_linear") return RobustLinearRegressor::from_json(j);
  if (id == "stepwise_linear") return StepwiseLinearRegressor::from_json(j);
  if (id.rfind("gpr_", 0) == 0) return GaussianProcessRegressor::from_json(j);
  return SvmRegressor::from_json(j);
}

std::unique_ptr<Classifier> classifier_from_json(const nlohmann::json& j) {
  const auto id = j.at("kind").get<std::string>();
  learner_info(Task::classification, id);
  if (id == "linear_discriminant") return LinearDiscriminantClassifier::from_json(j);
  if (id.rfind("tree_", 0) == 0) return DecisionTreeClassifier::from_json(j);
  if (id.rfind("knn_", 0) == 0) return KnnClassifier::from_json(j);
  if (id == "boosted_trees") return BoostedTreesClassifier::from_json(j);
  if (id == "bagged_trees") return BaggedTreesClassifier::from_json(j);
  return SvmClassifier::from_json(j);
}
}  // namespace sievelab::ml
