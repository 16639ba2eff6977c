#pragma once
// The percolation observer of chapter 3: follows the percolating particles from their release on top of
// the bed until a sink takes them below it. Per particle: the time it entered the bed (its centre crossed
// the bed top measured at release) and left it (crossed `bed_bottom`), both interpolated linearly between
// samples; horizontal positions unwrapped across periodic boundaries for the radial dispersion (Eq. 3.7),
// taken at Δt = er_delta_t after release (particles that left before: their last position).
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/analyses/percolation.hpp"
#include "core/scene/scene_spec.hpp"
#include "core/simulation.hpp"

namespace sievelab {

class PercolationTracker {
 public:
  PercolationTracker(const SceneSpec& scene);

  bool released() const { return released_; }
  // The percolating particles were just inserted (their tags): measure the bed top, start following them.
  void on_release(const HostSnapshot& h, const std::vector<int>& tags, double t);
  // A sample of the whole system at time t (before sinks are applied).
  void on_sample(const HostSnapshot& h, double t);
  // Particles a sink took out at time t.
  void on_removed(const std::vector<RemovedParticle>& removed, double t);

  int passed() const { return static_cast<int>(records_.size()); }
  // The results for summary.json: vp (Eq. 3.6), er_cm2_per_s (Eq. 3.7) with its fit quality,
  // fraction_passed, n_jammed, the residence-time distribution.
  nlohmann::json results(double t_end) const;
  const std::vector<PassRecord>& records() const { return records_; }

  // The passes (tag, t_enter, t_exit, z_enter, z_exit, v_p,i) and the points of the Er fit, as CSV text.
  std::string passes_csv() const;
  std::string dispersion_csv() const;

  nlohmann::json state() const;            // checkpoints
  void restore(const nlohmann::json& j);

 private:
  struct Follow {
    double t_prev = 0, z_prev = 0;
    double t_enter = -1, t_exit = -1;
    bool gone = false;
  };

  int bed_class_ = 0, perc_class_ = 0;
  double bed_diameter_ = 0, bed_bottom_ = 0, er_delta_t_ = 0;
  PeriodicUnwrapper unwrap_;  // horizontal positions across periodic boundaries, by tag
  bool released_ = false, er_done_ = false;
  double t_release_ = 0, bed_top_ = 0;
  std::array<double, 2> centre_{0, 0};
  int n0_ = 0;
  std::map<int, Follow> follow_;
  std::vector<PassRecord> records_;
  std::vector<double> er_radii_;
};

}  // namespace sievelab
