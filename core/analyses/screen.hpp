#pragma once
// Analyses of screen runs (chapters 2, 4 and 6): the partition curve and its cut sizes (d25, d50, d75)
// and probable error Ep (Eq. 2.6), the screening efficiencies of Eq. 2.1–2.5, and the judgement of a
// run as steady or choked from its flows and hold-up. Host code, SI units unless a name says otherwise.
// Bad input throws InputError (core/errors.hpp) naming the function and the value.
#include <optional>
#include <string>
#include <vector>

namespace sievelab {

// Fraction of each class reporting to the overflow: overflow / (overflow + underflow); a class with no
// particle out gets NaN.
std::vector<double> partition_curve(const std::vector<double>& overflow, const std::vector<double>& underflow);

// The size at which the partition curve (overflow fraction against diameter, diameters increasing)
// first reaches `level`, by linear interpolation between neighbouring classes (classes without a value,
// NaN, are skipped); empty when the curve never reaches it within the classes, or starts above it.
std::optional<double> cut_size(const std::vector<double>& diameters, const std::vector<double>& partition, double level);

struct CutSizes {
  std::optional<double> d25, d50, d75;
  std::optional<double> ep;  // Eq. 2.6: Ep = 0.5·(d75 − d25), when both exist
};
CutSizes cut_sizes(const std::vector<double>& diameters, const std::vector<double>& partition);

// Efficiencies from mass flow rates per class (kg/s) into the feed, overflow and underflow, with
// "undersize" the classes of diameter below `cut` (Eq. 2.1–2.5). Values are NaN where a denominator is 0.
struct Efficiencies {
  double cut = 0;            // m
  double feed_undersize = 0; // Mf: mass fraction of undersize in the feed
  double overflow_undersize = 0, underflow_undersize = 0;  // Mo, Mu
  double eta_o = 0;          // Eq. 2.1: o(1 − Mo)/(f(1 − Mf)), oversize recovered in the overflow
  double eta_u = 0;          // Eq. 2.2: u·Mu/(f·Mf), undersize recovered in the underflow
  double overall = 0;        // Eq. 2.3: eta_o·eta_u
  double undersize_removal_percent = 0;  // Eq. 2.4: 100(e − v)/(e(100 − v))·100, e, v % undersize in feed, overflow
  double overall_eq25 = 0;   // Eq. 2.5: (c − f)/(c(1 − f)), c, f fractions above the cut in overflow and feed
};
Efficiencies screen_efficiencies(const std::vector<double>& diameters, const std::vector<double>& feed_mass,
                                 const std::vector<double>& overflow_mass, const std::vector<double>& underflow_mass,
                                 double cut);

// Least-squares line y = a + b·t with the standard error of the slope (0 with fewer than 3 points).
struct Trend {
  double slope = 0, slope_se = 0, intercept = 0;
  int n = 0;
};
Trend linear_trend(const std::vector<double>& t, const std::vector<double>& y);

// Steady or choked, over a window of duration `window` (s):
//   choked        the hold-up (particles on the decks) grows: its trend over the window is significantly
//                 positive (slope > 3 standard errors) and larger than choke_fraction × the feed rate;
//   steady        not choked, and every class balances: |fed − out| <= tolerance·fed + 3·sqrt(fed + out)
//                 (counts in the window; the square root is the Poisson noise of the difference);
//   undetermined  neither.
struct ClassBalance {
  long fed = 0, out = 0;  // particles in the window: fed, and left through underflow or overflow
  bool balanced = false;
};
struct ScreenJudgement {
  std::string state;  // "steady" | "choked" | "undetermined"
  Trend holdup;       // particles on the decks against time over the window
  std::vector<ClassBalance> classes;
  std::string reason;  // one sentence: what decided it
};
ScreenJudgement judge_screen(const std::vector<long>& fed, const std::vector<long>& out, const std::vector<double>& t,
                             const std::vector<double>& holdup, double window, double tolerance, double choke_fraction);

}  // namespace sievelab
