#include "ml/active_learning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ml/error.hpp"
#include "ml/metrics.hpp"
#include "ml/split.hpp"
#include "ml/standardizer.hpp"

namespace sievelab::ml {

std::vector<int> maximin_design(const Eigen::MatrixXd& X, int n, std::vector<int> taken) {
  const int rows = static_cast<int>(X.rows());
  n = std::min(n, rows);
  // distance of every row to the nearest taken one
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(rows, std::numeric_limits<double>::infinity());
  auto take = [&](int r) {
    taken.push_back(r);
    for (int i = 0; i < rows; ++i) nearest(i) = std::min(nearest(i), (X.row(i) - X.row(r)).squaredNorm());
  };
  const std::vector<int> given = taken;
  taken.clear();
  for (const int r : given) take(r);
  if (taken.empty() && n > 0) {
    const Eigen::RowVectorXd centre = X.colwise().mean();
    int best = 0;
    for (int i = 1; i < rows; ++i)
      if ((X.row(i) - centre).squaredNorm() < (X.row(best) - centre).squaredNorm()) best = i;
    take(best);
  }
  while (static_cast<int>(taken.size()) < n) {
    int best = -1;
    for (int i = 0; i < rows; ++i)
      if (nearest(i) > 0 && (best < 0 || nearest(i) > nearest(best))) best = i;
    if (best < 0) break;  // every remaining row duplicates a taken one
    take(best);
  }
  return taken;
}

Eigen::VectorXd acquisition(const GaussianProcessRegressor& gpr, const Eigen::MatrixXd& candidates, ActiveTask task) {
  const Eigen::VectorXd var = gpr.predict_variance(candidates);
  if (task == ActiveTask::regression) return var;
  const Eigen::VectorXd mu = gpr.predict(candidates);
  // straddle (Bryan et al. 2005): the boundary mu = 0 lies within 1.96 sigma of the prediction
  return (1.96 * var.array().max(0.0).sqrt() - mu.array().abs()).matrix();
}

std::vector<int> next_cases(const GaussianProcessRegressor& gpr, const Eigen::MatrixXd& X_l, const Eigen::VectorXd& y_l,
                            const Eigen::MatrixXd& pool, const std::vector<int>& labelled, int k, ActiveTask task,
                            const std::vector<int>& failed) {
  std::vector<char> used(static_cast<std::size_t>(pool.rows()), 0);
  for (const int r : labelled) used[static_cast<std::size_t>(r)] = 1;
  for (const int r : failed) used[static_cast<std::size_t>(r)] = 1;
  // candidates in the failed cases' neighbourhood (nearer to one of them than to any labelled case)
  std::vector<char> near_failure(static_cast<std::size_t>(pool.rows()), 0);
  if (!failed.empty()) {
    int open = 0;
    for (Eigen::Index i = 0; i < pool.rows(); ++i) {
      if (used[static_cast<std::size_t>(i)]) continue;
      double ok = std::numeric_limits<double>::infinity(), bad = ok;
      for (Eigen::Index j = 0; j < X_l.rows(); ++j) ok = std::min(ok, (pool.row(i) - X_l.row(j)).squaredNorm());
      for (const int f : failed) bad = std::min(bad, (pool.row(i) - pool.row(f)).squaredNorm());
      near_failure[static_cast<std::size_t>(i)] = bad < ok;
      open += bad >= ok;
    }
    if (open == 0) std::fill(near_failure.begin(), near_failure.end(), 0);  // nothing else left: try them
  }
  GprOptions fixed = gpr.options();  // the round's hyperparameters, conditioned on the picks at their predicted means
  fixed.optimize = false;
  fixed.initial = gpr.parameters();
  Eigen::MatrixXd X = X_l;
  Eigen::VectorXd y = y_l;
  const GaussianProcessRegressor* current = &gpr;
  GaussianProcessRegressor believer(fixed);
  std::vector<int> picks;
  for (int p = 0; p < k; ++p) {
    const Eigen::VectorXd score = acquisition(*current, pool, task);
    int best = -1;
    for (int i = 0; i < pool.rows(); ++i)
      if (!used[static_cast<std::size_t>(i)] && !near_failure[static_cast<std::size_t>(i)] && (best < 0 || score(i) > score(best)))
        best = i;
    if (best < 0) break;  // the pool is exhausted
    used[static_cast<std::size_t>(best)] = 1;
    picks.push_back(best);
    if (p + 1 == k) break;
    X.conservativeResize(X.rows() + 1, Eigen::NoChange);
    X.row(X.rows() - 1) = pool.row(best);
    y.conservativeResize(y.size() + 1);
    y(y.size() - 1) = gpr.predict(pool.row(best))(0);
    believer.fit(X, y);
    current = &believer;
  }
  return picks;
}

namespace {

// The held-out score of a GPR trained on rows `rows` of the pool.
double score_of(const Eigen::MatrixXd& Xp, const Eigen::VectorXd& yp, const std::vector<int>& rows,
                const Eigen::MatrixXd& Xt, const Eigen::VectorXd& yt, const ActiveStudyOptions& o,
                GaussianProcessRegressor* fitted = nullptr) {
  GaussianProcessRegressor gpr(o.gpr);
  gpr.fit(take_rows(Xp, rows), take_rows(yp, rows));
  const Eigen::VectorXd pred = gpr.predict(Xt);
  if (fitted) *fitted = gpr;
  if (o.task == ActiveTask::regression) return rmse(yt, pred);
  int right = 0;
  for (Eigen::Index i = 0; i < yt.size(); ++i) right += (pred(i) >= 0) == (yt(i) > 0);
  return static_cast<double>(right) / static_cast<double>(yt.size());
}

}  // namespace

ActiveStudy run_active_study(const Eigen::MatrixXd& X, const Eigen::VectorXd& y_in, const ActiveStudyOptions& o) {
  if (X.rows() != y_in.size()) throw MlError("active learning: " + std::to_string(X.rows()) + " rows of features, " +
                                             std::to_string(y_in.size()) + " responses");
  if (o.initial < 2) throw MlError("active learning: the initial design needs at least 2 cases");
  if (o.per_round < 1) throw MlError("active learning: at least one case per round");
  Eigen::VectorXd y = y_in;
  if (o.task == ActiveTask::classification) {
    const double hi = y.maxCoeff(), lo = y.minCoeff();
    if (hi == lo) throw MlError("active learning: classification needs two classes in the data");
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (y(i) != hi && y(i) != lo) throw MlError("active learning: classification needs exactly two label values");
      y(i) = y(i) == hi ? 1.0 : -1.0;
    }
  }
  const Split split = holdout_split(static_cast<int>(X.rows()), o.test_fraction, o.seed);
  const Eigen::MatrixXd Xraw = take_rows(X, split.train);
  const Standardizer st = Standardizer::fit(Xraw);
  const Eigen::MatrixXd Xp = st.apply(Xraw), Xt = st.apply(take_rows(X, split.test));
  const Eigen::VectorXd yp = take_rows(y, split.train), yt = take_rows(y, split.test);
  const int pool = static_cast<int>(Xp.rows());
  const int max_n = o.max_cases > 0 ? std::min(o.max_cases, pool) : pool;
  if (o.initial > max_n) throw MlError("active learning: the initial design (" + std::to_string(o.initial) +
                                       ") is larger than the pool (" + std::to_string(max_n) + ")");

