// Percolation threshold (chapter 3.4.4) and choking threshold / multi-deck judgement (chapter 6) on
// synthetic laws with closed-form thresholds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "ml/choking.hpp"
#include "ml/grid_chart.hpp"
#include "ml/model_file.hpp"
#include "ml/percolation_threshold.hpp"
#include "ml/synthetic_screen.hpp"
#include "ml/table.hpp"

using namespace sievelab::ml;

namespace {
// Synthetic percolation velocity: Vp = 0.1 exp(-(d/D) / s(A, f)), s = 0.06688 (1 + 0.8 A f); its 0.01 level
// lies at d/D = s ln 10, i.e. 0.154 without vibration (the spontaneous threshold of chapter 3).
double synthetic_vp(double A, double f, double r) { return 0.1 * std::exp(-r / (0.06688 * (1.0 + 0.8 * A * f))); }
double synthetic_threshold(double A, double f) { return 0.06688 * (1.0 + 0.8 * A * f) * std::log(10.0); }

// Synthetic choking law: choking when C (Eq. 6.8) >= C_T = 20000 + 15000 A + 1000 f (mm^3/s)
double synthetic_ct(double A, double f) { return 20000.0 + 15000.0 * A + 1000.0 * f; }
Eigen::VectorXd sizes() {
  Eigen::VectorXd d(7);
  d << 1.1, 1.3, 1.5, 1.8, 2.0, 2.5, 3.7;
  return d;
}
Eigen::VectorXd feed() {
  Eigen::VectorXd n(7);
  n << 3000, 2500, 2000, 1500, 1000, 800, 150;
  return n;
}
ChokingJudgement exact_delta(double ct_offset = 0.0) {
  return [ct_offset](const Eigen::VectorXd& d, const Eigen::VectorXd& in, const SegmentConditions& c) {
    return volumetric_feed(d, in) >= synthetic_ct(c.amplitude, c.frequency) + ct_offset;
  };
}
}  // namespace

TEST(Percolation, ThresholdOfTheExactLaw) {
  for (double A : {0.02, 0.1, 0.15})
    for (double f : {1.0, 8.0, 15.0})
      // bisection to 2^-60 of a 0.005 bracket: exact to rounding
      EXPECT_NEAR(percolation_threshold(synthetic_vp, A, f), synthetic_threshold(A, f), 1e-12);
}

TEST(Percolation, GprSurrogateThresholdMatrixOfFigure317) {
  // 300 samples of the law over A in [0, 0.16] D, f in [0, 16] Hz, d/D in [0, 0.6], learned by exponential
  // GPR (the thesis' best Vp learner, Table 3-4), then the threshold over Figure 3-17's (A, f) matrix.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uA(0.0, 0.16), uf(0.0, 16.0), ur(0.0, 0.6);
  Table t;
  t.source = "synthetic Vp";
  t.names = {"A", "f", "ratio", "Vp"};
  t.units = {"D", "Hz", "", "D/s"};
  t.values.resize(300, 4);
  for (int i = 0; i < 300; ++i) {
    const double A = uA(rng), f = uf(rng), r = ur(rng);
    t.values.row(i) << A, f, r, synthetic_vp(A, f, r);
  }
  LearnerSettings s;
  s.gpr_restarts = 0;
  const auto model = std::make_shared<Model>(Model::train(Task::regression, "gpr_squared_exponential", t, {"A", "f", "ratio"}, {"Vp"}, s));
  const PercolationVelocity vp = [&](double A, double f, double r) {
    Eigen::MatrixXd x(1, 3);
    x << A, f, r;
    return model->predict(x)(0, 0);
  };
  ThresholdOptions o;
  o.ratio_max = 0.6;
  o.scan_points = 61;
  const auto As = figure_3_17_amplitudes(), fs = figure_3_17_frequencies();
  const Eigen::MatrixXd th = threshold_matrix(vp, As, fs, o);
  for (std::size_t i = 0; i < As.size(); ++i)
    for (std::size_t j = 0; j < fs.size(); ++j)
      // Vp near 0.01 has slope |dVp/dr| = 0.01 / s >= 0.05 per unit d/D (s <= 0.19 on this matrix); the
      // surrogate's error there (a few 1e-4 on a 0..0.1 range) moves the threshold by <= 0.01 in d/D
      EXPECT_NEAR(th(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), synthetic_threshold(As[i], fs[j]), 0.01)
          << "A = " << As[i] << ", f = " << fs[j];
  // the table written as CSV reads back to the same numbers
  const std::string csv = ::testing::TempDir() + "sievelab_threshold.csv";
  write_threshold_csv(csv, As, fs, th);
  const Table back = read_csv(csv);
  ASSERT_EQ(back.rows(), 81);
  EXPECT_DOUBLE_EQ(back.values(10, 2), th(1, 1));
  std::remove(csv.c_str());
}

TEST(Choking, VolumetricFeedEq68) {
  Eigen::VectorXd d(2), n(2);
  d << 1.0, 2.0;
  n << 6.0, 3.0;
  EXPECT_DOUBLE_EQ(volumetric_feed(d, n), M_PI / 6.0 * (6.0 + 24.0));
}

