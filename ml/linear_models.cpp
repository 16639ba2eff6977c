#include "ml/linear_models.hpp"

#include <algorithm>
#include <cmath>

#include "ml/error.hpp"

namespace sievelab::ml {

std::vector<LinearTerm> main_effect_terms(int predictors) {
  std::vector<LinearTerm> t;
  for (int a = 0; a < predictors; ++a) t.push_back({a, -1});
  return t;
}

std::vector<LinearTerm> interaction_terms(int predictors) {
  auto t = main_effect_terms(predictors);
  for (int a = 0; a < predictors; ++a)
    for (int b = a + 1; b < predictors; ++b) t.push_back({a, b});
  return t;
}

Eigen::MatrixXd design_matrix(const Eigen::MatrixXd& X, const std::vector<LinearTerm>& terms) {
  Eigen::MatrixXd H(X.rows(), static_cast<Eigen::Index>(terms.size()) + 1);
  H.col(0).setOnes();
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const auto& t = terms[k];
    H.col(static_cast<Eigen::Index>(k) + 1) = t.b < 0 ? Eigen::VectorXd(X.col(t.a))
                                                      : Eigen::VectorXd(X.col(t.a).cwiseProduct(X.col(t.b)));
  }
  return H;
}

Eigen::VectorXd least_squares(const Eigen::MatrixXd& H, const Eigen::VectorXd& y) {
  return H.colPivHouseholderQr().solve(y);
}

nlohmann::json terms_to_json(const std::vector<LinearTerm>& terms) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& t : terms) j.push_back({t.a, t.b});
  return j;
}

std::vector<LinearTerm> terms_from_json(const nlohmann::json& j) {
  std::vector<LinearTerm> t;
  for (const auto& e : j) t.push_back({e.at(0).get<int>(), e.at(1).get<int>()});
  return t;
}

void LinearRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  terms_ = interactions_ ? interaction_terms(static_cast<int>(X.cols())) : main_effect_terms(static_cast<int>(X.cols()));
  beta_ = least_squares(design_matrix(X, terms_), y);
}

Eigen::VectorXd LinearRegressor::predict(const Eigen::MatrixXd& X) const { return design_matrix(X, terms_) * beta_; }

nlohmann::json LinearRegressor::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"terms", terms_to_json(terms_)},
          {"coefficients", to_json_vector(beta_)}};
}

std::unique_ptr<LinearRegressor> LinearRegressor::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<LinearRegressor>(j.at("hyperparameters").at("interactions").get<bool>());
  m->terms_ = terms_from_json(j.at("terms"));
  m->beta_ = vector_from_json(j.at("coefficients"));
  return m;
}

namespace {
double median(std::vector<double> v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(n / 2), v.end());
  double m = v[n / 2];
  if (n % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<long>(n / 2)));
  return m;
}
}  // namespace

void RobustLinearRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  terms_ = main_effect_terms(static_cast<int>(X.cols()));
  const Eigen::MatrixXd H = design_matrix(X, terms_);
  beta_ = least_squares(H, y);
  // leverages h_i = diag(H (H^T H)^-1 H^T) from the thin QR factor
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(H);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(H.rows(), H.cols());
  const Eigen::VectorXd adjust = (1.0 - Q.rowwise().squaredNorm().array()).max(1e-8).sqrt().inverse();
  for (int iter = 0; iter < 100; ++iter) {
    const Eigen::VectorXd r = (y - H * beta_).cwiseProduct(adjust);
    std::vector<double> abs_r(static_cast<std::size_t>(r.size()));
    for (Eigen::Index i = 0; i < r.size(); ++i) abs_r[static_cast<std::size_t>(i)] = std::abs(r(i));
    const double s = std::max(median(abs_r) / 0.6745, 1e-12 * (1.0 + y.cwiseAbs().maxCoeff()));
    const Eigen::ArrayXd u = r.array() / (tune_ * s);
    const Eigen::ArrayXd w = (u.abs() < 1.0).select((1.0 - u.square()).square(), 0.0);
    const Eigen::VectorXd sw = w.sqrt().matrix();
    const Eigen::VectorXd next = least_squares(sw.asDiagonal() * H, sw.cwiseProduct(y));
    const double change = (next - beta_).norm();
    beta_ = next;
    if (change <= 1e-10 * (1.0 + beta_.norm())) break;
  }
}

nlohmann::json RobustLinearRegressor::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"terms", terms_to_json(terms_)},
          {"coefficients", to_json_vector(beta_)}};
}

std::unique_ptr<RobustLinearRegressor> RobustLinearRegressor::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<RobustLinearRegressor>();
  m->terms_ = terms_from_json(j.at("terms"));
  m->beta_ = vector_from_json(j.at("coefficients"));
  return m;
}
}  // namespace sievelab::ml
