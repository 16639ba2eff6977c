#include "ml/gpr.hpp"

#include <LBFGSB.h>

#include <cmath>
#include <limits>
#include <random>

#include "ml/error.hpp"

namespace sievelab::ml {
namespace {
constexpr double kLog2Pi = 1.8378770664093454836;

struct Bounds {
  Eigen::VectorXd lower, upper;
};

// Search box in log space: length scale (standardised features) in [1e-3, 1e3], sigma_f^2 in
// [1e-5, 1e5] var(y), alpha in [1e-3, 1e3], sigma_n^2 in [1e-6, 10] var(y).
Bounds search_box(GprKernel k, double var_y) {
  const int nk = kernel_parameter_count(k);
  Bounds b{Eigen::VectorXd(nk + 1), Eigen::VectorXd(nk + 1)};
  const double lv = std::log(var_y);
  b.lower(0) = std::log(1e-3), b.upper(0) = std::log(1e3);
  b.lower(1) = lv + std::log(1e-5), b.upper(1) = lv + std::log(1e5);
  if (nk == 3) b.lower(2) = std::log(1e-3), b.upper(2) = std::log(1e3);
  b.lower(nk) = lv + std::log(1e-6), b.upper(nk) = lv + std::log(10.0);
  return b;
}

double variance_of(const Eigen::VectorXd& y) {
  const double v = (y.array() - y.mean()).square().sum() / std::max<double>(1.0, static_cast<double>(y.size()) - 1.0);
  return v > 0 ? v : 1.0;
}
}  // namespace

void GaussianProcessRegressor::set_data(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  if (X.rows() != y.size() || X.rows() < 2) throw MlError("GPR needs at least 2 rows with matching targets");
  X_ = X;
  y_ = y;
  D2_ = squared_distances(X_, X_);
}

Eigen::VectorXd GaussianProcessRegressor::default_start() const {
  const int nk = kernel_parameter_count(opt_.kernel);
  Eigen::VectorXd p(nk + 1);
  double mean_std = 0.0;
  for (Eigen::Index j = 0; j < X_.cols(); ++j)
    mean_std += std::sqrt(variance_of(X_.col(j))) / static_cast<double>(X_.cols());
  const double half_var = 0.5 * variance_of(y_);
  p(0) = std::log(mean_std > 0 ? mean_std : 1.0);
  p(1) = std::log(half_var);
  if (nk == 3) p(2) = 0.0;
  p(nk) = std::log(half_var);
  return p;
}

double GaussianProcessRegressor::log_marginal_likelihood(const Eigen::VectorXd& params, Eigen::VectorXd* gradient) const {
  const int nk = kernel_parameter_count(opt_.kernel);
  const Eigen::Index n = X_.rows();
  const Eigen::VectorXd theta = params.head(nk);
  const double noise = std::exp(params(nk));
  Workspace& ws = workspace_;  // n x n buffers reused across evaluations (no large allocation per call)
  kernel_matrix(opt_.kernel, theta, D2_, ws.K);
  ws.W = ws.K;  // K_y, factorised in place below
  ws.W.diagonal().array() += noise;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(ws.W);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  double beta = 0.0;
  if (opt_.constant_basis) {  // GLS estimate of the constant basis coefficient
    const Eigen::VectorXd k1 = llt.solve(Eigen::VectorXd::Ones(n));
    beta = k1.dot(y_) / k1.sum();
  }
  const Eigen::VectorXd r = y_.array() - beta;
  const Eigen::VectorXd a = llt.solve(r);
  const double logdet = 2.0 * ws.W.diagonal().array().log().sum();
  const double lml = -0.5 * r.dot(a) - 0.5 * logdet - 0.5 * static_cast<double>(n) * kLog2Pi;
  if (gradient) {
    // W = a a^T - K_y^-1; beta is at its optimum for this theta, so its dependence drops out.
    // K_y^-1 by two triangular solves on the identity, split into column blocks solved in parallel (Eigen
    // does not thread triangular solves; the blocks are independent right-hand sides)
    ws.Kinv.setIdentity(n, n);
    const Eigen::Index blocks = std::min<Eigen::Index>(n, 8);
#pragma omp parallel for schedule(static) if (n >= 256)
    for (Eigen::Index b = 0; b < blocks; ++b) {
      const Eigen::Index c0 = b * n / blocks, c1 = (b + 1) * n / blocks;
      auto cols = ws.Kinv.middleCols(c0, c1 - c0);
      llt.matrixL().solveInPlace(cols);
      llt.matrixU().solveInPlace(cols);
    }
    ++evaluations_;
    ws.Kinv.noalias() -= a * a.transpose();
    ws.Kinv *= -1.0;
    gradient->resize(nk + 1);
    for (int p = 0; p < nk; ++p) (*gradient)(p) = 0.5 * kernel_gradient_dot(opt_.kernel, theta, D2_, ws.K, ws.Kinv, p);
    (*gradient)(nk) = 0.5 * noise * ws.Kinv.trace();
  }
  return lml;
}

void GaussianProcessRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  set_data(X, y);
  evaluations_ = 0;
  const int nk = kernel_parameter_count(opt_.kernel);
  params_ = opt_.initial.size() == nk + 1 ? opt_.initial : default_start();
  if (opt_.initial.size() != 0 && opt_.initial.size() != nk + 1)
    throw MlError("GPR initial hyperparameters: expected " + std::to_string(nk + 1) + " values for kernel " +
                  kernel_name(opt_.kernel));
  if (opt_.optimize) {
    const Bounds box = search_box(opt_.kernel, variance_of(y_));
    params_ = params_.cwiseMax(box.lower).cwiseMin(box.upper);
    LBFGSpp::LBFGSBParam<double> param;
    param.max_iterations = 200;
    param.epsilon = 1e-6;
    param.epsilon_rel = 1e-6;
    param.past = 1;
    param.delta = 1e-10;
    param.max_linesearch = 40;
    LBFGSpp::LBFGSBSolver<double> solver(param);
    auto objective = [&](const Eigen::VectorXd& p, Eigen::VectorXd& g) {
      const double lml = log_marginal_likelihood(p, &g);
      if (!std::isfinite(lml)) {
        g.setZero(p.size());
        return 1e300;
      }
      g = -g;
      return -lml;
    };
    std::mt19937_64 rng(opt_.seed);
    double best = -std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_p = params_;
    for (int start = 0; start <= opt_.restarts; ++start) {
      Eigen::VectorXd p = params_;
      if (start > 0)  // random restart: uniform in the log search box
        for (Eigen::Index i = 0; i < p.size(); ++i)
          p(i) = std::uniform_real_distribution<double>(box.lower(i), box.upper(i))(rng);
      double value = 0.0;
      try {
        solver.minimize(objective, p, value, box.lower, box.upper);
      } catch (const std::exception&) {
        // line search gave up: keep the point it reached
      }
      const double lml = log_marginal_likelihood(p);
      if (lml > best) best = lml, best_p = p;
    }
    params_ = best_p;
  }
  factorise();
}