  ActiveStudy out;
  out.pool_size = pool;
  out.test_rows = split.test;
  const std::vector<int> spread = maximin_design(Xp, max_n);  // nested: its prefixes are the designs
  std::vector<std::vector<int>> randoms;
  for (int r = 0; r < o.repeats; ++r) randoms.push_back(seeded_permutation(pool, o.seed + 1000 + static_cast<std::uint64_t>(r)));

  std::vector<int> labelled(spread.begin(), spread.begin() + o.initial);  // the active loop starts from it
  for (int n = o.initial;; n = std::min(max_n, n + o.per_round)) {
    CurvePoint pt;
    pt.n = n;
    GaussianProcessRegressor fitted(o.gpr);
    pt.active = score_of(Xp, yp, labelled, Xt, yt, o, &fitted);
    pt.maximin = score_of(Xp, yp, std::vector<int>(spread.begin(), spread.begin() + n), Xt, yt, o);
    double sum = 0;
    pt.random_min = std::numeric_limits<double>::infinity();
    pt.random_max = -pt.random_min;
    for (const auto& perm : randoms) {
      const std::vector<int> rows(perm.begin(), perm.begin() + n);
      const double s = score_of(Xp, yp, rows, Xt, yt, o);
      sum += s;
      pt.random_min = std::min(pt.random_min, s);
      pt.random_max = std::max(pt.random_max, s);
    }
    pt.random_mean = randoms.empty() ? 0.0 : sum / static_cast<double>(randoms.size());
    out.curve.push_back(pt);
    if (n >= max_n) break;
    const int k = std::min(o.per_round, max_n - n);
    const std::vector<int> picks =
        next_cases(fitted, take_rows(Xp, labelled), take_rows(yp, labelled), Xp, labelled, k, o.task);
    labelled.insert(labelled.end(), picks.begin(), picks.end());
  }
  for (const int r : labelled) out.order.push_back(split.train[static_cast<std::size_t>(r)]);
  return out;
}

int cases_to_reach(const std::vector<CurvePoint>& curve, double CurvePoint::*strategy, double target, ActiveTask task) {
  int n = 0;
  for (auto it = curve.rbegin(); it != curve.rend(); ++it) {
    const double s = (*it).*strategy;
    const bool ok = task == ActiveTask::regression ? s <= target : s >= target;
    if (!ok) break;
    n = it->n;
  }
  return n;
}

}  // namespace sievelab::ml
