#include "ml/discriminant.hpp"

#include <cmath>

namespace sievelab::ml {

void LinearDiscriminantClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  classes_ = ClassLabels::from(labels);
  const auto y = classes_.indices(labels);
  const int K = classes_.count();
  const auto d = X.cols();
  means_ = Eigen::MatrixXd::Zero(K, d);
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(K);
  for (Eigen::Index i = 0; i < X.rows(); ++i) means_.row(y[static_cast<std::size_t>(i)]) += X.row(i), counts(y[static_cast<std::size_t>(i)]) += 1;
  for (int c = 0; c < K; ++c) means_.row(c) /= counts(c);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(d, d);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Eigen::RowVectorXd r = X.row(i) - means_.row(y[static_cast<std::size_t>(i)]);
    S += r.transpose() * r;
  }
  S /= std::max<double>(1.0, static_cast<double>(X.rows() - K));
  // a tiny ridge keeps S invertible when a feature is constant within every class
  S.diagonal().array() += 1e-10 * std::max(1.0, S.diagonal().maxCoeff());
  inv_cov_ = S.ldlt().solve(Eigen::MatrixXd::Identity(d, d));
  log_priors_ = (counts / static_cast<double>(X.rows())).array().log();
}

Eigen::VectorXd LinearDiscriminantClassifier::log_posterior_unnormalised(const Eigen::RowVectorXd& x) const {
  Eigen::VectorXd g(means_.rows());
  for (Eigen::Index c = 0; c < means_.rows(); ++c) {
    const Eigen::RowVectorXd r = x - means_.row(c);
    g(c) = log_priors_(c) - 0.5 * r * inv_cov_ * r.transpose();
  }
  return g;
}

std::vector<int> LinearDiscriminantClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Eigen::Index c = 0;
    log_posterior_unnormalised(X.row(i)).maxCoeff(&c);
    out.push_back(classes_.labels[static_cast<std::size_t>(c)]);
  }
  return out;
}

Eigen::VectorXd LinearDiscriminantClassifier::score(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd s(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const Eigen::VectorXd g = log_posterior_unnormalised(X.row(i));
    const Eigen::ArrayXd p = (g.array() - g.maxCoeff()).exp();
    s(i) = p(p.size() - 1) / p.sum();
  }
  return s;
}

nlohmann::json LinearDiscriminantClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"classes", classes_.labels},
          {"means", to_json_matrix(means_)}, {"inverse_covariance", to_json_matrix(inv_cov_)},
          {"log_priors", to_json_vector(log_priors_)}};
}

std::unique_ptr<LinearDiscriminantClassifier> LinearDiscriminantClassifier::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<LinearDiscriminantClassifier>();
  m->classes_.labels = j.at("classes").get<std::vector<int>>();
  m->means_ = matrix_from_json(j.at("means"));
  m->inv_cov_ = matrix_from_json(j.at("inverse_covariance"));
  m->log_priors_ = vector_from_json(j.at("log_priors"));
  return m;
}
}  // namespace sievelab::ml