void GaussianProcessRegressor::factorise() {
  const int nk = kernel_parameter_count(opt_.kernel);
  Eigen::MatrixXd Ky = kernel_matrix(opt_.kernel, params_.head(nk), D2_);
  Ky.diagonal().array() += std::exp(params_(nk));
  llt_.compute(Ky);
  if (llt_.info() != Eigen::Success) throw MlError("GPR: kernel matrix is not positive definite at the fitted hyperparameters");
  const Eigen::Index n = X_.rows();
  beta_ = 0.0;
  if (opt_.constant_basis) {
    const Eigen::VectorXd k1 = llt_.solve(Eigen::VectorXd::Ones(n));
    beta_ = k1.dot(y_) / k1.sum();
  }
  alpha_ = llt_.solve((y_.array() - beta_).matrix());
  lml_ = log_marginal_likelihood(params_);
}

Eigen::VectorXd GaussianProcessRegressor::predict(const Eigen::MatrixXd& X) const {
  const int nk = kernel_parameter_count(opt_.kernel);
  Eigen::VectorXd out(X.rows());
  constexpr Eigen::Index chunk = 128;  // small reused buffers: cache-resident, no page faults per chunk
  const Eigen::VectorXd theta = params_.head(nk);
  const Eigen::Index chunks = (X.rows() + chunk - 1) / chunk;
#pragma omp parallel if (chunks > 4)
  {
    Eigen::MatrixXd D2, Ks;
#pragma omp for schedule(static)
    for (Eigen::Index c = 0; c < chunks; ++c) {
      const Eigen::Index s = c * chunk, m = std::min(chunk, X.rows() - s);
      squared_distances(X.middleRows(s, m), X_, D2);
      kernel_matrix(opt_.kernel, theta, D2, Ks);
      out.segment(s, m).noalias() = Ks * alpha_;
      out.segment(s, m).array() += beta_;  // Eq. 3.11
    }
  }
  return out;
}

