#pragma once
// The screen observer (chapters 4–6). At every sample it locates each particle relative to the decks and
// counts, per layer, segment and class, the particles that enter a segment (I), leave it downstream (O)
// and pass through its apertures (P), and of I those that came from outside the layer's deck (F: the
// feed, or what fell on it through the layer above). The counts are taken where the particles cross the
// segment boundaries, so that for every segment, exactly, at every sample,
//     I − O − P = change of its hold-up          (Eq. 4.6, with the hold-up term that vanishes at steady state)
//     I(j) = O(j − 1) + F(j)                     (Eq. 4.7; for a second layer, Eq. 5.9: F is the top layer's
//                                                 passing that lands on segment j)
// except that a particle falling from one deck to the next deck of the same layer (a varied-vibration
// screen) is in O of the first when it leaves and in I of the next when it lands.
//
// Where a particle is, at a sample: on the first layer (top to bottom) with a deck it lies over
// (0 <= s <= length) and above the bottom face (h > −thickness), in the segment of its s; otherwise it
// keeps the last place it left: through a layer (below it), past the discharge end of a layer, past the
// end of a deck inside a layer (falling to the next deck), off the feed end, or not yet on any deck.
// When a sink removes it, that place is its product: a layer's overflow (past its discharge end) or
// underflow (through it), or lost.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/run/scene_build.hpp"
#include "core/scene/scene_spec.hpp"
#include "core/simulation.hpp"

namespace sievelab {

class ScreenTracker {
 public:
  ScreenTracker(const SceneSpec& scene, const BuiltScene& built);

  void on_fed(const std::vector<int>& tags, const std::vector<int>& class_ids);
  void on_sample(const HostSnapshot& h, double t);  // before the sinks of this sample
  void on_removed(const std::vector<RemovedParticle>& removed, double t);

  // summary.json keys (see docs/scene-format.md): state, classes_mm, feed_per_s, segments (or layers),
  // partition, d25_mm ... ep_mm, efficiencies, residence times, bed depths, mass balance.
  nlohmann::json results(double t_end) const;
  long holdup() const;  // particles on the decks now

  std::string flows_csv() const;   // cumulative I, O, P and hold-up per sample, layer, segment, class
  std::string holdup_csv() const;  // particles on the decks per sample and class

  nlohmann::json state() const;
  void restore(const nlohmann::json& j);

 private:
  enum Kind : int { kFeed = 0, kOn = 1, kBelow = 2, kOff = 3, kGap = 4, kBack = 5 };
  struct Place {
    int kind = kFeed, layer = -1, seg = -1;  // seg: the segment (kOn) or the one it left (others)
  };
  struct Track {
    Place place;
    int cls = 0;
    std::vector<double> first_on, last_exit;  // per layer; −1 before
  };
  struct DeckRef {
    int wall = 0;       // index into walls_
    int first_seg = 0;  // first segment of the deck in its layer
    int segments = 0;
    bool last = false;  // the last deck of its layer
  };
  struct Sample {
    double t = 0;
    std::vector<long> counters;  // I, O, P, F [layer][seg][class], then products, fed [class]
    std::vector<long> holdup;    // [layer][seg][class]
    std::vector<double> volume, volume_h;  // [layer][seg]: Σ V and Σ V·h of the particles on it
  };

  Place locate(const std::array<double, 3>& x, double t, double& h) const;
  // x in the frame of deck d as it is (vibrated) at time t
  void deck_local(const DeckRef& d, const std::array<double, 3>& x, double t, double& a, double& s, double& h) const;
  void move(Track& tr, const Place& to, const std::array<double, 3>& x, double t);
  void cross(int layer, int from, int to, int cls);  // boundary counts from segment `from` to `to`
  void enter(int l, int j, int c, int n) { I(l, j, c) += n, F(l, j, c) += n; }  // from outside the layer
  long& I(int l, int j, int c) { return counters_[index(0, l, j, c)]; }
  long& F(int l, int j, int c) { return counters_[index(3, l, j, c)]; }
  long& O(int l, int j, int c) { return counters_[index(1, l, j, c)]; }
  long& P(int l, int j, int c) { return counters_[index(2, l, j, c)]; }
  std::size_t index(int what, int l, int j, int c) const;
  std::size_t product_index(int product, int c) const;  // products: 2 per layer (overflow, underflow), lost, fed

  const SceneSpec* scene_;
  std::vector<Wall> walls_;
  std::vector<std::vector<DeckRef>> layers_;  // per layer, decks in order
  std::vector<int> segments_;                 // per layer
  int nclasses_ = 0, max_segments_ = 0;
  std::vector<double> class_volume_;  // mean particle volume per class (m³), for bed depths
  std::vector<long> counters_;
  std::unordered_map<int, Track> tracks_;
  std::vector<Sample> samples_;
  long removed_on_deck_ = 0;
  struct Residence {
    int cls = 0, layer = 0;
    double t = 0, time = 0;  // when it left the screen, and how long it was on the layer
  };
  std::vector<Residence> residence_;
};

}  // namespace sievelab
