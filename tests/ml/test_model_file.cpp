// Model files: self-description, round trip, training-range warnings and the bad-input errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "ml/compare.hpp"
#include "ml/error.hpp"
#include "ml/model_file.hpp"
#include "synthetic_data.hpp"

using namespace sievelab::ml;
using namespace sievelab::ml::testing;

namespace {
Table linear_table(int n, std::uint64_t seed) {
  const Data d = sample(n, 2, 0, 1, 0.05, seed, [](const Eigen::RowVectorXd& x) { return 2 * x(0) - x(1); });
  Table t;
  t.source = "synthetic";
  t.names = {"A", "f", "y"};
  t.units = {"mm", "Hz", "m/s"};
  t.values.resize(n, 3);
  t.values.leftCols(2) = d.X;
  t.values.col(2) = d.y;
  return t;
}
std::string path_of(const std::string& name) { return ::testing::TempDir() + "sievelab_ml_" + std::to_string(::getpid()) + name; }
}  // namespace

TEST(ModelFile, SelfDescribingAndRoundTrips) {
  const Table t = linear_table(60, 1);
  const Model m = Model::train(Task::regression, "linear", t, {"A", "f"}, {"y"});
  const nlohmann::json j = m.to_json();
  EXPECT_EQ(j.at("format"), "sievelab-model");
  EXPECT_EQ(j.at("version"), kModelFileVersion);
  EXPECT_EQ(j.at("learner_name"), "Linear regression");
  EXPECT_EQ(j.at("features").at(1).at("unit"), "Hz");
  EXPECT_DOUBLE_EQ(j.at("features").at(0).at("min").get<double>(), t.values.col(0).minCoeff());
  const std::string path = path_of("model.json");
  m.save(path);
  const Model r = Model::load(path);
  EXPECT_EQ(r.predict(t.select({"A", "f"})), m.predict(t.select({"A", "f"})));  // 17 digits: exact
  std::remove(path.c_str());
}

TEST(ModelFile, WarnsOutsideTheTrainingRange) {
  const Model m = Model::train(Task::regression, "linear", linear_table(60, 2), {"A", "f"}, {"y"});
  Eigen::MatrixXd x(2, 2);
  x << 0.5, 0.5, 1.5, 0.5;  // row 1: A = 1.5 mm above the training maximum (< 1)
  const auto w = m.range_warnings(x);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("row 1: A = 1.5 mm lies outside the training range"), std::string::npos);
}

TEST(ModelFile, OtherVersionOrFormatIsAClearError) {
  const Model m = Model::train(Task::regression, "linear", linear_table(30, 3), {"A", "f"}, {"y"});
  nlohmann::json j = m.to_json();
  j["version"] = kModelFileVersion + 1;
  try {
    Model::from_json(j, "old.json");
    FAIL();
  } catch (const MlError& e) {
    EXPECT_NE(std::string(e.what()).find("model file version 2, this sievelab reads version 1"), std::string::npos);
  }
  j = m.to_json();
  j["format"] = "something-else";
  EXPECT_THROW(Model::from_json(j, "x.json"), MlError);
  j = m.to_json();
  j.erase("outputs");
  EXPECT_THROW(Model::from_json(j, "x.json"), MlError);
  const std::string bad = path_of("bad.json");
  std::ofstream(bad) << "{not json";
  EXPECT_THROW(Model::load(bad), MlError);
  std::remove(bad.c_str());
}

TEST(ModelFile, ClassificationTargetMustHoldIntegerLabels) {
  Table t = linear_table(30, 4);
  EXPECT_THROW(Model::train(Task::classification, "tree_coarse", t, {"A", "f"}, {"y"}), MlError);
}

TEST(Compare, RegressionTableRanksTheRightLearner) {
  // y linear in (A, f) plus noise 0.05: every linear-family learner reaches RMSE ~ noise on the 30 % test set
  const Table t = linear_table(200, 5);
  CompareOptions o;
  o.learners = {"linear", "robust_linear", "svm_linear", "gpr_squared_exponential"};
  o.settings.gpr_restarts = 0;
  const Comparison c = compare_learners(Task::regression, t, {"A", "f"}, {"y"}, o);
  ASSERT_EQ(c.scores.size(), 4u);
  EXPECT_EQ(c.test_rows, 60);
  for (const auto& s : c.scores) {
    EXPECT_TRUE(s.error.empty()) << s.error;
    EXPECT_NEAR(s.rmse[0], 0.05, 0.01) << s.id;  // 60 test rows: sample sd within ~10 % of 0.05
    EXPECT_GT(s.r2[0], 0.99) << s.id;
  }
  const nlohmann::json j = comparison_to_json(c);
  EXPECT_EQ(j.at("learners").at(0).at("name"), "Linear regression");
  EXPECT_DOUBLE_EQ(j.at("learners").at(0).at("metrics").at("rmse_mean").get<double>(), c.scores[0].rmse_mean);
}

TEST(Compare, KFoldScoresEveryRowOnceOutOfFold) {
  // 5-fold: all 200 rows are predicted by a model that did not see them; for OLS on a linear function the
  // out-of-fold RMSE is the noise level times sqrt(1 + p/n_train) ~ 0.05 (p = 3, n_train = 160)
  const Table t = linear_table(200, 6);
  CompareOptions o;
  o.learners = {"linear"};
  o.kfold = 5;
  const Comparison c = compare_learners(Task::regression, t, {"A", "f"}, {"y"}, o);
  EXPECT_EQ(c.test_rows, 200);
  EXPECT_EQ(c.train_rows, 160);
  EXPECT_NEAR(c.scores[0].rmse[0], 0.05, 0.006);  // 200 rows: sample sd within ~5 % of 0.05
}
