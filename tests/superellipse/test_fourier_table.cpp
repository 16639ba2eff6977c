// Fourier-table model (thesis 7.2.3, Eq. 7.11-7.14) against closed-form spectra and the exact solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/superellipse/fourier_table.hpp"
#include "core/superellipse/table_contact_batch.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"
#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace se = sievelab::superellipse;

namespace {
constexpr double deg = M_PI / 180.0;
}

// X_jk = 3 + 2 cos(2 pi 2j/n) + 0.5 sin(2 pi (3j + 5k)/n) has, by Eq. 7.11, |x_00| = 3 n^2, |x_{+-2,0}| = n^2 and
// |x_{+-(3,5)}| = n^2/4 (all others zero). With x_max = n^2: lambda = 0.3 keeps 3 terms, lambda = 0.2 keeps 5, and
// the kept series reproduces the grid to rounding.
TEST(FourierSeries, KeptTermsOfAKnownSpectrum) {
  const int n = 36;
  std::vector<double> grid(n * n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)
      grid[j * n + k] = 3.0 + 2.0 * std::cos(2 * M_PI * 2 * j / n) + 0.5 * std::sin(2 * M_PI * (3.0 * j + 5.0 * k) / n);
  const se::FourierSeries a = se::truncated_dft(grid, n, 0.3);
  EXPECT_NEAR(a.x_max, n * n, 1e-9);
  EXPECT_EQ(a.full_spectrum_terms(), 3);
  const se::FourierSeries b = se::truncated_dft(grid, n, 0.2);
  EXPECT_EQ(b.full_spectrum_terms(), 5);
  const std::vector<double> back = se::inverse_series(b);
  for (int i = 0; i < n * n; ++i) EXPECT_NEAR(back[i], grid[i], 1e-12);
  const std::vector<double> part = se::inverse_series(a);  // the sine term is dropped
  EXPECT_NEAR(part[1 * n + 2], 3.0 + 2.0 * std::cos(2 * M_PI * 2 / n), 1e-12);
}

TEST(FourierSeries, RejectsBadLambdaAndGrid) {
  std::vector<double> grid(16, 1.0);
  EXPECT_THROW(se::truncated_dft(grid, 4, 0.0), std::invalid_argument);
  EXPECT_THROW(se::truncated_dft(grid, 4, 1.0), std::invalid_argument);
  EXPECT_THROW(se::truncated_dft(grid, 5, 0.1), std::invalid_argument);
}

// Eq. 7.14: bilinear interpolation is exact for a function bilinear in the cell, and wraps at 360 degrees.
TEST(FourierTableLookup, BilinearInterpolationIsExactForBilinearData) {
  const int n = 8;
  std::vector<double> X(n * n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) X[j * n + k] = 1.0 + 2.0 * j + 3.0 * k + 0.5 * j * k;
  const double step = 2 * M_PI / n;
  EXPECT_NEAR(se::interpolate_table(X.data(), n, 2.25 * step, 3.5 * step), 1 + 4.5 + 10.5 + 0.5 * 2.25 * 3.5, 1e-12);
  // Between the last node and the first (wrap-around): halfway between X[7][0] and X[0][0].
  EXPECT_NEAR(se::interpolate_table(X.data(), n, 7.5 * step, 0.0), 0.5 * (X[7 * n] + X[0]), 1e-12);
  EXPECT_NEAR(se::interpolate_table(X.data(), n, -0.5 * step, 2 * M_PI), 0.5 * (X[7 * n] + X[0]), 1e-12);
}

