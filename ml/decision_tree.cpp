#include "ml/decision_tree.hpp"

#include <algorithm>
#include <deque>
#include <numeric>

namespace sievelab::ml {
namespace {
double gini(const std::vector<double>& w, double total) {
  if (total <= 0) return 0.0;
  double s = 0.0;
  for (double c : w) s += (c / total) * (c / total);
  return 1.0 - s;
}

struct Pending {
  int node;
  std::vector<int> rows;
};
}  // namespace

const TreeNode& Tree::leaf(const Eigen::RowVectorXd& x) const {
  int k = 0;
  while (nodes[static_cast<std::size_t>(k)].feature >= 0) {
    const auto& n = nodes[static_cast<std::size_t>(k)];
    k = x(n.feature) < n.threshold ? n.left : n.right;
  }
  return nodes[static_cast<std::size_t>(k)];
}

Tree grow_tree(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const Eigen::VectorXd& weights,
               int max_splits, int min_parent) {
  Tree t;
  auto make_node = [&](const std::vector<int>& rows) {
    TreeNode n;
    n.probability.assign(static_cast<std::size_t>(classes), 0.0);
    double total = 0.0;
    for (int r : rows) n.probability[static_cast<std::size_t>(y[static_cast<std::size_t>(r)])] += weights(r), total += weights(r);
    for (auto& p : n.probability) p = total > 0 ? p / total : 1.0 / classes;
    t.nodes.push_back(n);
    return static_cast<int>(t.nodes.size()) - 1;
  };
  std::vector<int> all(static_cast<std::size_t>(X.rows()));
  std::iota(all.begin(), all.end(), 0);
  std::deque<Pending> layer;  // breadth-first: MATLAB splits layer by layer
  layer.push_back({make_node(all), all});
  int splits = 0;
  while (!layer.empty() && splits < max_splits) {
    Pending cur = std::move(layer.front());
    layer.pop_front();
    if (static_cast<int>(cur.rows.size()) < min_parent) continue;
    std::vector<double> parent(static_cast<std::size_t>(classes), 0.0);
    double wtot = 0.0;
    for (int r : cur.rows) parent[static_cast<std::size_t>(y[static_cast<std::size_t>(r)])] += weights(r), wtot += weights(r);
    const double parent_imp = gini(parent, wtot);
    if (parent_imp <= 0.0) continue;  // pure node
    double best_gain = 1e-12 * wtot;
    int best_f = -1;
    double best_thr = 0.0;
    std::vector<int> order = cur.rows;
    for (Eigen::Index f = 0; f < X.cols(); ++f) {
      std::sort(order.begin(), order.end(), [&](int a, int b) { return X(a, f) < X(b, f); });
      std::vector<double> left(static_cast<std::size_t>(classes), 0.0);
      double wl = 0.0;
      for (std::size_t i = 0; i + 1 < order.size(); ++i) {
        const int r = order[i];
        left[static_cast<std::size_t>(y[static_cast<std::size_t>(r)])] += weights(r);
        wl += weights(r);
        const double a = X(r, f), b = X(order[i + 1], f);
        if (!(a < b)) continue;
        std::vector<double> right(static_cast<std::size_t>(classes));
        for (int c = 0; c < classes; ++c) right[static_cast<std::size_t>(c)] = parent[static_cast<std::size_t>(c)] - left[static_cast<std::size_t>(c)];
        const double wr = wtot - wl;
        const double gain = wtot * parent_imp - wl * gini(left, wl) - wr * gini(right, wr);
        if (gain > best_gain) best_gain = gain, best_f = static_cast<int>(f), best_thr = 0.5 * (a + b);
      }
    }
    if (best_f < 0) continue;
    std::vector<int> lrows, rrows;
    for (int r : cur.rows) (X(r, best_f) < best_thr ? lrows : rrows).push_back(r);
    const int l = make_node(lrows);
    const int rr = make_node(rrows);
    auto& node = t.nodes[static_cast<std::size_t>(cur.node)];
    node.feature = best_f;
    node.threshold = best_thr;
    node.left = l;
    node.right = rr;
    ++splits;
    layer.push_back({l, std::move(lrows)});
    layer.push_back({rr, std::move(rrows)});
  }
  return t;
}

nlohmann::json tree_to_json(const Tree& t) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : t.nodes)
    nodes.push_back({{"f", n.feature}, {"t", n.threshold}, {"l", n.left}, {"r", n.right}, {"p", n.probability}});
  return nodes;
}

Tree tree_from_json(const nlohmann::json& j) {
  Tree t;
  for (const auto& e : j) {
    TreeNode n;
    n.feature = e.at("f").get<int>();
    n.threshold = e.at("t").get<double>();
    n.left = e.at("l").get<int>();
    n.right = e.at("r").get<int>();
    n.probability = e.at("p").get<std::vector<double>>();
    t.nodes.push_back(std::move(n));
  }
  return t;
}

void DecisionTreeClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  classes_ = ClassLabels::from(labels);
  tree_ = grow_tree(X, classes_.indices(labels), classes_.count(), Eigen::VectorXd::Ones(X.rows()), max_splits_);
}

std::vector<int> DecisionTreeClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const auto& p = tree_.leaf(X.row(i)).probability;
    out.push_back(classes_.labels[static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin())]);
  }
  return out;
}

Eigen::VectorXd DecisionTreeClassifier::score(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd s(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) s(i) = tree_.leaf(X.row(i)).probability.back();
  return s;
}

int DecisionTreeClassifier::split_count() const {
  return static_cast<int>(std::count_if(tree_.nodes.begin(), tree_.nodes.end(), [](const TreeNode& n) { return n.feature >= 0; }));
}

nlohmann::json DecisionTreeClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"classes", classes_.labels}, {"tree", tree_to_json(tree_)}};
}

std::unique_ptr<DecisionTreeClassifier> DecisionTreeClassifier::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<DecisionTreeClassifier>(j.at("kind").get<std::string>(),
                                                    j.at("hyperparameters").at("max_splits").get<int>());
  m->classes_.labels = j.at("classes").get<std::vector<int>>();
  m->tree_ = tree_from_json(j.at("tree"));
  return m;
}
}  // namespace sievelab::ml
