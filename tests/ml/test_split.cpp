// Seeded splits: sizes, disjointness and coverage, reproducibility, and the "too few rows" error.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "ml/error.hpp"
#include "ml/split.hpp"

using namespace sievelab::ml;

TEST(Split, MersenneTwisterMatchesTheStandardsReferenceValue) {
  // C++ [rand.predef]: the 10000th output of a default-constructed mt19937_64 is 9981545732273789042,
  // which is what makes a seeded split the same on every platform.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(Split, HoldoutIs70By30DisjointAndCoversAllRows) {
  const Split s = holdout_split(291, 0.3, 42);  // the 291 percolation cases of chapter 3.4.3
  EXPECT_EQ(s.test.size(), 87u);                // round(0.3 * 291) = 87
  EXPECT_EQ(s.train.size(), 204u);
  std::vector<int> all = s.train;
  all.insert(all.end(), s.test.begin(), s.test.end());
  std::sort(all.begin(), all.end());
  std::vector<int> expected(291);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(all, expected);
  EXPECT_EQ(holdout_split(291, 0.3, 42).test, s.test);  // same seed, same split
  EXPECT_NE(holdout_split(291, 0.3, 43).test, s.test);
}

TEST(Split, KFoldPartitionsTheRows) {
  const auto folds = kfold_splits(23, 5, 3);
  ASSERT_EQ(folds.size(), 5u);
  std::multiset<int> tested;
  for (const auto& f : folds) {
    EXPECT_EQ(f.train.size() + f.test.size(), 23u);
    EXPECT_TRUE(f.test.size() == 4u || f.test.size() == 5u);
    tested.insert(f.test.begin(), f.test.end());
  }
  EXPECT_EQ(tested.size(), 23u);
  EXPECT_EQ(std::set<int>(tested.begin(), tested.end()).size(), 23u);  // each row tested exactly once
}

TEST(Split, TooFewRowsIsAnError) {
  EXPECT_THROW(holdout_split(3, 0.3, 1), MlError);
  try {
    holdout_split(4, 0.3, 1);
    FAIL();
  } catch (const MlError& e) {
    EXPECT_NE(std::string(e.what()).find("too few rows for the split"), std::string::npos);
  }
}
