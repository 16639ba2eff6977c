// GPR against scikit-learn (fixtures/make_gpr_fixture.py), the analytic gradient against finite
// differences, and recovery of a known function with noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixture_json.hpp"
#include "ml/gpr.hpp"
#include "ml/metrics.hpp"
#include "ml/model_file.hpp"

using namespace sievelab::ml;
using namespace sievelab::ml::testing;

namespace {
const char* kKernels[] = {"squared_exponential", "matern52", "exponential", "rational_quadratic"};

Eigen::VectorXd fixed_parameters(GprKernel k, const nlohmann::json& f) {
  const int nk = kernel_parameter_count(k);
  Eigen::VectorXd p(nk + 1);
  p(0) = std::log(f.at("length_scale").get<double>());
  p(1) = std::log(f.at("sigma_f2").get<double>());
  if (nk == 3) p(2) = std::log(f.at("alpha").get<double>());
  p(nk) = std::log(f.at("noise").get<double>());
  return p;
}

// Relative agreement 1e-6 (the bar); both sides are double-precision Cholesky solves of the same
// 40 x 40 system, so the true difference is ~1e-12.
void expect_rel(double ours, double ref, double rel, const std::string& what) {
  EXPECT_NEAR(ours, ref, rel * std::max(1.0, std::abs(ref))) << what;
}
}  // namespace

TEST(Gpr, FixedHyperparametersMatchScikitLearn) {
  const auto fx = load_fixture("gpr_sklearn.json");
  const Eigen::MatrixXd X = matrix(fx.at("X")), Xt = matrix(fx.at("X_test"));
  const Eigen::VectorXd y = vector(fx.at("y"));
  for (const char* name : kKernels) {
    for (const bool constant : {false, true}) {
      const auto& ref = fx.at("kernels").at(name).at(constant ? "constant" : "none");
      GprOptions o;
      o.kernel = kernel_from_name(name);
      o.constant_basis = constant;
      o.optimize = false;
      o.initial = fixed_parameters(o.kernel, fx.at("fixed"));
      GaussianProcessRegressor gp(o);
      gp.fit(X, y);
      const std::string what = std::string(name) + (constant ? " constant" : " none");
      expect_rel(gp.fitted_log_marginal_likelihood(), ref.at("lml").get<double>(), 1e-6, what + " lml");
      if (constant) expect_rel(gp.beta(), ref.at("beta").get<double>(), 1e-6, what + " beta");
      const Eigen::VectorXd mean = gp.predict(Xt), sd = gp.predict_variance(Xt).cwiseSqrt();
      const Eigen::VectorXd rm = vector(ref.at("mean")), rs = vector(ref.at("std"));
      for (Eigen::Index i = 0; i < Xt.rows(); ++i) {
        expect_rel(mean(i), rm(i), 1e-6, what + " mean");
        expect_rel(sd(i), rs(i), 1e-6, what + " std");
      }
    }
  }
}

TEST(Gpr, AnalyticGradientMatchesFiniteDifferences) {
  const auto fx = load_fixture("gpr_sklearn.json");
  const Eigen::MatrixXd X = matrix(fx.at("X"));
  const Eigen::VectorXd y = vector(fx.at("y"));
  for (const char* name : kKernels) {
    GprOptions o;
    o.kernel = kernel_from_name(name);
    GaussianProcessRegressor gp(o);
    gp.set_data(X, y);
    const Eigen::VectorXd p = fixed_parameters(o.kernel, fx.at("fixed"));
    Eigen::VectorXd g;
    gp.log_marginal_likelihood(p, &g);
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double h = 1e-5;  // central difference: truncation ~h^2 * |f'''| ~ 1e-9, rounding ~1e-16 / h
      Eigen::VectorXd a = p, b = p;
      a(k) += h, b(k) -= h;
      const double fd = (gp.log_marginal_likelihood(a) - gp.log_marginal_likelihood(b)) / (2 * h);
      EXPECT_NEAR(g(k), fd, 1e-6 * std::max(1.0, std::abs(fd))) << name << " parameter " << k;
    }
  }
}

