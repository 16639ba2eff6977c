// Classifiers of Table 6-3 on separable and non-separable fixtures with known Bayes accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ml/decision_tree.hpp"
#include "ml/learner_registry.hpp"
#include "ml/metrics.hpp"
#include "ml/roc.hpp"

using namespace sievelab::ml;

namespace {
struct Labelled {
  Eigen::MatrixXd X;
  std::vector<int> y;
};

// Two Gaussian classes, labels 0 / 1, means (-m, -m') and (+m, +m'), identity covariance times sd^2.
Labelled gaussians(int n, double m0, double m1, double sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, sd);
  Labelled d{Eigen::MatrixXd(n, 2), std::vector<int>(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const int c = i % 2;
    const double s = c ? 1.0 : -1.0;
    d.X(i, 0) = s * m0 + e(rng);
    d.X(i, 1) = s * m1 + e(rng);
    d.y[static_cast<std::size_t>(i)] = c;
  }
  return d;
}
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
}  // namespace

TEST(Classifiers, EveryLearnerSeparatesSeparableClasses) {
  // means +-(3, 3), sd 0.5: the classes overlap with probability Phi(-3 sqrt2 / 0.5) ~ 1e-17
  const Labelled tr = gaussians(200, 3, 3, 0.5, 1), te = gaussians(400, 3, 3, 0.5, 2);
  for (const auto& l : learners(Task::classification)) {
    auto c = make_classifier(l.id, 2);
    c->fit(tr.X, tr.y);
    EXPECT_DOUBLE_EQ(accuracy(te.y, c->predict(te.X)), 1.0) << l.id;
  }
}

TEST(Classifiers, NonSeparableAccuracyIsBoundedByBayes) {
  // means +-(0.5, 0), sd 1: Bayes rule x0 > 0 has accuracy Phi(0.5) = 0.6915. 4000 test rows give a binomial
  // sd of 0.0073, so no learner may exceed Bayes by more than 0.025 (3.4 sd). Linear rules (LDA, linear SVM)
  // reach Bayes within 0.025; every learner beats the 1-NN asymptotic bound 1 - 2 R (1 - R) = 0.573 minus
  // 0.03 for finite samples.
  const Labelled tr = gaussians(600, 0.5, 0.0, 1.0, 3), te = gaussians(4000, 0.5, 0.0, 1.0, 4);
  const double bayes = normal_cdf(0.5);
  for (const auto& l : learners(Task::classification)) {
    auto c = make_classifier(l.id, 2);
    c->fit(tr.X, tr.y);
    const double a = accuracy(te.y, c->predict(te.X));
    EXPECT_LT(a, bayes + 0.025) << l.id;
    EXPECT_GT(a, 0.573 - 0.03) << l.id;
    if (l.id == "linear_discriminant" || l.id == "svm_linear") {
      EXPECT_GT(a, bayes - 0.025) << l.id;
    }
  }
}

TEST(Classifiers, DiscriminantRocAreaMatchesTheory) {
  // For a score monotone in x0, AUC = P(x0_pos > x0_neg) = Phi(2 m / (sd sqrt 2)) = Phi(1/sqrt2) = 0.7602;
  // LDA's score is monotone in its fitted direction (~x0); sampling sd of the AUC on 4000 rows ~0.008.
  const Labelled tr = gaussians(600, 0.5, 0.0, 1.0, 5), te = gaussians(4000, 0.5, 0.0, 1.0, 6);
  auto c = make_classifier("linear_discriminant", 2);
  c->fit(tr.X, tr.y);
  std::vector<bool> pos;
  for (int v : te.y) pos.push_back(v == 1);
  EXPECT_NEAR(roc_curve(pos, c->score(te.X)).auc, normal_cdf(1.0 / std::sqrt(2.0)), 0.025);
}

TEST(Classifiers, TreePresetsRespectMaxNumSplits) {
  const Labelled tr = gaussians(600, 0.5, 0.0, 1.0, 7);  // noisy: trees want many splits
  const std::pair<const char*, int> presets[] = {{"tree_coarse", 4}, {"tree_medium", 20}, {"tree_fine", 100}};
  for (const auto& [id, splits] : presets) {
    DecisionTreeClassifier t(id, splits);
    t.fit(tr.X, tr.y);
    // coarse / medium: enough impure nodes of >= 10 rows to use every split; fine: at most 100 (layers of
    // small pure nodes run out first)
    if (splits < 100) {
      EXPECT_EQ(t.split_count(), splits) << id;
    } else {
      EXPECT_LE(t.split_count(), splits) << id;
      EXPECT_GT(t.split_count(), 20) << id;
    }
  }
}

TEST(Classifiers, JsonRoundTripKeepsPredictionsAndScores) {
  const Labelled tr = gaussians(300, 0.8, 0.3, 1.0, 8), te = gaussians(200, 0.8, 0.3, 1.0, 9);
  for (const auto& l : learners(Task::classification)) {
    auto c = make_classifier(l.id, 2);
    c->fit(tr.X, tr.y);
    const auto r = classifier_from_json(nlohmann::json::parse(c->to_json().dump()));
    EXPECT_EQ(r->predict(te.X), c->predict(te.X)) << l.id;
    // every double is written with 17 significant digits, so the state is restored exactly
    EXPECT_EQ(r->score(te.X), c->score(te.X)) << l.id;
  }
}
