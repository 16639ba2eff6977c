// Process models (Eq. 4.5-4.8, 5.5-5.10) on the synthetic screen of Eq. 2.13, exact and with a learned f_p.
#include <gtest/gtest.h>

#include <memory>

#include "ml/model_file.hpp"
#include "ml/process_model.hpp"
#include "ml/synthetic_screen.hpp"

using namespace sievelab::ml;

namespace {
Eigen::VectorXd sizes7() {
  Eigen::VectorXd d(7);
  d << 1.1, 1.3, 1.5, 1.8, 2.0, 2.3, 3.7;  // mm, within Table 4-3's classes; 3.7 mm > the 2.6 mm aperture
  return d;
}
Eigen::VectorXd feed7() {
  Eigen::VectorXd n(7);
  n << 900, 800, 700, 600, 500, 400, 150;  // 1/s
  return n;
}
// four segments with different conditions (a varied-vibration, banana-like screen)
std::vector<SegmentConditions> four_segments() { return {{2.0, 30, 22}, {2.5, 30, 17}, {3.0, 35, 13}, {2.0, 40, 9}}; }
}  // namespace

TEST(ProcessModel, ExactLawChainsToItsPartitionCurve) {
  const SyntheticScreen s;
  const auto r = run_deck(sizes7(), feed7(), four_segments(), s.passing_function());
  // Eq. 2.13 chained: the overflow fraction is the product of the per-segment retained fractions
  const Eigen::VectorXd exact = s.exact_partition(sizes7(), four_segments());
  EXPECT_LT((r.partition - exact).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.underflow + r.overflow - feed7()).cwiseAbs().maxCoeff(), 1e-9);  // mass continuity
  EXPECT_EQ(r.clamped, 0);
  EXPECT_DOUBLE_EQ(r.partition(6), 1.0);  // oversize never passes
  for (std::size_t j = 1; j < r.segments.size(); ++j)
    EXPECT_EQ(r.segments[j].input, r.segments[j - 1].overflow);  // Eq. 4.7
}

TEST(ProcessModel, DoubleLayerFollowsEq59) {
  SyntheticScreen top, bottom;
  bottom.aperture = 1.9;  // the bottom deck has smaller apertures (chapter 5)
  const auto segs = four_segments();
  const auto r = run_double_layer(sizes7(), feed7(), segs, segs, top.passing_function(), bottom.passing_function());
  // independent reference: what the top layer passes in segment j meets bottom segments j..4
  Eigen::VectorXd expected_bottom_overflow = Eigen::VectorXd::Zero(7);
  for (std::size_t j = 0; j < segs.size(); ++j) {
    Eigen::VectorXd carried = r.top.segments[j].passing;
    for (std::size_t k = j; k < segs.size(); ++k)
      for (Eigen::Index i = 0; i < 7; ++i) carried(i) *= bottom.retained_fraction(sizes7()(i), segs[k]);
    expected_bottom_overflow += carried;
  }
  EXPECT_LT((r.bottom.overflow - expected_bottom_overflow).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r.bottom.feed - r.top.underflow).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.bottom.underflow + r.bottom.overflow - r.top.underflow).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ProcessModel, LearnedPassingFunctionReproducesThePartitionCurve) {
  // f_p learned (squared-exponential GPR) from 250 rows of synthetic segment data, as the thesis learns it
  // from DEM segments, then chained over the four segments. Two target choices side by side:
  //  fraction: p_i = P_i / I_i from (A, f, theta): 0 <= P <= I by construction;
  //  rate:     P_i from (I_i..., A, f, theta).
  const SyntheticScreen s;
  const Eigen::VectorXd d = sizes7();
  const Table data = s.segment_table(d, 250, 17, 1.8, 3.2, 25, 45, 7, 24, 100, 1000);
  LearnerSettings settings;
  settings.gpr_restarts = 0;
  auto fraction = std::make_shared<Model>(Model::train(Task::regression, "gpr_squared_exponential", data, {"A", "f", "theta"},
                                                       {"p1", "p2", "p3", "p4", "p5", "p6"}, settings));
  const auto exact = run_deck(d, feed7(), four_segments(), s.passing_function());
  const auto learned = run_deck(d, feed7(), four_segments(), passing_from_model(fraction, true));
  const CutSizes ce = cut_sizes(d, exact.partition), cl = cut_sizes(d, learned.partition);
  // GPR reproduces each segment's passing fraction to ~1e-3 (smooth law, 250 points in 3-D); compounded
  // over four segments the partition moves by < 0.01, i.e. the cut sizes by < 1 % (Ep, a difference of
  // two cut sizes, by < 3 %)
  EXPECT_LT((learned.partition - exact.partition).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_NEAR(cl.d50, ce.d50, 0.01 * ce.d50);
  EXPECT_NEAR(cl.ep, ce.ep, 0.03 * ce.ep);
  EXPECT_EQ(learned.clamped, 0);
}