TEST(Gpr, OptimisedLikelihoodNoWorseThanScikitLearn) {
  const auto fx = load_fixture("gpr_sklearn.json");
  const Eigen::MatrixXd X = matrix(fx.at("X"));
  const Eigen::VectorXd y = vector(fx.at("y"));
  for (const char* name : kKernels) {
    GprOptions o;
    o.kernel = kernel_from_name(name);
    o.constant_basis = false;  // sklearn's zero mean
    o.restarts = 2;            // as n_restarts_optimizer = 2 in the script
    GaussianProcessRegressor gp(o);
    gp.fit(X, y);
    const double ref = fx.at("kernels").at(name).at("optimised").at("lml").get<double>();
    // "no worse": allow 1e-6 relative for the optimisers' stopping tolerances
    EXPECT_GE(gp.fitted_log_marginal_likelihood(), ref - 1e-6 * std::abs(ref)) << name;
  }
}

TEST(Gpr, RecoversASmoothFunctionToTheNoiseLevel) {
  // y = sin(2 x0) + x1^2 / 2 + N(0, 0.05^2); a smooth function is in the SE / Matern class.
  // Held-out RMSE against the noisy targets must lie within 20 % of the noise level (issue 6, section 2).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto make = [&](int n, Eigen::MatrixXd& X, Eigen::VectorXd& y) {
    X.resize(n, 2);
    y.resize(n);
    for (int i = 0; i < n; ++i) {
      X(i, 0) = u(rng), X(i, 1) = u(rng);
      y(i) = std::sin(2 * X(i, 0)) + 0.5 * X(i, 1) * X(i, 1) + noise(rng);
    }
  };
  Eigen::MatrixXd X, Xt;
  Eigen::VectorXd y, yt;
  make(300, X, y);
  make(400, Xt, yt);
  for (const char* name : {"squared_exponential", "matern52", "rational_quadratic"}) {
    GprOptions o;
    o.kernel = kernel_from_name(name);
    o.restarts = 1;
    GaussianProcessRegressor gp(o);
    gp.fit(X, y);
    const double r = rmse(yt, gp.predict(Xt));
    EXPECT_GT(r, 0.8 * 0.05) << name;
    EXPECT_LT(r, 1.2 * 0.05) << name;
    // the fitted noise sigma_n estimates the true 0.05 (within 20 %)
    EXPECT_NEAR(gp.hyperparameters().at("sigma_n").get<double>(), 0.05, 0.01) << name;
  }
}

TEST(Gpr, ExponentialKernelRecoversAOneDimensionalFunction) {
  // The exponential (Ornstein-Uhlenbeck) kernel converges slowly on smooth functions in several dimensions;
  // in one dimension with 300 points it reaches the noise level (20 % band as above).
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::normal_distribution<double> noise(0.0, 0.1);
  auto make = [&](int n, Eigen::MatrixXd& X, Eigen::VectorXd& y) {
    X.resize(n, 1);
    y.resize(n);
    for (int i = 0; i < n; ++i) X(i, 0) = u(rng), y(i) = std::sin(1.5 * X(i, 0)) + noise(rng);
  };
  Eigen::MatrixXd X, Xt;
  Eigen::VectorXd y, yt;
  make(300, X, y);
  make(1000, Xt, yt);
  GprOptions o;
  o.kernel = GprKernel::exponential;
  GaussianProcessRegressor gp(o);
  gp.fit(X, y);
  const double r = rmse(yt, gp.predict(Xt));
  EXPECT_GT(r, 0.08);
  EXPECT_LT(r, 0.12);
}

TEST(Gpr, ModelFileRoundTripReproducesMeanAndStd) {
  const auto fx = load_fixture("gpr_sklearn.json");
  Table t;
  t.source = "fixture";
  t.names = {"x0", "x1", "x2", "y"};
  t.units = {"mm", "Hz", "", "m/s"};
  t.values.resize(static_cast<Eigen::Index>(fx.at("y").size()), 4);
  t.values.leftCols(3) = matrix(fx.at("X"));
  t.values.col(3) = vector(fx.at("y"));
  LearnerSettings s;
  s.gpr_restarts = 0;
  const Model m = Model::train(Task::regression, "gpr_matern52", t, {"x0", "x1", "x2"}, {"y"}, s);
  const Model r = Model::from_json(nlohmann::json::parse(m.to_json().dump()), "round trip");
  const Eigen::MatrixXd Xt = matrix(fx.at("X_test"));
  // JSON keeps 17 significant digits; re-factorising the same matrix reproduces the numbers to rounding
  EXPECT_LT((m.predict(Xt) - r.predict(Xt)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.predict_std(Xt) - r.predict_std(Xt)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(r.features()[1].unit, "Hz");
}
