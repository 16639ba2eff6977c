#pragma once
// Where the time of a run goes, phase by phase (`sievelab run --profile`). Off by default: when on, every
// phase boundary fences the device, so that a kernel's time is charged to its phase and not to the next
// host call that waits for it; that costs a little speed, which is why it is an option.
#include <Kokkos_Core.hpp>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

namespace sievelab {

class StepProfile {
 public:
  enum Phase { KickDrift, RebuildGrid, RebuildSort, RebuildPermute, RebuildList, RebuildHistory, PairForces, WallForces,
               Kick, Host, Count };

  bool on() const { return on_; }
  void enable() {
    on_ = true;
    last_ = Clock::now();
  }
  // Charges the time since the previous mark to `p` (no-op when off).
  void mark(Phase p) {
    if (!on_) return;
    Kokkos::fence();
    const auto now = Clock::now();
    seconds_[p] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  double seconds(Phase p) const { return seconds_[p]; }
  double total() const {
    double t = 0;
    for (double s : seconds_) t += s;
    return t;
  }
  static const char* name(Phase p) {
    static const char* names[Count] = {"kick_drift",      "rebuild_cell_grid", "rebuild_sort",  "rebuild_permute",
                                       "rebuild_list",    "rebuild_history",   "pair_forces",   "wall_forces",
                                       "kick",            "host_driver"};
    return names[p];
  }
  nlohmann::json to_json() const {
    nlohmann::json j = nlohmann::json::object();
    for (int p = 0; p < Count; ++p) j[name(static_cast<Phase>(p))] = seconds_[p];
    return j;
  }
  // A table for the end of a run: phase, seconds, share of the total.
  std::string table() const {
    std::string out = "phase               seconds    share\n";
    const double t = total();
    for (int p = 0; p < Count; ++p) {
      char line[96];
      std::snprintf(line, sizeof line, "%-18s %9.3f  %6.1f %%\n", name(static_cast<Phase>(p)), seconds_[p],
                    t > 0 ? 100.0 * seconds_[p] / t : 0.0);
      out += line;
    }
    return out;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool on_ = false;
  std::array<double, Count> seconds_{};
  Clock::time_point last_{};
};

}  // namespace sievelab
