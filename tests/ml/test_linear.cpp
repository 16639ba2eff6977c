// Linear-model family: coefficients and held-out RMSE against functions in each learner's class.
#include <gtest/gtest.h>

#include "ml/learner_registry.hpp"
#include "ml/linear_models.hpp"
#include "ml/metrics.hpp"
#include "ml/stepwise_linear.hpp"
#include "synthetic_data.hpp"

using namespace sievelab::ml;
using namespace sievelab::ml::testing;

namespace {
double linear_fn(const Eigen::RowVectorXd& x) { return 1.0 + 2.0 * x(0) - 3.0 * x(1) + 0.5 * x(2); }
double interaction_fn(const Eigen::RowVectorXd& x) { return linear_fn(x) + 1.5 * x(0) * x(1); }
constexpr double kNoise = 0.1;
// Held-out RMSE against noisy targets within 20 % of the noise level (issue 6, section 2); with 2000 test
// rows the sample noise sd itself is within ~3 % of 0.1.
void expect_noise_level(double r, const std::string& what) {
  EXPECT_GT(r, 0.8 * kNoise) << what;
  EXPECT_LT(r, 1.2 * kNoise) << what;
}
}  // namespace

TEST(LinearModels, LinearRecoversCoefficients) {
  const Data tr = sample(300, 3, -1, 1, kNoise, 1, linear_fn), te = sample(2000, 3, -1, 1, kNoise, 2, linear_fn);
  LinearRegressor m(false);
  m.fit(tr.X, tr.y);
  Eigen::VectorXd truth(4);
  truth << 1.0, 2.0, -3.0, 0.5;
  // OLS standard error ~ sigma / sqrt(n var(x)) = 0.1 / sqrt(300 / 3) = 0.01: allow 5 sigma
  EXPECT_LT((m.coefficients() - truth).cwiseAbs().maxCoeff(), 0.05);
  expect_noise_level(rmse(te.y, m.predict(te.X)), "linear");
}

TEST(LinearModels, InteractionAndStepwiseRecoverTheInteraction) {
  const Data tr = sample(300, 3, -1, 1, kNoise, 3, interaction_fn), te = sample(2000, 3, -1, 1, kNoise, 4, interaction_fn);
  for (const char* id : {"interaction_linear", "stepwise_linear"}) {
    auto m = make_regressor(id, 3);
    m->fit(tr.X, tr.y);
    expect_noise_level(rmse(te.y, m->predict(te.X)), id);
  }
  StepwiseLinearRegressor s;
  s.fit(tr.X, tr.y);
  // the true model: three main effects plus x0*x1 (F-test p ~ 0 for it; the other pairs enter with p < 0.05
  // only by chance, so the selected set is exactly the true one for this seed)
  ASSERT_EQ(s.terms().size(), 4u);
  EXPECT_EQ(s.terms()[3].a, 0);
  EXPECT_EQ(s.terms()[3].b, 1);
  // plain linear misses the interaction: its RMSE is far above the noise
  auto lin = make_regressor("linear", 3);
  lin->fit(tr.X, tr.y);
  EXPECT_GT(rmse(te.y, lin->predict(te.X)), 2 * kNoise);
}

TEST(LinearModels, RobustIgnoresGrossOutliers) {
  Data tr = sample(200, 3, -1, 1, kNoise, 5, linear_fn);
  for (int i = 0; i < 20; ++i) tr.y(10 * i) += 25.0;  // 10 % gross outliers
  const Data te = sample(2000, 3, -1, 1, kNoise, 6, linear_fn);
  RobustLinearRegressor r;
  r.fit(tr.X, tr.y);
  Eigen::VectorXd truth(4);
  truth << 1.0, 2.0, -3.0, 0.5;
  // bisquare weights reach zero beyond 4.685 s ~ 0.5, so the outliers get weight 0: the fit is OLS on the
  // clean 180 rows (standard error ~0.012, allow ~5 sigma)
  EXPECT_LT((r.coefficients() - truth).cwiseAbs().maxCoeff(), 0.06);
  expect_noise_level(rmse(te.y, r.predict(te.X)), "robust");
  LinearRegressor ols(false);
  ols.fit(tr.X, tr.y);
  EXPECT_GT(std::abs(ols.coefficients()(0) - 1.0), 1.0);  // intercept pulled by +25 * 10 % = 2.5
}

TEST(LinearModels, PartialFTestPValueMatchesClosedForm) {
  // F(1, df) survival function = regularised incomplete beta; for df = 1 it is 1 - (2/pi) atan(sqrt(F))
  const double sse_small = 3.0, sse_big = 1.0;  // F = (3 - 1) / (1 / 1) = 2
  EXPECT_NEAR(partial_f_pvalue(sse_small, sse_big, 1.0), 1.0 - 2.0 / M_PI * std::atan(std::sqrt(2.0)), 1e-12);
}
