#include "core/run/screen_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/analyses/screen.hpp"
#include "core/errors.hpp"
#include "core/format_number.hpp"

namespace sievelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

nlohmann::json optional_mm(const std::optional<double>& v) {
  return v ? nlohmann::json(*v * 1e3) : nlohmann::json(nullptr);
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

ScreenTracker::ScreenTracker(const SceneSpec& scene, const BuiltScene& built) : scene_(&scene) {
  walls_ = built.system.walls;
  nclasses_ = static_cast<int>(scene.classes.size());
  for (const ClassSpec& c : scene.classes) {
    const double d = 0.5 * (c.diameter_min + c.diameter_max);
    class_volume_.push_back(kPi / 6.0 * d * d * d);
  }
  for (const std::string& l : scene.screen.layers) {
    std::vector<std::pair<int, int>> order;  // (order, deck index)
    for (std::size_t k = 0; k < scene.decks.size(); ++k)
      if (scene.decks[k].layer == l) order.push_back({scene.decks[k].order, static_cast<int>(k)});
    std::sort(order.begin(), order.end());
    std::vector<DeckRef> decks;
    int seg = 0;
    for (const auto& [o, k] : order) {
      DeckRef d;
      d.wall = built.deck_walls.at(k);
      d.first_seg = seg;
      d.segments = scene.decks[k].segments;
      seg += d.segments;
      decks.push_back(d);
    }
    decks.back().last = true;
    layers_.push_back(decks);
    segments_.push_back(seg);
    max_segments_ = std::max(max_segments_, seg);
  }
  const std::size_t L = layers_.size();
  counters_.assign(4 * L * max_segments_ * nclasses_ + (2 * L + 2) * nclasses_, 0);
}

std::size_t ScreenTracker::index(int what, int l, int j, int c) const {
  const std::size_t L = layers_.size();
  return ((static_cast<std::size_t>(what) * L + l) * max_segments_ + j) * nclasses_ + c;
}

std::size_t ScreenTracker::product_index(int product, int c) const {
  return 4 * layers_.size() * max_segments_ * nclasses_ + static_cast<std::size_t>(product) * nclasses_ + c;
}

void ScreenTracker::deck_local(const DeckRef& d, const std::array<double, 3>& x, double t, double& a, double& s,
                               double& h) const {
  const Wall& w = walls_[d.wall];
  const Vec3 o = w.p + w.offset(t);
  w.deck.to_local(x[0] - o.x, x[1] - o.y, x[2] - o.z, a, s, h);
}

ScreenTracker::Place ScreenTracker::locate(const std::array<double, 3>& x, double t, double& h_out) const {
  for (std::size_t l = 0; l < layers_.size(); ++l)
    for (const DeckRef& d : layers_[l]) {
      const Wall& w = walls_[d.wall];
      double a, s, h;
      deck_local(d, x, t, a, s, h);
      if (s < 0 || s > w.deck.length || !(h > -w.deck.thickness)) continue;
      const int k = std::min(d.segments - 1, static_cast<int>(s / (w.deck.length / d.segments)));
      h_out = h;
      return {kOn, static_cast<int>(l), d.first_seg + k};
    }
  return {-1, -1, -1};  // on no deck
}

void ScreenTracker::cross(int l, int from, int to, int c) {
  for (int b = from; b < to; ++b) ++O(l, b, c), ++I(l, b + 1, c);  // downstream over boundary b | b+1
  for (int b = to; b < from; ++b) --O(l, b, c), --I(l, b + 1, c);  // back upstream
}

// Moves a track to `to` (where it is now, kOn, or −1: on no deck), counting what it crossed.
void ScreenTracker::move(Track& tr, const Place& to, const std::array<double, 3>& x, double t) {
  Place& at = tr.place;
  const int c = tr.cls;
  if (to.kind == kOn) {
    if (at.kind == kOn && at.layer == to.layer) {
      cross(to.layer, at.seg, to.seg, c);
    } else {
      if (at.kind == kOn) ++P(at.layer, at.seg, c), tr.last_exit[at.layer] = t;  // straight through to a lower layer
      if (at.layer == to.layer && at.kind != kOn && at.kind != kFeed) {
        // back onto the layer it had left: undo the leaving, then cross to where it is
        if (at.kind == kBelow) --P(at.layer, at.seg, c);
        if (at.kind == kOff || at.kind == kGap) --O(at.layer, at.seg, c);
        if (at.kind == kBack) enter(at.layer, at.seg, c, 1);
        cross(to.layer, at.seg, to.seg, c);
      } else {
        enter(to.layer, to.seg, c, 1);
      }
      if (tr.first_on[to.layer] < 0) tr.first_on[to.layer] = t;
    }
    at = to;
    return;
  }
  if (at.kind != kOn) return;  // still wherever it was
  // it left the layer `at.layer`: past an end of its deck, or through it
  const int l = at.layer;
  tr.last_exit[l] = t;
  for (const DeckRef& d : layers_[l]) {
    if (at.seg < d.first_seg || at.seg >= d.first_seg + d.segments) continue;
    const Wall& w = walls_[d.wall];
    double a, s, h;
    deck_local(d, x, t, a, s, h);
    if (s > w.deck.length) {  // over the discharge end of the deck
      const int last = d.first_seg + d.segments - 1;
      cross(l, at.seg, last, c);
      ++O(l, last, c);
      at = {d.last ? kOff : kGap, l, last};
    } else if (s < 0) {  // back over the feed end
      cross(l, at.seg, d.first_seg, c);
      enter(l, d.first_seg, c, -1);
      at = {kBack, l, d.first_seg};
    } else {  // through the apertures
      ++P(l, at.seg, c);
      at = {kBelow, l, at.seg};
    }
    return;
  }
}

void ScreenTracker::on_fed(const std::vector<int>& tags, const std::vector<int>& class_ids) {
  for (std::size_t i = 0; i < tags.size(); ++i) {
    Track tr;
    tr.cls = class_ids[i];
    tr.first_on.assign(layers_.size(), -1.0);
    tr.last_exit.assign(layers_.size(), -1.0);
    tracks_[tags[i]] = tr;
    ++counters_[product_index(2 * static_cast<int>(layers_.size()) + 1, tr.cls)];
  }
  if (!samples_.empty()) samples_.back().counters = counters_;  // the sample's feed count includes these
}

void ScreenTracker::on_sample(const HostSnapshot& snap, double t) {
  const std::size_t L = layers_.size();
  Sample row;
  row.t = t;
  row.holdup.assign(L * max_segments_ * nclasses_, 0);
  row.volume.assign(L * max_segments_, 0.0);
  row.volume_h.assign(L * max_segments_, 0.0);
  for (std::size_t i = 0; i < snap.size(); ++i) {
    auto it = tracks_.find(snap.tag[i]);
    if (it == tracks_.end()) continue;  // not fed (placed by an insertion): not part of the screen's flows
    double h = 0;
    const Place p = locate(snap.x[i], t, h);
    move(it->second, p, snap.x[i], t);
    if (p.kind != kOn) continue;
    ++row.holdup[(p.layer * max_segments_ + p.seg) * nclasses_ + it->second.cls];
    const double r = snap.radius[i], v = 4.0 / 3.0 * kPi * r * r * r;
    row.volume[p.layer * max_segments_ + p.seg] += v;
    row.volume_h[p.layer * max_segments_ + p.seg] += v * h;
  }
  row.counters = counters_;
  samples_.push_back(std::move(row));
}

void ScreenTracker::on_removed(const std::vector<RemovedParticle>& removed, double t) {
  const int L = static_cast<int>(layers_.size());
  for (const RemovedParticle& r : removed) {
    auto it = tracks_.find(r.tag);
    if (it == tracks_.end()) continue;
    const Track& tr = it->second;
    int product = 2 * L;  // lost
    if (tr.place.kind == kOff) product = 2 * tr.place.layer;
    if (tr.place.kind == kBelow) product = 2 * tr.place.layer + 1;
    if (tr.place.kind == kOn) {  // a sink inside the screen: count it as passing, and say so
      ++P(tr.place.layer, tr.place.seg, tr.cls);
      ++removed_on_deck_;
    }
    ++counters_[product_index(product, tr.cls)];
    for (int l = 0; l < L; ++l)
      if (tr.first_on[l] >= 0 && tr.last_exit[l] >= tr.first_on[l])
        residence_.push_back({tr.cls, l, t, tr.last_exit[l] - tr.first_on[l]});
    tracks_.erase(it);
  }
  if (!samples_.empty()) samples_.back().counters = counters_;  // the sample's products include this removal
}

long ScreenTracker::holdup() const {
  long n = 0;
  for (const auto& [tag, tr] : tracks_) n += tr.place.kind == kOn;
  return n;
}

nlohmann::json ScreenTracker::results(double t_end) const {
  nlohmann::json j;
  if (samples_.size() < 2) {
    j["state"] = "undetermined";
    j["state_reason"] = "fewer than two samples";
    return j;
  }
  const ScreenSpec& sc = scene_->screen;
  const double window = sc.window > 0 ? sc.window : t_end / 3.0;
  std::size_t first = 0;
  while (first + 1 < samples_.size() && samples_[first].t < t_end - window - 1e-12) ++first;
  const Sample& a = samples_[first];
  const Sample& b = samples_.back();
  const double span = b.t - a.t;
  const int L = static_cast<int>(layers_.size());
  auto delta = [&](std::size_t k) { return static_cast<double>(b.counters[k] - a.counters[k]); };
  auto rate = [&](std::size_t k) { return span > 0 ? delta(k) / span : 0.0; };

  std::vector<double> d_mm, d_m;
  nlohmann::json names = nlohmann::json::array();
  for (const ClassSpec& c : scene_->classes) {
    d_m.push_back(0.5 * (c.diameter_min + c.diameter_max));
    d_mm.push_back(d_m.back() * 1e3);
    names.push_back(c.name);
  }
  j["classes"] = names;
  j["classes_mm"] = d_mm;
  j["window_s"] = {a.t, b.t};
  std::vector<double> feed(nclasses_), over(nclasses_), under(nclasses_);
  std::vector<long> fed_n(nclasses_), out_n(nclasses_);
  for (int c = 0; c < nclasses_; ++c) {
    feed[c] = rate(product_index(2 * L + 1, c));
    over[c] = rate(product_index(0, c));  // the whole screen's overflow: the top layer's
    // through the top layer: its underflow, and both products of every lower layer
    for (int l = 0; l < L; ++l) under[c] += (l > 0 ? rate(product_index(2 * l, c)) : 0.0) + rate(product_index(2 * l + 1, c));
    fed_n[c] = static_cast<long>(delta(product_index(2 * L + 1, c)));
    long out = 0;
    for (int l = 0; l < L; ++l) out += static_cast<long>(delta(product_index(2 * l, c)) + delta(product_index(2 * l + 1, c)));
    out_n[c] = out;
  }
  j["feed_per_s"] = feed;
  j["overflow_per_s"] = over;
  j["underflow_per_s"] = under;  // everything that passed the top layer (with a second layer: its two products)

  // per layer, per segment
  auto segment_json = [&](int l) {
    nlohmann::json segs = nlohmann::json::array();
    for (int s = 0; s < segments_[l]; ++s) {
      std::vector<double> Iv(nclasses_), Ov(nclasses_), Pv(nclasses_), Fv(nclasses_), H(nclasses_);
      double vol = 0, vh = 0;
      for (std::size_t k = first; k < samples_.size(); ++k) {
        vol += samples_[k].volume[l * max_segments_ + s];
        vh += samples_[k].volume_h[l * max_segments_ + s];
      }
      for (int c = 0; c < nclasses_; ++c) {
        Iv[c] = rate(index(0, l, s, c));
        Ov[c] = rate(index(1, l, s, c));
        Pv[c] = rate(index(2, l, s, c));
        Fv[c] = rate(index(3, l, s, c));
        double hsum = 0;
        for (std::size_t k = first; k < samples_.size(); ++k) hsum += samples_[k].holdup[(l * max_segments_ + s) * nclasses_ + c];
        H[c] = hsum / (samples_.size() - first);
      }
      // the deck this segment belongs to: its area per segment
      double area = 0;
      for (const DeckRef& d : layers_[l])
        if (s >= d.first_seg && s < d.first_seg + d.segments)
          area = (scene_->hi[0] - scene_->lo[0]) * walls_[d.wall].deck.length / d.segments;
      const double nsamp = static_cast<double>(samples_.size() - first);
      nlohmann::json e;
      e["I"] = Iv;
      e["O"] = Ov;
      e["P"] = Pv;
      e["F"] = Fv;
      e["holdup"] = H;
      e["solid_depth_mm"] = area > 0 ? vol / nsamp / area * 1e3 : 0.0;  // particle volume per deck area
      e["bed_depth_mm"] = vol > 0 ? 2.0 * vh / vol * 1e3 : 0.0;          // twice the mean centre height
      segs.push_back(e);
    }
    return segs;
  };
  if (L == 1) {
    j["segments"] = segment_json(0);
  } else {
    for (int l = 0; l < L; ++l) {
      nlohmann::json layer;
      layer["segments"] = segment_json(l);
      std::vector<double> o(nclasses_), u(nclasses_);
      for (int c = 0; c < nclasses_; ++c) o[c] = rate(product_index(2 * l, c)), u[c] = rate(product_index(2 * l + 1, c));
      layer["overflow_per_s"] = o;
      layer["underflow_per_s"] = u;
      j["layers"][scene_->screen.layers[l]] = layer;
    }
    j["layer_order"] = scene_->screen.layers;
  }

  // partition of the whole screen, cuts, efficiencies (by mass: particles × mean volume; one density)
  const std::vector<double> part = partition_curve(over, under);
  nlohmann::json pj = nlohmann::json::array();
  for (double p : part) pj.push_back(finite_or_null(p));
  j["partition"] = pj;
  const CutSizes cuts = cut_sizes(d_m, part);
  j["d25_mm"] = optional_mm(cuts.d25);
  j["d50_mm"] = optional_mm(cuts.d50);
  j["d75_mm"] = optional_mm(cuts.d75);
  j["ep_mm"] = optional_mm(cuts.ep);
  double cut = sc.cut_size;
  if (!(cut > 0)) {
    cut = 1e300;
    for (const DeckRef& d : layers_[0]) cut = std::min({cut, walls_[d.wall].deck.aperture_a, walls_[d.wall].deck.aperture_s});
  }
  std::vector<double> fm(nclasses_), om(nclasses_), um(nclasses_);
  for (int c = 0; c < nclasses_; ++c) {
    const double m = class_volume_[c] * scene_->materials[scene_->material_index(scene_->classes[c].material)].density;
    fm[c] = feed[c] * m, om[c] = over[c] * m, um[c] = under[c] * m;
  }
  const Efficiencies e = screen_efficiencies(d_m, fm, om, um, cut);
  j["efficiency"] = {{"cut_size_mm", cut * 1e3},
                     {"feed_undersize_fraction", finite_or_null(e.feed_undersize)},
                     {"eta_o_eq2_1", finite_or_null(e.eta_o)},
                     {"eta_u_eq2_2", finite_or_null(e.eta_u)},
                     {"overall_eq2_3", finite_or_null(e.overall)},
                     {"undersize_removal_percent_eq2_4", finite_or_null(e.undersize_removal_percent)},
                     {"overall_eq2_5", finite_or_null(e.overall_eq25)}};

  // residence time per class and layer over the window
  nlohmann::json res;
  for (int l = 0; l < L; ++l) {
    std::vector<double> sum(nclasses_, 0.0);
    std::vector<int> n(nclasses_, 0);
    for (const Residence& r : residence_)
      if (r.layer == l && r.t >= a.t) sum[r.cls] += r.time, ++n[r.cls];
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < nclasses_; ++c) m.push_back(n[c] ? nlohmann::json(sum[c] / n[c]) : nlohmann::json(nullptr));
    res[scene_->screen.layers[l]] = m;
  }
  j["residence_time_s"] = res;

  // judgement: feed against everything out, hold-up trend
  std::vector<double> t, hold;
  for (std::size_t k = first; k < samples_.size(); ++k) {
    t.push_back(samples_[k].t);
    long n = 0;
    for (long v : samples_[k].holdup) n += v;
    hold.push_back(static_cast<double>(n));
  }
  const ScreenJudgement judge = judge_screen(fed_n, out_n, t, hold, span > 0 ? span : window, sc.tolerance, sc.choke_fraction);
  j["state"] = judge.state;
  j["state_reason"] = judge.reason;
  j["holdup_trend_per_s"] = {judge.holdup.slope, judge.holdup.slope_se};
  j["holdup_window"] = {hold.front(), hold.back()};
  nlohmann::json bal = nlohmann::json::array();
  for (const ClassBalance& cb : judge.classes) bal.push_back({{"fed", cb.fed}, {"out", cb.out}, {"balanced", cb.balanced}});
  j["class_balance"] = bal;

  // the whole run's mass balance per class: fed = products + on the screen or in flight now
  nlohmann::json mb = nlohmann::json::array();
  std::vector<long> present(nclasses_, 0);
  for (const auto& [tag, tr] : tracks_) ++present[tr.cls];
  for (int c = 0; c < nclasses_; ++c) {
    nlohmann::json m;
    m["fed"] = b.counters[product_index(2 * L + 1, c)];
    for (int l = 0; l < L; ++l) {
      m[scene_->screen.layers[l] + "_overflow"] = b.counters[product_index(2 * l, c)];
      m[scene_->screen.layers[l] + "_underflow"] = b.counters[product_index(2 * l + 1, c)];
    }
    m["lost"] = b.counters[product_index(2 * L, c)];
    m["present"] = present[c];
    mb.push_back(m);
  }
  j["mass_balance"] = mb;
  j["removed_on_deck"] = removed_on_deck_;
  return j;
}

