#include "ml/knn.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sievelab::ml {

void KnnClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  classes_ = ClassLabels::from(labels);
  X_ = X;
  y_ = classes_.indices(labels);
}

std::vector<double> KnnClassifier::class_votes(const Eigen::RowVectorXd& x) const {
  const auto n = X_.rows();
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::RowVectorXd diff = X_.row(i) - x;
    switch (distance_) {
      case KnnDistance::euclidean: d(i) = diff.norm(); break;
      case KnnDistance::minkowski3: d(i) = std::cbrt(diff.array().abs().cube().sum()); break;
      case KnnDistance::cosine: {
        const double denom = X_.row(i).norm() * x.norm();
        d(i) = denom > 0 ? 1.0 - X_.row(i).dot(x) / denom : 1.0;
        break;
      }
    }
  }
  const int k = std::min<int>(k_, static_cast<int>(n));
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) { return d(a) < d(b) || (d(a) == d(b) && a < b); });
  std::vector<double> votes(static_cast<std::size_t>(classes_.count()), 0.0);
  for (int j = 0; j < k; ++j) {
    const int i = idx[static_cast<std::size_t>(j)];
    const double w = weighted_ ? 1.0 / std::max(d(i) * d(i), 1e-300) : 1.0;
    votes[static_cast<std::size_t>(y_[static_cast<std::size_t>(i)])] += w;
  }
  return votes;
}

std::vector<int> KnnClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const auto v = class_votes(X.row(i));
    out.push_back(classes_.labels[static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin())]);
  }
  return out;
}

Eigen::VectorXd KnnClassifier::score(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd s(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const auto v = class_votes(X.row(i));
    s(i) = v.back() / std::accumulate(v.begin(), v.end(), 0.0);
  }
  return s;
}

nlohmann::json KnnClassifier::hyperparameters() const {
  const char* dist = distance_ == KnnDistance::euclidean ? "euclidean" : distance_ == KnnDistance::cosine ? "cosine" : "minkowski3";
  return {{"k", k_}, {"distance", dist}, {"weights", weighted_ ? "inverse_square" : "equal"}};
}

nlohmann::json KnnClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"classes", classes_.labels},
          {"X", to_json_matrix(X_)}, {"y", y_}};
}

std::unique_ptr<KnnClassifier> KnnClassifier::from_json(const nlohmann::json& j) {
  const auto& h = j.at("hyperparameters");
  const auto dist = h.at("distance").get<std::string>();
  auto m = std::make_unique<KnnClassifier>(j.at("kind").get<std::string>(), h.at("k").get<int>(),
                                           dist == "cosine" ? KnnDistance::cosine : dist == "minkowski3" ? KnnDistance::minkowski3 : KnnDistance::euclidean,
                                           h.at("weights").get<std::string>() == "inverse_square");
  m->classes_.labels = j.at("classes").get<std::vector<int>>();
  m->X_ = matrix_from_json(j.at("X"));
  m->y_ = j.at("y").get<std::vector<int>>();
  return m;
}
}  // namespace sievelab::ml
