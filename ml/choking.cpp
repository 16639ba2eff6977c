#include "ml/choking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ml/error.hpp"

namespace sievelab::ml {

double volumetric_feed(const Eigen::VectorXd& sizes, const Eigen::VectorXd& rates) {
  return (M_PI / 6.0) * (rates.array() * sizes.array().cube()).sum();  // Eq. 6.8
}

FeedThreshold feed_threshold(const ChokingJudgement& delta, const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                             const SegmentConditions& c, double scale_min, double scale_max, double tol) {
  FeedThreshold r;
  double lo = scale_min;
  if (delta(sizes, lo * feed, c)) {  // chokes already at the smallest feed: the threshold lies below it
    r.scale = lo;
    r.c_t = volumetric_feed(sizes, lo * feed);
    return r;
  }
  double hi = lo;
  while (true) {
    hi = std::min(hi * 1.25, scale_max);
    if (delta(sizes, hi * feed, c)) break;
    if (hi >= scale_max) return r;
    lo = hi;
  }
  while ((hi - lo) > tol * hi) {
    const double mid = 0.5 * (lo + hi);
    (delta(sizes, mid * feed, c) ? hi : lo) = mid;
  }
  r.scale = 0.5 * (lo + hi);
  r.c_t = volumetric_feed(sizes, r.scale * feed);
  r.found = true;
  return r;
}

Eigen::MatrixXd feed_threshold_grid(const ChokingJudgement& delta, const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                                    const std::vector<double>& amplitudes, const std::vector<double>& frequencies, double inclination) {
  Eigen::MatrixXd g(static_cast<Eigen::Index>(amplitudes.size()), static_cast<Eigen::Index>(frequencies.size()));
  for (std::size_t i = 0; i < amplitudes.size(); ++i)
    for (std::size_t j = 0; j < frequencies.size(); ++j) {
      const auto t = feed_threshold(delta, sizes, feed, {amplitudes[i], frequencies[j], inclination});
      g(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = t.found ? t.c_t : std::numeric_limits<double>::quiet_NaN();
    }
  return g;
}

MultiDeckJudgement judge_two_decks(const ChokingJudgement& delta1, const ChokingJudgement& delta2, const Eigen::VectorXd& sizes,
                                   const Eigen::VectorXd& feed, const std::vector<SegmentConditions>& deck1_segments,
                                   const SegmentConditions& deck2_conditions, const PassingFunction& fp) {
  if (deck1_segments.empty()) throw MlError("multi-deck judgement: deck 1 needs at least one segment");
  MultiDeckJudgement r;
  r.deck1_chokes = delta1(sizes, feed, deck1_segments.front());
  if (r.deck1_chokes) return r;
  r.deck2_input = run_deck(sizes, feed, deck1_segments, fp).overflow;
  r.deck2_judged = true;
  r.deck2_chokes = delta2(sizes, r.deck2_input, deck2_conditions);
  return r;
}

ChokingJudgement choking_from_model(std::shared_ptr<const Model> model) {
  if (model->task() != Task::classification) throw MlError("the choking judgement needs a classification model");
  return [model](const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c) {
    const Eigen::MatrixXd x = layout_row_for_model(*model, sizes, input, c);
    return model->classify(x).front() == 1;
  };
}
}  // namespace sievelab::ml