// The database fills three quarters by half-turn symmetry: every node must equal a direct exact solve (to the
// solver's 1e-12 tolerance), also for two different shapes.
TEST(OverlapDatabase, SymmetryFilledNodesEqualDirectSolves) {
  const se::ShapePair pair{se::make_shape(2.5, 2.0), se::make_shape(1.5, 1.5, 0.7)};
  const int n = 12;
  const se::OverlapGrids db = se::build_overlap_database(pair, n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      const se::OverlapParameters p = se::exact_overlap_parameters(pair.i, pair.j, j * 2 * M_PI / n, k * 2 * M_PI / n);
      ASSERT_TRUE(p.ok());
      EXPECT_NEAR(db.h_max[j * n + k], p.h_max, 1e-11);
      EXPECT_NEAR(db.n0x[j * n + k], p.n0.x, 1e-9);
      EXPECT_NEAR(db.n1y[j * n + k], p.n1.y, 1e-9);
    }
  EXPECT_THROW(se::build_overlap_database(pair, 7), std::invalid_argument);
}

// Figures 7-6 and 7-8 for the shape of Figure 7-6a (eta = 1.5, alpha = 2.5) at lambda = 0.02: the thesis reports
// about 40 kept terms for h_max, mean h_max error below 0.006 D and mean n1 error below 2 degrees against the
// database (the exact solver, itself checked against the independent reference in test_common_normal.cpp).
class ThesisShapeTable : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const se::Shape s = se::make_shape(1.5, 2.5);
    pair_ = new se::ShapePair{s, s};
    db_ = new se::OverlapGrids(se::build_overlap_database(*pair_, 360));
    model_ = new se::FourierTableModel(se::make_fourier_table(*pair_, *db_, 0.02));
    grids_ = new se::FourierTableGrids(se::evaluate_fourier_table(*model_));
  }
  static void TearDownTestSuite() {
    delete grids_;
    delete model_;
    delete db_;
    delete pair_;
  }
  static se::ShapePair* pair_;
  static se::OverlapGrids* db_;
  static se::FourierTableModel* model_;
  static se::FourierTableGrids* grids_;
};
se::ShapePair* ThesisShapeTable::pair_ = nullptr;
se::OverlapGrids* ThesisShapeTable::db_ = nullptr;
se::FourierTableModel* ThesisShapeTable::model_ = nullptr;
se::FourierTableGrids* ThesisShapeTable::grids_ = nullptr;

TEST_F(ThesisShapeTable, KeptTermsAndNodeErrorsMatchFigures7_6And7_8) {
  // "about 40": the thesis reads it off a chart; +-10 terms.
  EXPECT_GE(model_->h_max.full_spectrum_terms(), 30);
  EXPECT_LE(model_->h_max.full_spectrum_terms(), 50);
  const se::TableErrors e = se::node_errors(*db_, *grids_, pair_->i);
  EXPECT_LT(e.mean_h_over_d, 0.006);
  EXPECT_LT(e.mean_n1_deg, 2.0);
}

