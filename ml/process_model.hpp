#pragma once
// Segment process models of a vibrating screen (chapters 4 and 5).
// Single deck (Eq. 4.5-4.8): segment j receives {I_i}^j, passes {P_i}^j = f_p({d_i, I_i}^j, A_j, f_j, theta_j)
// (Eq. 4.5), sends {O_i}^j = {I_i}^j - {P_i}^j (Eq. 4.6) on to segment j + 1 as its input (Eq. 4.7, 4.8).
// A, f, theta may differ per segment (banana and varied-vibration screens).
// Double layer (Eq. 5.5-5.10): the top layer L1 chains as above with f_p1 (Eq. 5.7, 5.8); bottom-layer
// segment j receives its upstream overflow plus what L1 passed in segment j (Eq. 5.9) and passes by f_p2
// (Eq. 5.10).
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "ml/model_file.hpp"
#include "ml/partition_curve.hpp"

namespace sievelab::ml {

struct SegmentConditions {
  double amplitude = 0.0;    // A (mm)
  double frequency = 0.0;    // f (Hz)
  double inclination = 0.0;  // theta (degrees)
};

// f_p: passing rates {P_i} of one segment from sizes {d_i}, input rates {I_i} and the segment conditions.
using PassingFunction =
    std::function<Eigen::VectorXd(const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions&)>;

struct SegmentFlow {
  Eigen::VectorXd input, passing, overflow;
};

struct DeckResult {
  std::vector<SegmentFlow> segments;
  Eigen::VectorXd feed, underflow, overflow;  // underflow = sum of passing over the segments
  Eigen::VectorXd partition;                   // overflow / feed per class
  int clamped = 0;                             // entries where f_p gave P < 0 or P > I and was clamped
};

// Eq. 4.5-4.8. Passing is clamped to [0, I] (and counted in `clamped`) to keep mass continuity physical.
DeckResult run_deck(const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                    const std::vector<SegmentConditions>& segments, const PassingFunction& fp);

struct DoubleLayerResult {
  DeckResult top, bottom;  // bottom.feed = total passed by the top layer
};
// Eq. 5.5-5.10; `top` and `bottom` give each layer's conditions segment by segment (same count).
DoubleLayerResult run_double_layer(const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                                   const std::vector<SegmentConditions>& top, const std::vector<SegmentConditions>& bottom,
                                   const PassingFunction& fp1, const PassingFunction& fp2);

// f_p from a trained regression model whose features are named d1..dK, I1..IK, A, f, theta (any order) and
// whose targets are per class in class order (first m classes; classes beyond m pass nothing).
// `fraction_targets` = the model predicts P_i / I_i, clipped to [0, 1] (so 0 <= P <= I by construction);
// otherwise it predicts P_i directly.
PassingFunction passing_from_model(std::shared_ptr<const Model> model, bool fraction_targets);

// Feature names of the layout above for K classes, in the order d1..dK, I1..IK, A, f, theta.
std::vector<std::string> passing_feature_names(int classes);
Eigen::RowVectorXd passing_feature_row(const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c);
// One row in `model`'s own feature order from that layout (throws on a feature outside it).
Eigen::MatrixXd layout_row_for_model(const Model& model, const Eigen::VectorXd& sizes, const Eigen::VectorXd& input,
                                     const SegmentConditions& c);
}  // namespace sievelab::ml