Eigen::VectorXd GaussianProcessRegressor::predict_variance(const Eigen::MatrixXd& X) const {
  const int nk = kernel_parameter_count(opt_.kernel);
  const double sf2 = std::exp(params_(1));
  const double noise = std::exp(params_(nk));
  Eigen::VectorXd out(X.rows());
  constexpr Eigen::Index chunk = 128;
  const Eigen::VectorXd theta = params_.head(nk);
  const Eigen::Index chunks = (X.rows() + chunk - 1) / chunk;
#pragma omp parallel if (chunks > 4)
  {
    Eigen::MatrixXd D2, V;
#pragma omp for schedule(static)
    for (Eigen::Index c = 0; c < chunks; ++c) {
      const Eigen::Index s = c * chunk, m = std::min(chunk, X.rows() - s);
      squared_distances(X_, X.middleRows(s, m), D2);
      kernel_matrix(opt_.kernel, theta, D2, V);
      llt_.matrixL().solveInPlace(V);  // v = L^-1 k_*
      out.segment(s, m) = (sf2 + noise - V.colwise().squaredNorm().array()).max(0.0).matrix().transpose();
    }
  }
  return out;
}

nlohmann::json GaussianProcessRegressor::hyperparameters() const {
  const int nk = kernel_parameter_count(opt_.kernel);
  nlohmann::json h = {{"kernel", kernel_name(opt_.kernel)},
                      {"basis", opt_.constant_basis ? "constant" : "none"},
                      {"restarts", opt_.restarts},
                      {"seed", opt_.seed}};
  if (params_.size() == nk + 1) {
    h["length_scale"] = std::exp(params_(0));
    h["sigma_f"] = std::exp(0.5 * params_(1));
    if (nk == 3) h["alpha"] = std::exp(params_(2));
    h["sigma_n"] = std::exp(0.5 * params_(nk));
    h["beta"] = beta_;
    h["log_marginal_likelihood"] = lml_;
  }
  return h;
}

nlohmann::json GaussianProcessRegressor::to_json() const {
  return {{"kind", kind()},
          {"hyperparameters", hyperparameters()},
          {"log_parameters", to_json_vector(params_)},
          {"X", to_json_matrix(X_)},
          {"y", to_json_vector(y_)}};
}

std::unique_ptr<GaussianProcessRegressor> GaussianProcessRegressor::from_json(const nlohmann::json& j) {
  const auto& h = j.at("hyperparameters");
  GprOptions o;
  o.kernel = kernel_from_name(h.at("kernel").get<std::string>());
  o.constant_basis = h.at("basis").get<std::string>() == "constant";
  o.restarts = h.at("restarts").get<int>();
  o.seed = h.at("seed").get<std::uint64_t>();
  auto m = std::make_unique<GaussianProcessRegressor>(o);
  m->set_data(matrix_from_json(j.at("X")), vector_from_json(j.at("y")));
  m->params_ = vector_from_json(j.at("log_parameters"));
  if (m->params_.size() != kernel_parameter_count(o.kernel) + 1) throw MlError("model file: GPR log_parameters has the wrong length");
  m->factorise();
  return m;
}
}  // namespace sievelab::ml
