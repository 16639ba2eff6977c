#pragma once
// Screen choking (chapter 6): the judgement delta({d_i, I_i}, A, f, theta) (Eq. 6.5) as a classifier, the
// total volumetric feed C = sum_i pi/6 n_i d_i^3 (Eq. 6.8), the feed threshold C_T found by scaling a feed's
// rates at fixed size distribution until delta flips (Figures 6-11, 6-13), and the multi-deck chain of
// Figure 6-15.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "ml/process_model.hpp"

namespace sievelab::ml {

// true = choking, from sizes, input rates and the conditions.
using ChokingJudgement =
    std::function<bool(const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c)>;

double volumetric_feed(const Eigen::VectorXd& sizes, const Eigen::VectorXd& rates);  // Eq. 6.8

struct FeedThreshold {
  double scale = 0.0;  // factor on the feed's rates at the threshold
  double c_t = 0.0;    // C_T (Eq. 6.8 units: size^3 / time)
  bool found = false;  // false when delta never flips within [scale_min, scale_max]
};

// Start from a non-choking scale, grow it geometrically until delta flips, then bisect (relative width `tol`).
FeedThreshold feed_threshold(const ChokingJudgement& delta, const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                             const SegmentConditions& c, double scale_min = 1e-3, double scale_max = 1e3, double tol = 1e-4);

// C_T over an (A, f) grid at fixed theta; rows = amplitudes, cols = frequencies; NaN where not found.
Eigen::MatrixXd feed_threshold_grid(const ChokingJudgement& delta, const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                                    const std::vector<double>& amplitudes, const std::vector<double>& frequencies, double inclination);

// Figure 6-15: judge deck 1 on the feed; if it does not choke, run its segments through the process model and
// judge deck 2 on deck 1's overflow.
struct MultiDeckJudgement {
  bool deck1_chokes = false;
  bool deck2_chokes = false;
  bool deck2_judged = false;
  Eigen::VectorXd deck2_input;
};
MultiDeckJudgement judge_two_decks(const ChokingJudgement& delta1, const ChokingJudgement& delta2, const Eigen::VectorXd& sizes,
                                   const Eigen::VectorXd& feed, const std::vector<SegmentConditions>& deck1_segments,
                                   const SegmentConditions& deck2_conditions, const PassingFunction& fp);

// delta from a trained classification model on the d1..dK, I1..IK, A, f, theta layout (label 1 = choking).
ChokingJudgement choking_from_model(std::shared_ptr<const Model> model);
}  // namespace sievelab::ml