std::string ScreenTracker::flows_csv() const {
  std::ostringstream o;
  o << "# screen flows per sample: cumulative particle counts entering (I), leaving downstream (O) and passing "
       "(P) each segment, of I those from outside the layer (F: feed, or through the layer above), and its "
       "hold-up; I - O - P = holdup and I = O(previous segment) + F exactly\n"
       "t_s,layer,segment,class,I,O,P,F,holdup\n";
  for (const Sample& s : samples_)
    for (std::size_t l = 0; l < layers_.size(); ++l)
      for (int j = 0; j < segments_[l]; ++j)
        for (int c = 0; c < nclasses_; ++c)
          o << format_number(s.t) << ',' << scene_->screen.layers[l] << ',' << j + 1 << ',' << scene_->classes[c].name << ','
            << s.counters[index(0, l, j, c)] << ',' << s.counters[index(1, l, j, c)] << ',' << s.counters[index(2, l, j, c)]
            << ',' << s.counters[index(3, l, j, c)] << ',' << s.holdup[(l * max_segments_ + j) * nclasses_ + c] << '\n';
  return o.str();
}

std::string ScreenTracker::holdup_csv() const {
  std::ostringstream o;
  o << "# particles on the decks per sample and class, and cumulative fed and products\nt_s,class,on_decks,fed";
  for (const std::string& l : scene_->screen.layers) o << ',' << l << "_overflow," << l << "_underflow";
  o << ",lost\n";
  const int L = static_cast<int>(layers_.size());
  for (const Sample& s : samples_)
    for (int c = 0; c < nclasses_; ++c) {
      long on = 0;
      for (int l = 0; l < L; ++l)
        for (int j = 0; j < segments_[l]; ++j) on += s.holdup[(l * max_segments_ + j) * nclasses_ + c];
      o << format_number(s.t) << ',' << scene_->classes[c].name << ',' << on << ',' << s.counters[product_index(2 * L + 1, c)];
      for (int l = 0; l < L; ++l) o << ',' << s.counters[product_index(2 * l, c)] << ',' << s.counters[product_index(2 * l + 1, c)];
      o << ',' << s.counters[product_index(2 * L, c)] << '\n';
    }
  return o.str();
}