// The table is kept for one symmetry class only (theta in [0, pi/2], phi in [0, pi): an eighth of the nodes). At
// any angles, including negative ones, several turns away and the class boundaries, its lookup must equal Eq. 7.14
// on the full 360 x 360 grids of the truncated series (Eq. 7.13). h_max and n0 have the mirror symmetry to the
// solver's rounding (within 1e-9). n1 does not quite: at 88 of the 129 600 database nodes (tip against tip, theta
// and phi near 0), the 5 % overlap has two mirror-image common-normal solutions of equal depth and the solver
// keeps one of them, so the full grid's series differs from its mirror image by up to 0.004 near there and by less
// than 2e-4 on average (0.2 and 0.01 degrees, against the table's own mean n1 error of 2 degrees); the reduced
// table uses the mirror image consistently.
TEST_F(ThesisShapeTable, SymmetryReducedLookupEqualsFullGrid) {
  const se::OverlapGrids& full = grids_->values;
  const se::FourierTableView tv = grids_->view();
  EXPECT_EQ(grids_->interleaved.size(), std::size_t{92} * 180 * se::kTableComponents);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-20.0, 20.0);
  const double deg = M_PI / 180.0;
  std::vector<std::pair<double, double>> angles = {{0, 0},
                                                   {90 * deg, 0},
                                                   {90 * deg, 45.5 * deg},
                                                   {180 * deg, 179.5 * deg},
                                                   {-90 * deg, -1e-14},
                                                   {270.25 * deg, 359.9 * deg}};
  for (int c = 0; c < 4000; ++c) angles.push_back({U(rng), U(rng)});
  double worst_h_n0 = 0.0, worst_n1 = 0.0, mean_n1 = 0.0;
  for (const auto& angle : angles) {
    const double theta = angle.first, phi = angle.second;  // not a structured binding: clang < 16 cannot capture one
    const se::OverlapParameters r = se::table_overlap_parameters(tv, theta, phi);
    auto full_at = [&](const std::vector<double>& X) { return se::interpolate_table(X.data(), full.n, theta, phi); };
    worst_h_n0 = std::max({worst_h_n0, std::fabs(r.h_max - full_at(full.h_max)), std::fabs(r.n0.x - full_at(full.n0x)),
                           std::fabs(r.n0.y - full_at(full.n0y))});
    const double e1 = std::max(std::fabs(r.n1.x - full_at(full.n1x)), std::fabs(r.n1.y - full_at(full.n1y)));
    worst_n1 = std::max(worst_n1, e1);
    mean_n1 += e1 / angles.size();
  }
  EXPECT_LT(worst_h_n0, 1e-9);
  EXPECT_LT(worst_n1, 5e-3);
  EXPECT_LT(mean_n1, 3e-4);
  std::printf("reduced table against the full grid: h_max, n0 %.2g; n1 worst %.2g, mean %.2g\n", worst_h_n0,
              worst_n1, mean_n1);
  // The onset points (linearised lookup) follow the same symmetries.
  const se::OverlapParameters r = se::table_overlap_parameters(tv, 2.0, -1.0);
  EXPECT_NEAR(r.c0.x, se::interpolate_table(full.c0x.data(), full.n, 2.0, -1.0), 1e-9);
  EXPECT_NEAR(r.c0.y, se::interpolate_table(full.c0y.data(), full.n, 2.0, -1.0), 1e-9);
}

// Between the nodes the bilinear lookup adds its own error; against fresh exact solves at 1000 random angles the
// mean h_max error stays below 0.006 D and the mean n1 error below 2.5 degrees (measured 0.0034 D and 2.06 deg;
// the thesis's 2 degrees is quoted at the nodes).
TEST_F(ThesisShapeTable, RandomPointErrorsAgainstExactSolver) {
  const se::TableErrors e = se::random_point_errors(*model_, *grids_, 1000, 7);
  EXPECT_LT(e.mean_h_over_d, 0.006);
  EXPECT_LT(e.mean_n1_deg, 2.5);
}

// World-frame contact from the table (thesis lookup, and the linearised one) against the exact solver at random
// positions and orientations with delta_h in (0, 10 %): the depth error is bounded by the h_max error (0.006 D
// mean) plus second-order terms, so the mean depth error must stay below 0.006 D = 0.012 here (a = 1, D = 2).
TEST_F(ThesisShapeTable, WorldFrameContactAgreesWithExactSolver) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const se::FourierTableView tv = grids_->view();
  double sum = 0.0, sum_fast = 0.0, point = 0.0, point_fast = 0.0;
  int count = 0;
  for (int c = 0; c < 300; ++c) {
    const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
    const se::OnsetResult on = se::onset_contact(pair_->i, pair_->j, theta, phi);
    ASSERT_TRUE(on.ok());
    const double L = (1.0 - 0.1 * U(rng)) * on.h_max;
    const se::Vec2 xi{U(rng), U(rng)};
    const se::Body bi{pair_->i, xi, ai}, bj{pair_->j, xi + L * se::unit_from_angle(theta + ai), ai + phi};
    const se::ContactGeometry exact = se::solve_common_normal(bi, bj);
    const se::ContactGeometry table = se::table_contact(tv, bi, bj);
    const se::ContactGeometry fast = se::table_contact_linearised(tv, bi, bj);
    ASSERT_TRUE(exact.ok());
    sum += std::fabs(table.depth - exact.depth);
    sum_fast += std::fabs(fast.depth - exact.depth);
    point += se::norm(table.point - exact.point);
    point_fast += se::norm(fast.point - exact.point);
    ++count;
  }
  std::printf("mean |d_n error|: table %.3g, linearised %.3g; mean contact point error: %.3g, %.3g (D = 2)\n",
              sum / count, sum_fast / count, point / count, point_fast / count);
  EXPECT_LT(sum / count, 0.012);
  EXPECT_LT(sum_fast / count, 0.012);
  // The contact point inherits the normal's error times the local radius of curvature; the thesis gives no
  // bound, so a loose 0.02 D = 0.04 is asserted for both lookups (it guards against a wrong frame or sign,
  // which would give errors of order D).
  EXPECT_LT(point / count, 0.04);
  EXPECT_LT(point_fast / count, 0.04);
}

