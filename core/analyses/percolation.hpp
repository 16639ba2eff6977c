#pragma once
// Analyses of spontaneous percolation through a packed bed (thesis chapter 3): the dimensionless
// percolation velocity (Eq. 3.6), the residence time distribution, the radial dispersion coefficient
// (Eq. 3.7), the dimensionless vibration velocity amplitude (chapter 3.4.1.1), and a periodic unwrapper
// for following particles through a box that is periodic along some axes. Host code, SI units.
// Bad input throws InputError (core/errors.hpp) naming the function, the value and what was expected.
#include <array>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace sievelab {

// The thesis's reference value of the radial dispersion coefficient for the spontaneous percolation case
// with size ratio d/D = 0.085 (chapter 3.4.2): Er = 1.79 cm²/s. For validating full runs, not unit tests.
constexpr double kThesisSpontaneousSizeRatio = 0.085;
constexpr double kThesisSpontaneousEr_cm2_per_s = 1.79;

constexpr double kStandardGravity = 9.81;  // m/s², the value the thesis uses

// One percolating particle's passage through the bed: it entered the bed (the bed top, at insertion) at
// t_enter, height z_enter, and left it (crossed the bed bottom) at t_exit, height z_exit.
struct PassRecord {
  int id = 0;
  double t_enter = 0, t_exit = 0;  // s
  double z_enter = 0, z_exit = 0;  // m
};

// Eq. 3.6: v_p,i = (z_enter − z_exit)/(t_exit − t_enter) per particle, Vp = ⟨v_p,i⟩/√(gD).
struct PercolationVelocity {
  double vp = 0;             // dimensionless percolation velocity ⟨v_p,i⟩/√(gD)
  double vp_std = 0;         // sample standard deviation (n − 1) of v_p,i/√(gD); 0 when n < 2
  double vp_sem = 0;         // standard error of vp: vp_std/√n; 0 when n < 2
  double mean_velocity = 0;  // ⟨v_p,i⟩, m/s
  int n = 0;                 // particles used
};

// No records (no particle passed the bed) is not an error: the result has n = 0 and every value 0, and
// the caller reports "no particle passed". Throws InputError for bed_diameter or g not > 0 and finite, or a
// record with non-finite values, t_exit <= t_enter, or z_exit >= z_enter (a pass goes down).
PercolationVelocity percolation_velocity(const std::vector<PassRecord>& records, double bed_diameter,
                                         double g = kStandardGravity);

// Residence times t_exit − t_enter of the passed particles, with a histogram.
struct ResidenceTimes {
  int n = 0;  // particles
  double mean = 0, median = 0;
  double std = 0;  // sample standard deviation (n − 1); 0 when n < 2
  double min = 0, max = 0;
  // Histogram over [min, max]: bins of equal width, each [edge_k, edge_k+1) except the last, which is
  // closed; edges.size() == counts.size() + 1. When all times are equal there is one bin of zero width
  // ([min, max] = [t, t]) holding them all. Empty when n = 0.
  std::vector<double> edges;
  std::vector<int> counts;
};

// bins > 0: that many bins; bins = 0: automatic, Sturges' rule ⌈log2 n⌉ + 1. No records: n = 0, all
// values 0, empty histogram. Throws InputError for bins < 0 or a bad record (as percolation_velocity).
ResidenceTimes residence_time_distribution(const std::vector<PassRecord>& records, int bins = 0);

// Eq. 3.7: r²/(4·Er·Δt) = ln(N0/(N0 − N)). Radii r_(1) ≤ … ≤ r_(n) sorted; points
// (x_k = ln(N0/(N0 − k)), y_k = r_(k)²), k = 1..min(n, N0 − 1); slope through the origin s = Σxy/Σx²;
// Er = s/(4Δt).
struct RadialDispersion {
  double er_m2_per_s = 0;
  double er_cm2_per_s = 0;
  double slope = 0;      // s, m²
  double r_squared = 0;  // 1 − SS_res/SS_tot, SS_tot about the mean of y; 0 when all y are equal
  int points = 0;        // points in the fit
};

// radii: horizontal distances (m) from the centre of the released cloud, at Δt = delta_t after release, of
// the percolating particles present (n ≤ n0; those that left are just not in the list). Throws InputError
// for delta_t not > 0 and finite, n0 < 2, more radii than n0, a radius negative or not finite, or fewer than
// 2 fit points.
RadialDispersion fit_radial_dispersion(std::vector<double> radii, int n0, double delta_t);

// Horizontal (x, y) distances of positions from a centre: the radii for fit_radial_dispersion. Use
// unwrapped positions (PeriodicUnwrapper) in a periodic box.
std::vector<double> horizontal_radii(const std::vector<std::array<double, 3>>& positions,
                                     std::array<double, 2> centre);

// The mean horizontal (x, y) position: the centre of a released cloud.
std::array<double, 2> horizontal_centroid(const std::vector<std::array<double, 3>>& positions);

// Chapter 3.4.1.1: Vb = 2π(A/D)·f·√(D/g) = 2πAf/√(gD), the vibration velocity amplitude over √(gD).
// Throws InputError for amplitude or frequency negative or not finite, bed_diameter or g not > 0.
double velocity_amplitude_vb(double amplitude, double frequency, double bed_diameter, double g = kStandardGravity);

// Unwraps positions in a box periodic along some axes: given each particle's successive wrapped positions,
// sampled often enough that it moves less than half the box length along a periodic axis between two
// samples, returns positions that are continuous in time (each sample adds the minimum-image displacement
// from the previous one). A particle's first sample is its unwrapped position. Non-periodic axes pass
// through unchanged.
class PeriodicUnwrapper {
 public:
  // Throws InputError when a periodic axis does not have hi > lo (finite).
  PeriodicUnwrapper(std::array<double, 3> lo, std::array<double, 3> hi, std::array<bool, 3> periodic);

  // One particle's next wrapped position; returns its unwrapped position. An id not seen before (or
  // forgotten) starts at its wrapped position. Throws InputError for a non-finite position.
  std::array<double, 3> update(int id, const std::array<double, 3>& wrapped);

  // A whole sample: updates every listed particle and forgets the tracked ones not listed (they left).
  // Returns the unwrapped positions in the order given. Throws InputError when ids and positions differ in
  // size or an id is listed twice.
  std::vector<std::array<double, 3>> sample(const std::vector<int>& ids,
                                            const std::vector<std::array<double, 3>>& wrapped);

  bool tracks(int id) const { return state_.count(id) != 0; }
  // The latest unwrapped position; throws InputError for an id not tracked.
  std::array<double, 3> unwrapped(int id) const;
  void forget(int id) { state_.erase(id); }
  // Checkpoints: the last wrapped position of a tracked id (throws InputError for one not tracked), and
  // putting a particle back with both positions as they were.
  std::array<double, 3> last_wrapped(int id) const;
  void restore(int id, const std::array<double, 3>& last_wrapped, const std::array<double, 3>& unwrapped) {
    state_[id] = State{last_wrapped, unwrapped};
  }
  void clear() { state_.clear(); }
  std::size_t size() const { return state_.size(); }

 private:
  struct State {
    std::array<double, 3> last_wrapped;
    std::array<double, 3> unwrapped;
  };
  std::array<double, 3> length_;
  std::array<bool, 3> periodic_;
  std::unordered_map<int, State> state_;
};

}  // namespace sievelab
