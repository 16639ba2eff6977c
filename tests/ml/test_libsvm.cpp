// LIBSVM through sievelab against LIBSVM's own svm-train / svm-predict (fixtures/make_libsvm_fixture.py),
// MATLAB's kernel-scale and box conventions, and noisy-function recovery.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fixture_json.hpp"
#include "ml/learner_registry.hpp"
#include "ml/libsvm_learner.hpp"
#include "ml/metrics.hpp"
#include "synthetic_data.hpp"

using namespace sievelab::ml;
using namespace sievelab::ml::testing;

TEST(Libsvm, LoadedSvmTrainModelReproducesSvmPredict) {
  const auto fx = load_fixture("libsvm_cli.json");
  for (const auto& c : fx.at("cases")) {
    const Eigen::MatrixXd Xt = matrix(fx.at(c.at("data").get<std::string>()).at("X_test"));
    LibsvmModel m;
    m.load_text(c.at("model_text").get<std::string>());
    const Eigen::VectorXd ref = vector(c.at("predictions"));
    // the same model evaluated by the same library: equal up to svm-predict's %.17g printing
    for (Eigen::Index i = 0; i < Xt.rows(); ++i)
      EXPECT_NEAR(m.predict_row(Xt.row(i)), ref(i), 1e-14 * std::max(1.0, std::abs(ref(i)))) << c.at("name").get<std::string>();
  }
}

TEST(Libsvm, TrainingThroughTheWrapperMatchesSvmTrain) {
  const auto fx = load_fixture("libsvm_cli.json");
  for (const auto& c : fx.at("cases")) {
    const auto& data = fx.at(c.at("data").get<std::string>());
    const Eigen::MatrixXd X = matrix(data.at("X")), Xt = matrix(data.at("X_test"));
    const Eigen::VectorXd y = vector(data.at("y"));
    SvmOptions o;
    const auto k = c.at("kernel").get<std::string>();
    o.kernel = k == "linear" ? SvmKernel::linear : k == "polynomial" ? SvmKernel::polynomial : SvmKernel::gaussian;
    o.degree = c.at("degree").get<int>();
    o.gamma = c.at("gamma").get<double>();  // as svm-train -g (= 1 / s^2 in MATLAB's terms)
    LibsvmModel m;
    m.train(X, y, c.at("svm_type").get<int>(), o, c.at("C").get<double>(), c.at("p").get<double>());
    const Eigen::VectorXd ref = vector(c.at("predictions"));
    for (Eigen::Index i = 0; i < Xt.rows(); ++i) {
      // Same library, parameters and data, same iteration count; yet an in-process svm_train() (even
      // from plain C) and the svm-train binary differ by ~1e-8 relative in the free support-vector
      // coefficients (observed, cause not found). 1e-6 relative is far below the solver's own stopping
      // tolerance (-e 0.001) and still catches any difference in parameters or kernel conventions.
      // Labels (classification) must be identical.
      EXPECT_NEAR(m.predict_row(Xt.row(i)), ref(i), 1e-6 * std::max(1.0, std::abs(ref(i))))
          << c.at("name").get<std::string>() << " row " << i;
    }
  }
}

TEST(Libsvm, MatlabInterquartileRange) {
  // MATLAB iqr([1 2 3 4 5 6 7 8]) = 6.5 - 2.5 = 4 (quantiles at (i - 0.5)/n); odd n: iqr(1:5) = 4.25 - 1.75
  Eigen::VectorXd a(8), b(5);
  a << 8, 1, 7, 2, 6, 3, 5, 4;
  b << 1, 2, 3, 4, 5;
  EXPECT_DOUBLE_EQ(interquartile_range(a), 4.0);
  EXPECT_DOUBLE_EQ(interquartile_range(b), 2.5);
}

TEST(Libsvm, MatlabGaussianPresetsSetKernelScale) {
  // Fine / medium / coarse Gaussian SVM: s = sqrt(P)/4, sqrt(P), 4 sqrt(P); P = 4 gives 0.5, 2, 8
  const double expected[] = {0.5, 2.0, 8.0};
  const char* ids[] = {"svm_fine_gaussian", "svm_medium_gaussian", "svm_coarse_gaussian"};
  const Data d = sample(30, 4, -1, 1, 0.0, 1, [](const Eigen::RowVectorXd& x) { return x.sum(); });
  for (int i = 0; i < 3; ++i) {
    auto m = make_regressor(ids[i], 4);
    m->fit(d.X, d.y);
    EXPECT_DOUBLE_EQ(m->hyperparameters().at("kernel_scale").get<double>(), expected[i]) << ids[i];
    EXPECT_DOUBLE_EQ(m->hyperparameters().at("box_used").get<double>(), interquartile_range(d.y) / 1.349);
    EXPECT_DOUBLE_EQ(m->hyperparameters().at("epsilon_used").get<double>(), interquartile_range(d.y) / 13.49);
  }
}

TEST(Libsvm, SvrRecoversFunctionsInItsClass) {
  // linear SVR on a linear function, cubic SVR on a cubic polynomial, Gaussian SVR on a smooth function;
  // held-out RMSE against noisy targets within 20 % of the noise level (0.1); 1000 test rows.
  struct Case {
    const char* id;
    std::function<double(const Eigen::RowVectorXd&)> f;
  };
  const Case cases[] = {
      {"svm_linear", [](const Eigen::RowVectorXd& x) { return 1.0 + 2.0 * x(0) - x(1); }},
      {"svm_cubic", [](const Eigen::RowVectorXd& x) { return x(0) * x(0) * x(1) - 0.5 * x(1); }},
      {"svm_quadratic", [](const Eigen::RowVectorXd& x) { return x(0) * x(0) - x(0) * x(1) + 0.5 * x(1); }},
      {"svm_medium_gaussian", [](const Eigen::RowVectorXd& x) { return std::sin(1.5 * x(0)) + 0.5 * x(1); }},
      // coarse (s = 4 sqrt2): nearly linear kernel features, a gently curved function
      {"svm_coarse_gaussian", [](const Eigen::RowVectorXd& x) { return 0.8 * x(0) - 0.5 * x(1) + 0.1 * x(0) * x(0); }},
      // fine (s = sqrt2 / 4): a function varying on that short scale
      {"svm_fine_gaussian", [](const Eigen::RowVectorXd& x) { return std::sin(3.0 * x(0)) * std::cos(2.0 * x(1)); }},
  };
  for (const auto& c : cases) {
    const int n = std::string(c.id) == "svm_fine_gaussian" ? 1500 : 400;  // a fine kernel needs dense data
    const Data tr = sample(n, 2, -1.7, 1.7, 0.1, 21, c.f), te = sample(1000, 2, -1.7, 1.7, 0.1, 22, c.f);
    auto m = make_regressor(c.id, 2);
    m->fit(tr.X, tr.y);
    const double r = rmse(te.y, m->predict(te.X));
    EXPECT_GT(r, 0.08) << c.id;
    EXPECT_LT(r, 0.12) << c.id;
  }
}