TEST(Choking, FeedThresholdOfTheExactJudgement) {
  for (double A : {1.5, 2.8})
    for (double f : {20.0, 31.0}) {
      const auto t = feed_threshold(exact_delta(), sizes(), feed(), {A, f, 11});
      ASSERT_TRUE(t.found);
      EXPECT_NEAR(t.c_t, synthetic_ct(A, f), 1e-4 * synthetic_ct(A, f));  // bisection to relative 1e-4
    }
}

TEST(Choking, LearnedJudgementFindsTheThreshold) {
  // 400 labelled cases: random A, f, a feed whose size distribution varies by +-20 % per class and whose
  // total C spans 0.4..1.8 C_T; delta learned by linear SVM on I1..I7, A, f (the law is linear in them).
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uA(1.0, 3.5), uf(10.0, 60.0), upsd(0.8, 1.2), uc(0.4, 1.8);
  Table t;
  t.source = "synthetic choking";
  for (int i = 1; i <= 7; ++i) t.names.push_back("I" + std::to_string(i));
  t.names.insert(t.names.end(), {"A", "f", "choke"});
  t.units.assign(t.names.size(), "");
  t.values.resize(400, 10);
  for (int r = 0; r < 400; ++r) {
    const double A = uA(rng), f = uf(rng);
    Eigen::VectorXd n = feed();
    for (Eigen::Index i = 0; i < 7; ++i) n(i) *= upsd(rng);
    n *= uc(rng) * synthetic_ct(A, f) / volumetric_feed(sizes(), n);
    t.values.row(r).head(7) = n.transpose();
    t.values(r, 7) = A, t.values(r, 8) = f;
    t.values(r, 9) = volumetric_feed(sizes(), n) >= synthetic_ct(A, f) ? 1.0 : 0.0;
  }
  std::vector<std::string> features;
  for (int i = 1; i <= 7; ++i) features.push_back("I" + std::to_string(i));
  features.insert(features.end(), {"A", "f"});
  const auto model = std::make_shared<Model>(Model::train(Task::classification, "svm_linear", t, features, {"choke"}));
  const ChokingJudgement delta = choking_from_model(model);
  const Eigen::MatrixXd grid = feed_threshold_grid(delta, sizes(), feed(), {1.5, 2.5, 3.0}, {20, 35, 50}, 11);
  const double As[] = {1.5, 2.5, 3.0}, fs[] = {20, 35, 50};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      // a linear SVM with C = 1 on 400 points places the boundary within a few % of the true plane
      EXPECT_NEAR(grid(i, j), synthetic_ct(As[i], fs[j]), 0.05 * synthetic_ct(As[i], fs[j])) << As[i] << " " << fs[j];
  // the C_T table of Figures 6-11 / 6-13 as CSV reads back to the same numbers
  GridAxes axes;
  axes.value_header = "C_T [mm^3/s]";
  const std::string csv = ::testing::TempDir() + "sievelab_ct.csv";
  write_grid_csv(csv, axes, {1.5, 2.5, 3.0}, {20, 35, 50}, grid);
  const Table back = read_csv(csv);
  EXPECT_EQ(back.units[2], "mm^3/s");
  EXPECT_DOUBLE_EQ(back.values(5, 2), grid(1, 2));  // row-major over (A, f)
  std::remove(csv.c_str());
}

TEST(Choking, MultiDeckChainOfFigure615) {
  const SyntheticScreen screen;
  const std::vector<SegmentConditions> deck1 = {{2.8, 31, 11}, {2.8, 31, 11}};
  const SegmentConditions deck2{2.8, 31, 6};
  const Eigen::VectorXd light = 0.5 * feed(), heavy = 4.0 * feed();
  // deck 1: C(light) = 0.5 x 27793 < C_T(2.8, 31) = 93000; the deck-2 input is deck 1's overflow (exact law)
  const Eigen::VectorXd overflow = screen.exact_partition(sizes(), deck1).cwiseProduct(light);
  const double c2 = volumetric_feed(sizes(), overflow);
  // deck-2 judgement with a threshold just below / above that overflow's C
  const auto low = judge_two_decks(exact_delta(), exact_delta(c2 - 1.0 - synthetic_ct(2.8, 31)), sizes(), light, deck1, deck2,
                                   screen.passing_function());
  ASSERT_FALSE(low.deck1_chokes);
  ASSERT_TRUE(low.deck2_judged);
  EXPECT_LT((low.deck2_input - overflow).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(low.deck2_chokes);
  const auto high = judge_two_decks(exact_delta(), exact_delta(c2 + 1.0 - synthetic_ct(2.8, 31)), sizes(), light, deck1, deck2,
                                    screen.passing_function());
  EXPECT_FALSE(high.deck2_chokes);
  const auto choked = judge_two_decks(exact_delta(), exact_delta(), sizes(), heavy, deck1, deck2, screen.passing_function());
  EXPECT_TRUE(choked.deck1_chokes);  // C(heavy) = 4 x 27793 > 93000: deck 1 chokes, deck 2 is not judged
  EXPECT_FALSE(choked.deck2_judged);
}
