#pragma once
// A feeder ([feed.<name>], Table 4-5 feeds): from `start` to `stop`, every `interval`, the particles of
// each class that are due, floor(rate·(t − start)) in all, placed without overlap in the feed region
// (with the particles already near it), at the feed velocity. Deterministic for the scene's seed.
#include <nlohmann/json.hpp>
#include <vector>

#include "core/scene/scene_spec.hpp"
#include "core/simulation.hpp"

namespace sievelab {

class Feeder {
 public:
  Feeder(const SceneSpec& scene, int index);

  // The particles due at time t (none before the next feed time), placed among `present`.
  // Throws InputError naming the feed when they cannot be placed (the region is too small for the rate).
  std::vector<ParticleSpec> due(double t, const HostSnapshot& present);

  // Places one feed event's worth of every class (rounded up) in an empty domain, so that a region too
  // small for the rates is reported before the run starts (InputError naming the feed).
  void check() const;

  long fed(int class_id) const;  // particles of the class fed so far
  nlohmann::json state() const;
  void restore(const nlohmann::json& j);

 private:
  const SceneSpec* scene_;
  int index_;
  std::vector<int> class_ids_;  // per rate
  std::vector<long> fed_;       // per rate
  long events_ = 0;             // feed events so far (the random stream of each)
  double next_time_ = 0;
};

}  // namespace sievelab
