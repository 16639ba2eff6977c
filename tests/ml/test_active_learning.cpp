// Active learning (ml/active_learning.hpp, issue 8 §4) on data whose truth is known: the maximin design
// spreads, a round's picks go where the GPR is least sure and do not pile up, and on a curved class
// boundary the straddle loop reaches 97.8 % (the thesis's choking accuracy) with fewer cases than
// space-filling and random designs of the same size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "ml/active_learning.hpp"
#include "ml/error.hpp"
#include "ml/standardizer.hpp"

using namespace sievelab::ml;

namespace {

Eigen::MatrixXd line(int n) {  // n points on [0, 1]
  Eigen::MatrixXd X(n, 1);
  for (int i = 0; i < n; ++i) X(i, 0) = static_cast<double>(i) / (n - 1);
  return X;
}

// A GPR with fixed hyperparameters (length 0.3, sigma_f 1, tiny noise) fitted to (X, y): its variance is
// known in shape, so the tests can say where the picks must go.
GaussianProcessRegressor fixed_gpr(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  GprOptions o;
  o.optimize = false;
  o.initial = Eigen::Vector3d(std::log(0.3), 0.0, std::log(1e-6));
  GaussianProcessRegressor gpr(o);
  gpr.fit(X, y);
  return gpr;
}

// A 25 x 25 grid on the unit square with the class boundary a² + b = 0.8 (a curve across the square).
void curved_boundary(Eigen::MatrixXd& X, Eigen::VectorXd& y) {
  const int g = 25;
  X.resize(g * g, 2);
  y.resize(g * g);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double a = i / (g - 1.0), b = j / (g - 1.0);
      X(i * g + j, 0) = a;
      X(i * g + j, 1) = b;
      y(i * g + j) = a * a + b > 0.8 ? 1 : 0;
    }
}

}  // namespace

TEST(ActiveLearning, MaximinDesignStartsAtTheCentreAndSpreads) {
  const Eigen::MatrixXd X = line(11);
  const std::vector<int> d = maximin_design(X, 3);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], 5);
  EXPECT_EQ(std::set<int>(d.begin() + 1, d.end()), (std::set<int>{0, 10}));
  const std::vector<int> more = maximin_design(X, 5, d);  // continues a given design
  EXPECT_EQ(std::set<int>(more.begin() + 3, more.end()), (std::set<int>{2, 7}));  // ties (2, 3, 7, 8) go to the lowest row
}

TEST(ActiveLearning, PicksGoWhereTheVarianceIsLargestAndSpreadWithinARound) {
  const Eigen::MatrixXd pool = line(41);
  const std::vector<int> labelled = {0, 40};
  const Eigen::MatrixXd Xl = take_rows(pool, labelled);
  const Eigen::Vector2d yl(0.0, 1.0);
  const GaussianProcessRegressor gpr = fixed_gpr(Xl, yl);
  const std::vector<int> picks = next_cases(gpr, Xl, yl, pool, labelled, 3, ActiveTask::regression);
  ASSERT_EQ(picks.size(), 3u);
  EXPECT_EQ(picks[0], 20);  // midway between the two known cases
  // the next two fill the two halves instead of crowding the first pick
  std::vector<int> rest(picks.begin() + 1, picks.end());
  std::sort(rest.begin(), rest.end());
  EXPECT_NEAR(rest[0], 10, 2);
  EXPECT_NEAR(rest[1], 30, 2);
}

// A failed run (the corner of the design where the soft spheres overlap past the limit) teaches the GPR
// nothing: without care its neighbourhood keeps the largest variance and draws the next picks into more
// failures. Candidates nearer to a failed case than to any labelled one are left for last.
TEST(ActiveLearning, PicksStayAwayFromWhereRunsFailed) {
  const Eigen::MatrixXd pool = line(41);
  const std::vector<int> labelled = {0, 20};
  const Eigen::MatrixXd Xl = take_rows(pool, labelled);
  const Eigen::Vector2d yl(0.0, 1.0);
  const GaussianProcessRegressor gpr = fixed_gpr(Xl, yl);
  // unaware, the first pick is the far end (x = 1), the largest variance
  EXPECT_EQ(next_cases(gpr, Xl, yl, pool, labelled, 1, ActiveTask::regression).front(), 40);
  // with x = 1 failed, no pick lies nearer to it than to the labelled cases (x <= 0.75, the midpoint)
  const std::vector<int> picks = next_cases(gpr, Xl, yl, pool, labelled, 3, ActiveTask::regression, {40});
  ASSERT_EQ(picks.size(), 3u);
  for (const int p : picks) EXPECT_LE(p, 30) << p;
}

TEST(ActiveLearning, StraddleReachesTheChokingAccuracyWithFewerCases) {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  curved_boundary(X, y);
  ActiveStudyOptions o;
  o.task = ActiveTask::classification;
  o.initial = 8;
  o.per_round = 4;
  o.max_cases = 100;
  o.repeats = 5;
  const ActiveStudy s = run_active_study(X, y, o);
  ASSERT_EQ(s.curve.front().n, 8);
  ASSERT_EQ(s.curve.back().n, 100);
  EXPECT_EQ(s.order.size(), 100u);
  EXPECT_EQ(std::set<int>(s.order.begin(), s.order.end()).size(), 100u);  // no case run twice
  const int active = cases_to_reach(s.curve, &CurvePoint::active, 0.978, o.task);
  const int spread = cases_to_reach(s.curve, &CurvePoint::maximin, 0.978, o.task);
  const int random = cases_to_reach(s.curve, &CurvePoint::random_mean, 0.978, o.task);
  std::printf("[ active ] cases to reach 97.8 %%: active %d, maximin %d, random %d (0: not within 100)\n", active, spread,
              random);
  ASSERT_GT(active, 0);
  EXPECT_LE(active, 80);
  // "fewer": a design that never gets there within the pool counts as needing more than the pool
  EXPECT_LT(active, spread > 0 ? spread : 101);
  EXPECT_LT(active, random > 0 ? random : 101);
}

TEST(ActiveLearning, RegressionErrorFallsAsCasesAreAdded) {
  // a Vp-like response: zero over part of the space, smooth elsewhere
  Eigen::MatrixXd X(300, 3);
  Eigen::VectorXd y(300);
  for (int i = 0; i < 300; ++i) {
    const double a = std::fmod(0.618034 * i, 1.0), b = std::fmod(0.414214 * i + 0.3, 1.0), c = (i + 0.5) / 300.0;
    X.row(i) << a, b, c;
    y(i) = std::max(0.0, 0.5 * std::sin(3 * a) * (1 - c) - 0.1) + 0.05 * b;
  }
  ActiveStudyOptions o;
  o.initial = 8;
  o.per_round = 8;
  o.max_cases = 80;
  o.repeats = 3;
  const ActiveStudy s = run_active_study(X, y, o);
  EXPECT_LT(s.curve.back().active, 0.5 * s.curve.front().active);
  EXPECT_LT(s.curve.back().active, s.curve.back().random_mean);  // the variance picks beat random designs
}

TEST(ActiveLearning, BadOptionsAreRefused) {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  curved_boundary(X, y);
  ActiveStudyOptions o;
  o.initial = 1;
  EXPECT_THROW(run_active_study(X, y, o), MlError);
  o.initial = 8;
  o.task = ActiveTask::classification;
  Eigen::VectorXd three = y;
  three(0) = 2;
  EXPECT_THROW(run_active_study(X, three, o), MlError);
  EXPECT_THROW(run_active_study(X.topRows(10), y, o), MlError);
}