// The table's d_n = (P_i - P_j).n with P_i, P_j from Eq. 7.7 is never below the exact d_n (the common normal
// minimises (P_i - P_j).n over n), on either side of the table's onset (delta_h from -5 % to 10 %), and it is
// continuous through delta_h = 0: the table cannot lose a contact the exact solver has (the previous rule, zero
// force for delta_h <= 0, lost those whose overlap was below the table's h_max error).
TEST_F(ThesisShapeTable, TableDepthBoundsExactDepthAndIsContinuousAtOnset) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const se::FourierTableView tv = grids_->view();
  int exact_touching = 0, table_touching_too = 0;
  for (int c = 0; c < 400; ++c) {
    const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
    const double h_table = se::table_overlap_parameters(tv, theta, phi).h_max;
    const double L = (1.05 - 0.15 * U(rng)) * h_table;
    const se::Vec2 xi{U(rng), U(rng)};
    const se::Body bi{pair_->i, xi, ai}, bj{pair_->j, xi + L * se::unit_from_angle(theta + ai), ai + phi};
    const se::ContactGeometry exact = se::solve_common_normal(bi, bj), table = se::table_contact(tv, bi, bj);
    ASSERT_TRUE(exact.ok());
    EXPECT_GE(table.depth, exact.depth - 1e-12) << "theta " << theta << " phi " << phi << " L/h " << L / h_table;
    if (exact.depth > 0.0) ++exact_touching, table_touching_too += table.depth > 0.0;
    // Continuity at the onset: just inside and just outside the table's h_max.
    auto at = [&](double f) {
      return se::table_contact(tv, bi, se::Body{pair_->j, xi + f * h_table * se::unit_from_angle(theta + ai), ai + phi})
          .depth;
    };
    EXPECT_NEAR(at(1.0 - 1e-9), at(1.0 + 1e-9), 1e-8);
  }
  EXPECT_GT(exact_touching, 100);
  EXPECT_EQ(table_touching_too, exact_touching);
}

// Binary mixture (Figure 7-15 shapes: I eta = 3, alpha = 1; II eta = 1.5, alpha = 3, both of circumscribed
// radius 1): the I-II table used with i of shape II (roles exchanged) gives the exact solver's depth and normal
// within the table's error: mean depth error below 0.006 D and mean normal error below 3 degrees (a coarse
// 120-node grid keeps the test fast; at 360 nodes the errors are smaller).
TEST(FourierTableMixture, EitherOrderAgreesWithExactSolver) {
  const se::Shape one = se::make_shape(3.0, 1.0, 1.0 / se::circumscribed_radius(se::make_shape(3.0, 1.0)));
  const se::Shape two = se::make_shape(1.5, 3.0);
  const se::ShapePair pair{one, two};
  const se::OverlapGrids db = se::build_overlap_database(pair, 120);
  const se::FourierTableGrids grids = se::evaluate_fourier_table(se::make_fourier_table(pair, db, 0.02));
  const se::FourierTableView tv = grids.view();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double depth_err = 0.0, normal_err = 0.0;
  const int count = 200;
  for (int c = 0; c < count; ++c) {
    const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
    const se::OnsetResult on = se::onset_contact(two, one, theta, phi);  // i = shape II, j = shape I
    ASSERT_TRUE(on.ok());
    const double L = (1.0 - 0.08 * U(rng) - 0.01) * on.h_max;
    const se::Body bi{two, {0.0, 0.0}, ai}, bj{one, L * se::unit_from_angle(theta + ai), ai + phi};
    const se::ContactGeometry exact = se::solve_common_normal(bi, bj);
    const se::ContactGeometry table = se::table_contact_either_order(tv, bi, bj, true);
    ASSERT_TRUE(exact.ok());
    depth_err += std::fabs(table.depth - exact.depth) / (2.0 * count);
    normal_err += se::angle_between_deg(table.normal, exact.normal) / count;
  }
  EXPECT_LT(depth_err, 0.006);
  EXPECT_LT(normal_err, 3.0);
}

