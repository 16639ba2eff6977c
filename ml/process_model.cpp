#include "ml/process_model.hpp"

#include <algorithm>

#include "ml/error.hpp"

namespace sievelab::ml {

DeckResult run_deck(const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                    const std::vector<SegmentConditions>& segments, const PassingFunction& fp) {
  DeckResult r;
  r.feed = feed;
  r.underflow = Eigen::VectorXd::Zero(feed.size());
  Eigen::VectorXd input = feed;  // the first segment receives the feed
  for (const auto& cond : segments) {
    SegmentFlow s;
    s.input = input;
    Eigen::VectorXd p = fp(sizes, input, cond);  // Eq. 4.5
    if (p.size() != input.size()) throw MlError("passing function returned " + std::to_string(p.size()) + " classes, expected " + std::to_string(input.size()));
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      const double c = std::clamp(p(i), 0.0, std::max(0.0, input(i)));
      if (c != p(i)) ++r.clamped;
      p(i) = c;
    }
    s.passing = p;
    s.overflow = input - p;  // Eq. 4.6
    r.underflow += p;
    input = s.overflow;      // Eq. 4.7 / 4.8
    r.segments.push_back(std::move(s));
  }
  r.overflow = input;
  r.partition = partition_curve(feed, r.overflow);
  return r;
}

DoubleLayerResult run_double_layer(const Eigen::VectorXd& sizes, const Eigen::VectorXd& feed,
                                   const std::vector<SegmentConditions>& top, const std::vector<SegmentConditions>& bottom,
                                   const PassingFunction& fp1, const PassingFunction& fp2) {
  if (top.size() != bottom.size()) throw MlError("double-layer screen: top and bottom layers need the same number of segments");
  DoubleLayerResult r;
  r.top = run_deck(sizes, feed, top, fp1);  // Eq. 5.5-5.8
  DeckResult& b = r.bottom;
  b.feed = r.top.underflow;
  b.underflow = Eigen::VectorXd::Zero(feed.size());
  Eigen::VectorXd upstream = Eigen::VectorXd::Zero(feed.size());
  for (std::size_t j = 0; j < bottom.size(); ++j) {
    SegmentFlow s;
    s.input = upstream + r.top.segments[j].passing;  // Eq. 5.9
    Eigen::VectorXd p = fp2(sizes, s.input, bottom[j]);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      const double c = std::clamp(p(i), 0.0, std::max(0.0, s.input(i)));
      if (c != p(i)) ++b.clamped;
      p(i) = c;
    }
    s.passing = p;
    s.overflow = s.input - p;  // Eq. 5.10
    b.underflow += p;
    upstream = s.overflow;
    b.segments.push_back(std::move(s));
  }
  b.overflow = upstream;
  b.partition = partition_curve(b.feed, b.overflow);
  return r;
}

std::vector<std::string> passing_feature_names(int classes) {
  std::vector<std::string> n;
  for (int i = 1; i <= classes; ++i) n.push_back("d" + std::to_string(i));
  for (int i = 1; i <= classes; ++i) n.push_back("I" + std::to_string(i));
  n.insert(n.end(), {"A", "f", "theta"});
  return n;
}

Eigen::RowVectorXd passing_feature_row(const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c) {
  const auto K = sizes.size();
  Eigen::RowVectorXd row(2 * K + 3);
  row.head(K) = sizes.transpose();
  row.segment(K, K) = input.transpose();
  row(2 * K) = c.amplitude;
  row(2 * K + 1) = c.frequency;
  row(2 * K + 2) = c.inclination;
  return row;
}

Eigen::MatrixXd layout_row_for_model(const Model& model, const Eigen::VectorXd& sizes, const Eigen::VectorXd& input,
                                     const SegmentConditions& c) {
  const auto K = static_cast<int>(sizes.size());
  const auto layout = passing_feature_names(K);
  const Eigen::RowVectorXd full = passing_feature_row(sizes, input, c);
  const auto& feats = model.features();
  Eigen::MatrixXd x(1, static_cast<Eigen::Index>(feats.size()));
  for (std::size_t j = 0; j < feats.size(); ++j) {
    const auto it = std::find(layout.begin(), layout.end(), feats[j].name);
    if (it == layout.end())
      throw MlError("model feature '" + feats[j].name + "' is not one of d1..d" + std::to_string(K) + ", I1..I" +
                    std::to_string(K) + ", A, f, theta");
    x(0, static_cast<Eigen::Index>(j)) = full(it - layout.begin());
  }
  return x;
}

PassingFunction passing_from_model(std::shared_ptr<const Model> model, bool fraction_targets) {
  if (model->task() != Task::regression) throw MlError("the passing function needs a regression model");
  return [model, fraction_targets](const Eigen::VectorXd& sizes, const Eigen::VectorXd& input, const SegmentConditions& c) {
    const auto K = static_cast<int>(sizes.size());
    const Eigen::MatrixXd x = layout_row_for_model(*model, sizes, input, c);
    const Eigen::RowVectorXd out = model->predict(x).row(0);
    if (out.size() > K) throw MlError("passing-function model has more outputs than size classes");
    Eigen::VectorXd p = Eigen::VectorXd::Zero(K);
    for (Eigen::Index i = 0; i < out.size(); ++i)
      p(i) = fraction_targets ? std::clamp(out(i), 0.0, 1.0) * input(i) : out(i);
    return p;
  };
}
}  // namespace sievelab::ml
