#pragma once
// Gaussian process regression (Eq. 3.8-3.11, Rasmussen & Williams 2006 ch. 2 and 5):
//   y = h(x)^T beta + f(x),  f ~ GP(0, k(x, x' | theta)),  y_i ~ N(h^T beta + f(x_i), sigma_n^2)
// with a constant basis h(x) = 1 (or none), beta by generalised least squares for the current theta
// (profiled out), and theta, sigma_n^2 by maximising the log marginal likelihood with its analytic gradient
//   d LML / d theta_p = 1/2 tr((a a^T - K_y^-1) dK_y/d theta_p),  a = K_y^-1 (y - H beta)
// using LBFGSpp's bound-constrained L-BFGS-B, from the MATLAB fitrgp default start plus random restarts.
// Prediction: mean h^T beta + k_*^T a (Eq. 3.11); variance k_** - v^T v + sigma_n^2, v = L^-1 k_*.
#include <cstdint>

#include "ml/gpr_kernels.hpp"
#include "ml/learner.hpp"

namespace sievelab::ml {

struct GprOptions {
  GprKernel kernel = GprKernel::squared_exponential;
  bool constant_basis = true;
  bool optimize = true;
  int restarts = 2;  // random restarts in addition to the default start
  std::uint64_t seed = 1;
  // Fixed or starting hyperparameters in log space: kernel theta then log sigma_n^2. Empty = MATLAB's
  // defaults: l = mean feature std, sigma_f^2 = sigma_n^2 = var(y) / 2, alpha = 1.
  Eigen::VectorXd initial;
};

class GaussianProcessRegressor : public Regressor {
 public:
  explicit GaussianProcessRegressor(GprOptions opt = {}) : opt_(std::move(opt)) {}
  std::string kind() const override { return "gpr_" + kernel_name(opt_.kernel); }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  Eigen::VectorXd predict(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXd predict_variance(const Eigen::MatrixXd& X) const override;
  nlohmann::json hyperparameters() const override;
  nlohmann::json to_json() const override;
  static std::unique_ptr<GaussianProcessRegressor> from_json(const nlohmann::json& j);

  // Log marginal likelihood (beta profiled when the basis is constant) and its gradient at log-space
  // parameters `params` = [theta, log sigma_n^2], on the training data given to fit() / set_data().
  double log_marginal_likelihood(const Eigen::VectorXd& params, Eigen::VectorXd* gradient = nullptr) const;
  void set_data(const Eigen::MatrixXd& X, const Eigen::VectorXd& y);
  const Eigen::VectorXd& parameters() const { return params_; }
  const GprOptions& options() const { return opt_; }
  double beta() const { return beta_; }
  double fitted_log_marginal_likelihood() const { return lml_; }
  long gradient_evaluations() const { return evaluations_; }

 private:
  void factorise();  // K_y, Cholesky, beta, alpha at params_
  Eigen::VectorXd default_start() const;

  GprOptions opt_;
  Eigen::MatrixXd X_;
  Eigen::VectorXd y_;
  Eigen::MatrixXd D2_;
  Eigen::VectorXd params_;
  double beta_ = 0.0;
  double lml_ = 0.0;
  Eigen::VectorXd alpha_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  struct Workspace {
    Eigen::MatrixXd K, W, Kinv;
  };
  mutable Workspace workspace_;
  mutable long evaluations_ = 0;  // gradient evaluations of the last fit (reported in hyperparameters)  // scratch of log_marginal_likelihood (not thread-safe across calls)
};
}  // namespace sievelab::ml