nlohmann::json ScreenTracker::state() const {
  nlohmann::json j;
  j["counters"] = counters_;
  j["removed_on_deck"] = removed_on_deck_;
  for (const auto& [tag, tr] : tracks_)
    j["tracks"].push_back({tag, tr.place.kind, tr.place.layer, tr.place.seg, tr.cls, tr.first_on, tr.last_exit});
  for (const Sample& s : samples_) j["samples"].push_back({s.t, s.counters, s.holdup, s.volume, s.volume_h});
  for (const Residence& r : residence_) j["residence"].push_back({r.cls, r.layer, r.t, r.time});
  return j;
}

void ScreenTracker::restore(const nlohmann::json& j) {
  counters_ = j.at("counters").get<std::vector<long>>();
  removed_on_deck_ = j.at("removed_on_deck");
  tracks_.clear();
  for (const auto& e : j.value("tracks", nlohmann::json::array())) {
    Track tr;
    tr.place = {e[1], e[2], e[3]};
    tr.cls = e[4];
    tr.first_on = e[5].get<std::vector<double>>();
    tr.last_exit = e[6].get<std::vector<double>>();
    tracks_[e[0].get<int>()] = tr;
  }
  samples_.clear();
  for (const auto& e : j.value("samples", nlohmann::json::array()))
    samples_.push_back({e[0], e[1].get<std::vector<long>>(), e[2].get<std::vector<long>>(), e[3].get<std::vector<double>>(),
                        e[4].get<std::vector<double>>()});
  residence_.clear();
  for (const auto& e : j.value("residence", nlohmann::json::array())) residence_.push_back({e[0], e[1], e[2], e[3]});
}

}  // namespace sievelab
