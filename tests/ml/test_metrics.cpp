// Metrics against hand-computed values and an independent (brute-force) AUC.
#include <gtest/gtest.h>

#include <random>

#include "ml/metrics.hpp"
#include "ml/partition_curve.hpp"
#include "ml/roc.hpp"

using namespace sievelab::ml;

TEST(Metrics, RmseAndRSquaredByHand) {
  Eigen::VectorXd t(4), p(4);
  t << 1, 2, 3, 4;
  p << 1, 2, 3, 6;
  EXPECT_DOUBLE_EQ(rmse(t, p), 1.0);             // sqrt(4 / 4)
  EXPECT_DOUBLE_EQ(r_squared(t, p), 1.0 - 4.0 / 5.0);  // SS_tot = 2.25 + 0.25 + 0.25 + 2.25
}

TEST(Metrics, ConfusionPpvTpr) {
  // truth 1 1 1 0 0 0 0, predicted 1 1 0 1 0 0 0: TP 2, FN 1, FP 1, TN 3
  const std::vector<int> t{1, 1, 1, 0, 0, 0, 0}, p{1, 1, 0, 1, 0, 0, 0};
  const Confusion c = confusion_matrix(t, p);
  EXPECT_EQ(c.counts(1, 1), 2);
  EXPECT_EQ(c.counts(1, 0), 1);
  EXPECT_EQ(c.counts(0, 1), 1);
  EXPECT_DOUBLE_EQ(c.accuracy(), 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(c.ppv(1), 2.0 / 3.0);  // Eq. 6.6
  EXPECT_DOUBLE_EQ(c.tpr(1), 2.0 / 3.0);  // Eq. 6.7
  EXPECT_DOUBLE_EQ(c.ppv(0), 3.0 / 4.0);
}

TEST(Metrics, AucEqualsMannWhitneyProbability) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 1);
  const int N = 300;
  std::vector<bool> pos(N);
  Eigen::VectorXd s(N);
  for (int i = 0; i < N; ++i) {
    pos[static_cast<std::size_t>(i)] = i % 3 == 0;
    s(i) = std::round(4.0 * (n(rng) + (pos[static_cast<std::size_t>(i)] ? 0.8 : 0.0))) / 4.0;  // coarse: many ties
  }
  double wins = 0, pairs = 0;  // P(score_pos > score_neg) + 0.5 P(tie), by brute force over all pairs
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      if (pos[static_cast<std::size_t>(i)] && !pos[static_cast<std::size_t>(j)]) {
        pairs += 1;
        wins += s(i) > s(j) ? 1.0 : s(i) == s(j) ? 0.5 : 0.0;
      }
  const RocCurve r = roc_curve(pos, s);
  EXPECT_NEAR(r.auc, wins / pairs, 1e-12);  // same quantity, rounding only
  EXPECT_DOUBLE_EQ(r.fpr.back(), 1.0);
  EXPECT_DOUBLE_EQ(r.tpr.back(), 1.0);
}

TEST(PartitionCurve, CutSizesAndProbableError) {
  Eigen::VectorXd d(5), e(5);
  d << 1, 2, 3, 4, 5;
  e << 0.0, 0.2, 0.5, 0.9, 1.0;
  const CutSizes c = cut_sizes(d, e);
  EXPECT_DOUBLE_EQ(c.d25, 2.0 + 0.05 / 0.3);  // between (2, 0.2) and (3, 0.5)
  EXPECT_DOUBLE_EQ(c.d50, 3.0);
  EXPECT_DOUBLE_EQ(c.d75, 3.0 + 0.25 / 0.4);
  EXPECT_DOUBLE_EQ(c.ep, 0.5 * (c.d75 - c.d25));  // Eq. 2.6
  Eigen::VectorXd f(2), o(2);
  f << 10, 0;
  o << 4, 0;
  const Eigen::VectorXd pc = partition_curve(f, o);
  EXPECT_DOUBLE_EQ(pc(0), 0.4);
  EXPECT_TRUE(std::isnan(pc(1)));
}
