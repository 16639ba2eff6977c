// Segregation index of a binary mixture (Brazil-nut runs, thesis chapter 3.3.2).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/common/error_message.hpp"
#include "core/analyses/segregation.hpp"
#include "core/errors.hpp"

namespace sievelab {
namespace {

TEST(Segregation, BrazilNutIsPositive) {
  // Large at 0.9, 1.0; small at 0.1, 0.2, 0.3 (floor z0 = 0): ⟨h⟩ = 0.95 and 0.2,
  // S = 0.75 / (0.5 · 1.15) = 1.304348; both large particles are among the 2 highest of 5.
  const Segregation s = segregation({1.0, 0.9}, {0.2, 0.1, 0.3}, 0.0);
  EXPECT_NEAR(s.mean_height_large, 0.95, 1e-12);
  EXPECT_NEAR(s.mean_height_small, 0.2, 1e-12);
  EXPECT_NEAR(s.index, 0.75 / 0.575, 1e-12);
  EXPECT_NEAR(s.large_top_fraction, 1.0, 1e-12);
  EXPECT_NEAR(s.large_bottom_fraction, 0.0, 1e-12);
  EXPECT_NEAR(s.top_bottom, 1.0, 1e-12);
  EXPECT_EQ(s.n_large, 2);
  EXPECT_EQ(s.n_small, 3);
}

TEST(Segregation, ReverseBrazilNutIsNegative) {
  const Segregation s = segregation({0.1, 0.2}, {0.9, 1.0, 0.8}, 0.0);
  // ⟨h⟩ = 0.15 and 0.9: S = −0.75 / 0.525.
  EXPECT_NEAR(s.index, -0.75 / 0.525, 1e-12);
  EXPECT_NEAR(s.top_bottom, -1.0, 1e-12);
}

TEST(Segregation, HeightsAreMeasuredFromTheFloor) {
  // The Brazil-nut arrangement lifted by 5 m with the floor at 5 m: the same index.
  const double s0 = segregation_index({1.0, 0.9}, {0.2, 0.1, 0.3}, 0.0);
  EXPECT_NEAR(segregation_index({6.0, 5.9}, {5.2, 5.1, 5.3}, 5.0), s0, 1e-9);
  // Measured from the wrong floor (z0 = 0 under the lifted bed) the index is much smaller.
  EXPECT_LT(segregation_index({6.0, 5.9}, {5.2, 5.1, 5.3}, 0.0), 0.2 * s0);
}

TEST(Segregation, MixedIsZero) {
  // Large at 0.1 and 0.9, small at 0.2 and 0.8: equal means, one large in each half.
  const Segregation s = segregation({0.1, 0.9}, {0.2, 0.8}, 0.0);
  EXPECT_NEAR(s.index, 0.0, 1e-12);
  EXPECT_NEAR(s.top_bottom, 0.0, 1e-12);
  // All at the same height: ties are shared, no class is favoured.
  const Segregation t = segregation({0.5, 0.5, 0.5}, {0.5, 0.5}, 0.0);
  EXPECT_NEAR(t.index, 0.0, 1e-12);
  EXPECT_NEAR(t.top_bottom, 0.0, 1e-12);
  EXPECT_NEAR(t.large_top_fraction, 0.4, 1e-12);  // 2 of the 5 ranks are the top half
}

TEST(Segregation, PartialSegregationHasAFractionalValue) {
  // 8 particles sorted: 0 S, 0.1 S, 0.15 L, 0.2 S | 0.6 S, 0.7 S, 0.9 L, 1.0 L: 2 of the 3 large on top,
  // 1 in the bottom half: (2 − 1)/3.
  EXPECT_NEAR(segregation_top_bottom({1.0, 0.15, 0.9}, {0.0, 0.1, 0.2, 0.6, 0.7}), 1.0 / 3.0, 1e-12);
  // Odd count: the middle particle belongs to neither half. Large in the middle: 0.
  EXPECT_NEAR(segregation_top_bottom({0.5}, {0.1, 0.9}), 0.0, 1e-12);
  // A tie straddling the boundary: ranks 0 S, (1, 2) tie of one L and one S, 3 L; halves are ranks {0, 1}
  // and {2, 3}: the tied L counts 1/2 in each, the top L fully: top = 1.5/2, bottom = 0.5/2.
  const Segregation s = segregation({0.5, 0.9}, {0.1, 0.5}, 0.0);
  EXPECT_NEAR(s.large_top_fraction, 0.75, 1e-12);
  EXPECT_NEAR(s.large_bottom_fraction, 0.25, 1e-12);
  EXPECT_NEAR(s.top_bottom, 0.5, 1e-12);
}

TEST(Segregation, BadInput) {
  EXPECT_NE(test::error_message([] { segregation({}, {0.1}, 0.0); }).find("large class has no particles"), std::string::npos);
  EXPECT_NE(test::error_message([] { segregation({0.1}, {}, 0.0); }).find("small class has no particles"), std::string::npos);
  EXPECT_NE(test::error_message([] { segregation_top_bottom({0.1}, {}); }).find("small class"), std::string::npos);
  EXPECT_NE(test::error_message([] { segregation({0.1}, {0.2}, 1.0); }).find("z0 = 1"), std::string::npos);  // below floor
  EXPECT_THROW(segregation({0.1, std::nan("")}, {0.2}, 0.0), InputError);
}

}  // namespace
}  // namespace sievelab
