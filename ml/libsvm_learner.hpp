#pragma once
// Support vector machines through LIBSVM (epsilon-SVR and C-SVC) with MATLAB's presets:
//   kernel scale s: Gaussian k = exp(-|x - z|^2 / s^2) -> LIBSVM RBF, gamma = 1 / s^2
//                   polynomial k = (1 + x.z / s^2)^q   -> LIBSVM POLY, gamma = 1 / s^2, coef0 = 1, degree q
//                   linear     k = x.z                 -> LIBSVM LINEAR
//   fine / medium / coarse Gaussian: s = sqrt(P)/4, sqrt(P), 4 sqrt(P) for P predictors.
//   regression: box constraint C = iqr(y) / 1.349 and epsilon = iqr(y) / 13.49 unless given.
#include <memory>

#include "ml/learner.hpp"

struct svm_model;
struct svm_node;

namespace sievelab::ml {

enum class SvmKernel { linear, polynomial, gaussian };

struct SvmOptions {
  SvmKernel kernel = SvmKernel::gaussian;
  int degree = 1;             // polynomial only
  double kernel_scale = 1.0;  // s above (not used by linear)
  double gamma = -1.0;        // > 0: LIBSVM gamma given directly (overrides 1 / s^2; for LIBSVM-style use)
  double box = -1.0;          // C; < 0 = MATLAB default (regression: iqr(y)/1.349, classification: 1)
  double epsilon = -1.0;      // SVR tube; < 0 = iqr(y)/13.49
  double tolerance = 1e-3;    // LIBSVM -e (its default)
  std::string preset;         // registry id, e.g. "svm_medium_gaussian"
};

// MATLAB's interquartile range (linear interpolation between order statistics at (i - 0.5)/n).
double interquartile_range(const Eigen::VectorXd& y);

// One trained LIBSVM model with the node storage it points into.
class LibsvmModel {
 public:
  LibsvmModel();
  ~LibsvmModel();
  LibsvmModel(const LibsvmModel&) = delete;
  LibsvmModel& operator=(const LibsvmModel&) = delete;
  // svm_type: 0 = C-SVC, 3 = epsilon-SVR
  void train(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int svm_type, const SvmOptions& opt, double C, double eps);
  double predict_row(const Eigen::RowVectorXd& x, double* decision = nullptr) const;
  std::string save_text() const;            // LIBSVM's text format (support vectors to 8 digits)
  void load_text(const std::string& text);   // e.g. a model file written by svm-train
  nlohmann::json to_json() const;            // exact: every double kept to 17 digits
  void from_json(const nlohmann::json& j);
  std::vector<int> labels() const;  // LIBSVM label order; binary decision value > 0 means labels()[0]

 private:
  void release();
  svm_model* model_ = nullptr;
  bool owned_by_libsvm_ = true;  // false: model_ points at own_ and its arrays live in the vectors below
  std::vector<double> nodes_;    // svm_node storage (index/value pairs), kept alive while model_ lives
  // storage of a model rebuilt from JSON
  std::unique_ptr<svm_model> own_;
  std::vector<svm_node*> sv_rows_;
  std::vector<std::vector<double>> coef_rows_;
  std::vector<double*> coef_ptrs_;
  std::vector<double> rho_;
  std::vector<int> label_, nsv_;
};

class SvmRegressor : public Regressor {
 public:
  explicit SvmRegressor(SvmOptions opt) : opt_(std::move(opt)) {}
  std::string kind() const override { return opt_.preset; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  Eigen::VectorXd predict(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override;
  nlohmann::json to_json() const override;
  static std::unique_ptr<SvmRegressor> from_json(const nlohmann::json& j);

 private:
  SvmOptions opt_;
  double C_ = 1.0, eps_ = 0.1;
  std::shared_ptr<LibsvmModel> model_;
};

class SvmClassifier : public Classifier {
 public:
  explicit SvmClassifier(SvmOptions opt) : opt_(std::move(opt)) {}
  std::string kind() const override { return opt_.preset; }
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) override;
  std::vector<int> predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd score(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override;
  nlohmann::json to_json() const override;
  static std::unique_ptr<SvmClassifier> from_json(const nlohmann::json& j);

 private:
  SvmOptions opt_;
  double C_ = 1.0;
  std::shared_ptr<LibsvmModel> model_;
};

nlohmann::json svm_options_to_json(const SvmOptions& o);
SvmOptions svm_options_from_json(const nlohmann::json& j);
}  // namespace sievelab::ml
