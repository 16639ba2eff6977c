#include "ml/stepwise_linear.hpp"

#include <boost/math/distributions/fisher_f.hpp>

#include <algorithm>

namespace sievelab::ml {

double partial_f_pvalue(double sse_small, double sse_big, double df_big) {
  if (df_big <= 0) return 1.0;
  if (sse_big <= 0) return sse_small > 0 ? 0.0 : 1.0;
  const double F = std::max(0.0, (sse_small - sse_big) / (sse_big / df_big));
  const boost::math::fisher_f dist(1.0, df_big);
  return boost::math::cdf(boost::math::complement(dist, F));
}

namespace {
double sse_of(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<LinearTerm>& terms) {
  const Eigen::MatrixXd H = design_matrix(X, terms);
  return (y - H * least_squares(H, y)).squaredNorm();
}
bool same(const LinearTerm& s, const LinearTerm& t) { return s.a == t.a && s.b == t.b; }
}  // namespace

void StepwiseLinearRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const int p = static_cast<int>(X.cols());
  const double n = static_cast<double>(X.rows());
  terms_ = main_effect_terms(p);
  const auto upper = interaction_terms(p);
  for (int step = 0; step < 1000; ++step) {
    const double sse = sse_of(X, y, terms_);
    const double df_now = n - static_cast<double>(terms_.size()) - 1.0;
    // try to add
    double best_p = 1.0;
    int best = -1;
    for (std::size_t k = 0; k < upper.size(); ++k) {
      const auto& cand = upper[k];
      if (std::any_of(terms_.begin(), terms_.end(), [&](const LinearTerm& t) { return same(t, cand); })) continue;
      if (cand.b >= 0) {  // hierarchy: both main effects present
        auto has = [&](int a) { return std::any_of(terms_.begin(), terms_.end(), [&](const LinearTerm& t) { return t.a == a && t.b < 0; }); };
        if (!has(cand.a) || !has(cand.b)) continue;
      }
      auto bigger = terms_;
      bigger.push_back(cand);
      const double pv = partial_f_pvalue(sse, sse_of(X, y, bigger), df_now - 1.0);
      if (pv < best_p) best_p = pv, best = static_cast<int>(k);
    }
    if (best >= 0 && best_p < p_enter_) {
      terms_.push_back(upper[static_cast<std::size_t>(best)]);
      continue;
    }
    // try to remove
    double worst_p = 0.0;
    int worst = -1;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      const auto& t = terms_[k];
      if (t.b < 0 && std::any_of(terms_.begin(), terms_.end(), [&](const LinearTerm& s) { return s.b >= 0 && (s.a == t.a || s.b == t.a); }))
        continue;
      auto smaller = terms_;
      smaller.erase(smaller.begin() + static_cast<long>(k));
      const double pv = partial_f_pvalue(sse_of(X, y, smaller), sse, df_now);
      if (pv > worst_p) worst_p = pv, worst = static_cast<int>(k);
    }
    if (worst >= 0 && worst_p > p_remove_) {
      terms_.erase(terms_.begin() + worst);
      continue;
    }
    break;
  }
  beta_ = least_squares(design_matrix(X, terms_), y);
}

nlohmann::json StepwiseLinearRegressor::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"terms", terms_to_json(terms_)},
          {"coefficients", to_json_vector(beta_)}};
}

std::unique_ptr<StepwiseLinearRegressor> StepwiseLinearRegressor::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<StepwiseLinearRegressor>();
  m->terms_ = terms_from_json(j.at("terms"));
  m->beta_ = vector_from_json(j.at("coefficients"));
  return m;
}
}  // namespace sievelab::ml
