#include "ml/tree_ensembles.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sievelab::ml {
namespace {
int argmax(const std::vector<double>& v) { return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin()); }
int tree_class(const Tree& t, const Eigen::RowVectorXd& x) { return argmax(t.leaf(x).probability); }
nlohmann::json trees_json(const std::vector<Tree>& trees) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& t : trees) j.push_back(tree_to_json(t));
  return j;
}
std::vector<Tree> trees_from(const nlohmann::json& j) {
  std::vector<Tree> t;
  for (const auto& e : j) t.push_back(tree_from_json(e));
  return t;
}
}  // namespace

void BaggedTreesClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  classes_ = ClassLabels::from(labels);
  const auto y = classes_.indices(labels);
  const auto n = X.rows();
  std::mt19937_64 rng(seed_);
  trees_.clear();
  for (int b = 0; b < learners_; ++b) {
    // bootstrap as multiplicity weights: equivalent to growing on the resampled rows
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i) w(static_cast<Eigen::Index>(rng() % static_cast<std::uint64_t>(n))) += 1.0;
    std::vector<int> rows;
    for (Eigen::Index i = 0; i < n; ++i)
      if (w(i) > 0) rows.push_back(static_cast<int>(i));
    Eigen::MatrixXd Xb(static_cast<Eigen::Index>(rows.size()), X.cols());
    std::vector<int> yb;
    Eigen::VectorXd wb(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      Xb.row(static_cast<Eigen::Index>(k)) = X.row(rows[k]);
      yb.push_back(y[static_cast<std::size_t>(rows[k])]);
      wb(static_cast<Eigen::Index>(k)) = w(rows[k]);
    }
    trees_.push_back(grow_tree(Xb, yb, classes_.count(), wb, static_cast<int>(n) - 1));
  }
}

std::vector<double> BaggedTreesClassifier::mean_probability(const Eigen::RowVectorXd& x) const {
  std::vector<double> p(static_cast<std::size_t>(classes_.count()), 0.0);
  for (const auto& t : trees_) {
    const auto& q = t.leaf(x).probability;
    for (std::size_t c = 0; c < p.size(); ++c) p[c] += q[c] / static_cast<double>(trees_.size());
  }
  return p;
}

std::vector<int> BaggedTreesClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < X.rows(); ++i) out.push_back(classes_.labels[static_cast<std::size_t>(argmax(mean_probability(X.row(i))))]);
  return out;
}

Eigen::VectorXd BaggedTreesClassifier::score(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd s(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) s(i) = mean_probability(X.row(i)).back();
  return s;
}

nlohmann::json BaggedTreesClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"classes", classes_.labels}, {"trees", trees_json(trees_)}};
}

std::unique_ptr<BaggedTreesClassifier> BaggedTreesClassifier::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<BaggedTreesClassifier>(j.at("hyperparameters").at("learners").get<int>(),
                                                   j.at("hyperparameters").at("seed").get<std::uint64_t>());
  m->classes_.labels = j.at("classes").get<std::vector<int>>();
  m->trees_ = trees_from(j.at("trees"));
  return m;
}

void BoostedTreesClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  classes_ = ClassLabels::from(labels);
  const auto y = classes_.indices(labels);
  const auto n = X.rows();
  const double K = classes_.count();
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  trees_.clear();
  weights_.clear();
  for (int t = 0; t < learners_; ++t) {
    Tree tree = grow_tree(X, y, classes_.count(), w, max_splits_);
    Eigen::ArrayXd miss(n);
    for (Eigen::Index i = 0; i < n; ++i) miss(i) = tree_class(tree, X.row(i)) != y[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    const double err = (w.array() * miss).sum() / w.sum();
    if (err >= 1.0 - 1.0 / K) break;  // no better than chance: stop
    const double e = std::max(err, 1e-10);
    const double a = rate_ * (std::log((1.0 - e) / e) + std::log(K - 1.0));
    trees_.push_back(std::move(tree));
    weights_.push_back(a);
    if (err <= 0.0) break;  // perfect learner: further rounds change nothing
    w = (w.array() * (a * miss).exp()).matrix();
    w /= w.sum();
  }
}

std::vector<double> BoostedTreesClassifier::votes(const Eigen::RowVectorXd& x) const {
  std::vector<double> v(static_cast<std::size_t>(classes_.count()), 0.0);
  for (std::size_t t = 0; t < trees_.size(); ++t) v[static_cast<std::size_t>(tree_class(trees_[t], x))] += weights_[t];
  return v;
}

std::vector<int> BoostedTreesClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < X.rows(); ++i) out.push_back(classes_.labels[static_cast<std::size_t>(argmax(votes(X.row(i))))]);
  return out;
}

Eigen::VectorXd BoostedTreesClassifier::score(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd s(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const auto v = votes(X.row(i));
    double total = 0.0;
    for (double e : v) total += e;
    s(i) = total > 0 ? v.back() / total : 0.5;
  }
  return s;
}

nlohmann::json BoostedTreesClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"classes", classes_.labels},
          {"trees", trees_json(trees_)}, {"tree_weights", weights_}};
}

std::unique_ptr<BoostedTreesClassifier> BoostedTreesClassifier::from_json(const nlohmann::json& j) {
  const auto& h = j.at("hyperparameters");
  auto m = std::make_unique<BoostedTreesClassifier>(h.at("learners").get<int>(), h.at("max_splits").get<int>(),
                                                    h.at("learning_rate").get<double>());
  m->classes_.labels = j.at("classes").get<std::vector<int>>();
  m->trees_ = trees_from(j.at("trees"));
  m->weights_ = j.at("tree_weights").get<std::vector<double>>();
  return m;
}
}  // namespace sievelab::ml
