// Latin-hypercube samples: every one of the n strata of every dimension holds exactly one point, the
// same seed gives the same points, another seed other points, and log-scale ranges are stratified in
// log(value).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sweep/lhs.hpp"

using namespace sievelab::sweep;

TEST(SweepLhs, EachStratumOfEachDimensionHoldsOnePoint) {
  for (const int n : {1, 2, 7, 50, 291}) {
    const auto s = latin_hypercube(n, 4, 12345);
    ASSERT_EQ(static_cast<int>(s.size()), n);
    for (int k = 0; k < 4; ++k) {
      std::vector<int> hits(static_cast<std::size_t>(n), 0);
      for (const auto& p : s) {
        ASSERT_GE(p[k], 0.0);
        ASSERT_LT(p[k], 1.0);
        ++hits[static_cast<std::size_t>(std::floor(p[k] * n))];
      }
      for (int h : hits) EXPECT_EQ(h, 1) << "n = " << n << ", dimension " << k;
    }
  }
}

TEST(SweepLhs, DeterministicForASeed) {
  EXPECT_EQ(latin_hypercube(20, 3, 7), latin_hypercube(20, 3, 7));
  EXPECT_NE(latin_hypercube(20, 3, 7), latin_hypercube(20, 3, 8));
  // the points for a seed are fixed by std::mt19937_64 (specified bit for bit by the standard) and the code
  // of lhs.cpp: these numbers changing would change the cases of every LHS sweep file (and its case ids)
  const auto s = latin_hypercube(4, 2, 7);
  EXPECT_EQ(s[0][0], 0.4729782941781191);
  EXPECT_EQ(s[0][1], 0.43893625868502417);
  EXPECT_EQ(s[3][0], 0.95813074513286145);
  EXPECT_EQ(s[2][1], 0.099361363603933467);
}

TEST(SweepLhs, LogScaleIsUniformInLogValue) {
  EXPECT_DOUBLE_EQ(scale_unit(0.0, 1.0, 100.0, true), 1.0);
  EXPECT_NEAR(scale_unit(0.5, 1.0, 100.0, true), 10.0, 1e-12);
  EXPECT_NEAR(scale_unit(1.0, 1.0, 100.0, true), 100.0, 1e-12);
  EXPECT_DOUBLE_EQ(scale_unit(0.25, 2.0, 6.0, false), 3.0);
}
