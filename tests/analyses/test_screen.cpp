// Screen analyses (core/analyses/screen.*) against values worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analyses/screen.hpp"
#include "core/errors.hpp"

using namespace sievelab;

TEST(PartitionCurve, OverflowFractionPerClass) {
  const auto p = partition_curve({0, 1, 3, 4, 0}, {4, 3, 1, 0, 0});
  ASSERT_EQ(p.size(), 5u);
  EXPECT_DOUBLE_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 0.25);
  EXPECT_DOUBLE_EQ(p[2], 0.75);
  EXPECT_DOUBLE_EQ(p[3], 1.0);
  EXPECT_TRUE(std::isnan(p[4]));  // nothing came out
  EXPECT_THROW(partition_curve({1}, {1, 2}), InputError);
  EXPECT_THROW(partition_curve({-1}, {1}), InputError);
}

TEST(PartitionCurve, CutSizesByLinearInterpolation) {
  // p = 0, .25, .75, 1 at d = 1, 2, 3, 4: d25 = 2 and d75 = 3 exactly, d50 halfway, Ep = (3 − 2)/2 (Eq. 2.6)
  const CutSizes c = cut_sizes({1, 2, 3, 4}, {0, 0.25, 0.75, 1});
  ASSERT_TRUE(c.d25 && c.d50 && c.d75 && c.ep);
  EXPECT_DOUBLE_EQ(*c.d25, 2.0);
  EXPECT_DOUBLE_EQ(*c.d50, 2.5);
  EXPECT_DOUBLE_EQ(*c.d75, 3.0);
  EXPECT_DOUBLE_EQ(*c.ep, 0.5);
  // a curve that starts above 25 % and 50 %: those cuts are undefined; d75 between 0.6 and 0.9: 1 + 0.15/0.3
  const CutSizes high = cut_sizes({1, 2}, {0.6, 0.9});
  EXPECT_FALSE(high.d25);
  EXPECT_FALSE(high.d50);
  ASSERT_TRUE(high.d75);
  EXPECT_DOUBLE_EQ(*high.d75, 1.5);
  EXPECT_FALSE(high.ep);
  // classes without particles out are skipped: 0.2 at d = 1, (none at 2), 0.8 at 3 -> d50 = 2
  EXPECT_DOUBLE_EQ(*cut_size({1, 2, 3}, {0.2, NAN, 0.8}, 0.5), 2.0);
  // never reaching the level
  EXPECT_FALSE(cut_size({1, 2}, {0.1, 0.2}, 0.5));
  EXPECT_THROW(cut_size({2, 1}, {0, 1}, 0.5), InputError);
}

TEST(ScreenEfficiencies, Equations2_1To2_5) {
  // two classes, 1 mm (undersize) and 5 mm (oversize), cut 3 mm; feed 10 + 10, overflow 2 + 9, underflow 8 + 1.
  // Mf = 1/2, Mo = 2/11, Mu = 8/9.
  const Efficiencies e = screen_efficiencies({1e-3, 5e-3}, {10, 10}, {2, 9}, {8, 1}, 3e-3);
  EXPECT_DOUBLE_EQ(e.feed_undersize, 0.5);
  EXPECT_DOUBLE_EQ(e.overflow_undersize, 2.0 / 11);
  EXPECT_DOUBLE_EQ(e.underflow_undersize, 8.0 / 9);
  EXPECT_DOUBLE_EQ(e.eta_o, 0.9);  // 11·(9/11) / (20·1/2): 9 of the 10 oversize in the overflow
  EXPECT_DOUBLE_EQ(e.eta_u, 0.8);  // 9·(8/9) / (20·1/2): 8 of the 10 undersize in the underflow
  EXPECT_DOUBLE_EQ(e.overall, 0.72);
  // Eq. 2.4 with e = 50 %, v = 200/11 %: 100·(350/11)/(50·900/11)·100 = 700/9 %
  EXPECT_NEAR(e.undersize_removal_percent, 700.0 / 9, 1e-12);
  // Eq. 2.5 with f = 1/2 and c = 9/11 above the cut: (7/22)/(9/22) = 7/9
  EXPECT_NEAR(e.overall_eq25, 7.0 / 9, 1e-15);
}

TEST(LinearTrend, SlopeAndItsStandardError) {
  const Trend exact = linear_trend({0, 1, 2, 3}, {2, 5, 8, 11});
  EXPECT_DOUBLE_EQ(exact.slope, 3.0);
  EXPECT_DOUBLE_EQ(exact.intercept, 2.0);
  EXPECT_DOUBLE_EQ(exact.slope_se, 0.0);
  // residuals +1, −1, −1, +1 about y = 0: slope 0, SSE 4, Stt 5 -> se = sqrt(4/2/5)
  const Trend noisy = linear_trend({0, 1, 2, 3}, {1, -1, -1, 1});
  EXPECT_NEAR(noisy.slope, 0.0, 1e-15);
  EXPECT_NEAR(noisy.slope_se, std::sqrt(0.4), 1e-15);
}

TEST(JudgeScreen, SteadyChokedUndetermined) {
  std::vector<double> t, flat, rising;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.01 * i);
    flat.push_back(1000 + (i % 2 ? 5 : -5));
    rising.push_back(1000 + 300 * 0.01 * i + (i % 2 ? 5 : -5));  // +300/s
  }
  // balanced: 1000 fed, 990 out (|10| <= 0.1·1000 + 3·sqrt(1990))
  const ScreenJudgement steady = judge_screen({1000, 500}, {990, 505}, t, flat, 1.0, 0.1, 0.05);
  EXPECT_EQ(steady.state, "steady") << steady.reason;
  // hold-up growing at 300/s with 1500 fed per second: 20 % of the feed stays on the deck
  const ScreenJudgement choked = judge_screen({1000, 500}, {800, 400}, t, rising, 1.0, 0.1, 0.05);
  EXPECT_EQ(choked.state, "choked") << choked.reason;
  EXPECT_NEAR(choked.holdup.slope, 300.0, 1.0);
  // out of balance (a class short by half) but no significant growth: undetermined
  const ScreenJudgement unsure = judge_screen({1000, 500}, {1000, 250}, t, flat, 1.0, 0.1, 0.05);
  EXPECT_EQ(unsure.state, "undetermined") << unsure.reason;
  EXPECT_FALSE(unsure.classes[1].balanced);
  EXPECT_TRUE(unsure.classes[0].balanced);
}