// The vector loop over pairs (table_contact_batch.hpp) against table_contact one pair at a time, for the mixture
// table (shapes of different forms of Eq. 7.7, so the loop takes the general form, x^y for both) at distances from
// 30 % apart (the margin's branch) to 10 % overlap, 203 pairs (not a multiple of the vector width). The same
// formulas in a different order of fused multiply-adds: allowed 1e-12 of D in d_n and the point, 1e-12 in n.
TEST(FourierTableMixture, VectorLoopEqualsOneContactAtATime) {
  const se::Shape one = se::make_shape(3.0, 1.0, 1.0 / se::circumscribed_radius(se::make_shape(3.0, 1.0)));
  const se::Shape two = se::make_shape(1.5, 3.0);
  const se::ShapePair pair{one, two};
  const se::FourierTableGrids grids =
      se::evaluate_fourier_table(se::make_fourier_table(pair, se::build_overlap_database(pair, 120), 0.02));
  const se::FourierTableView tv = grids.view();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int count = 203;
  int apart = 0;
  std::vector<double> in[10], out[5];
  std::vector<se::ContactGeometry> scalar;
  for (auto& a : in) a.resize(count);
  for (auto& a : out) a.resize(count);
  for (int k = 0; k < count; ++k) {
    const double theta = 2 * M_PI * U(rng), phi = 2 * M_PI * U(rng), ai = 2 * M_PI * U(rng);
    const double ratio = 1.3 - 0.4 * U(rng);  // L / h_max of the table
    const double L = ratio * se::table_overlap_parameters(tv, theta, phi).h_max;
    apart += ratio > 1.0 + se::kTableApartMargin;  // the margin's branch
    const se::OrientedBody bi = se::oriented(se::Body{one, {U(rng), U(rng)}, ai});
    const se::OrientedBody bj = se::oriented(se::Body{two, bi.position + L * se::unit_from_angle(theta + ai), ai + phi});
    scalar.push_back(se::table_contact(tv, bi, bj));
    const double body[10] = {bi.position.x, bi.position.y, bi.angle, bi.c, bi.s,
                             bj.position.x, bj.position.y, bj.angle, bj.c, bj.s};
    for (int c = 0; c < 10; ++c) in[c][k] = body[c];
  }
  se::table_contacts(tv, one, two, count,
                     {in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(), in[5].data(),
                      in[6].data(), in[7].data(), in[8].data(), in[9].data()},
                     {out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data()});
  for (int k = 0; k < count; ++k) {
    EXPECT_NEAR(out[0][k], scalar[k].depth, 2e-12) << k;  // D = 2
    EXPECT_NEAR(out[1][k], scalar[k].normal.x, 1e-12) << k;
    EXPECT_NEAR(out[2][k], scalar[k].normal.y, 1e-12) << k;
    EXPECT_NEAR(out[3][k], scalar[k].point.x, 2e-12) << k;
    EXPECT_NEAR(out[4][k], scalar[k].point.y, 2e-12) << k;
  }
  EXPECT_GT(apart, 10);
}
