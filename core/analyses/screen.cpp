#include "core/analyses/screen.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_same_size(std::size_t a, std::size_t b, const char* who) {
  if (a != b)
    throw InputError(std::string(who) + ": per-class vectors of different lengths (" + std::to_string(a) + " and " +
                     std::to_string(b) + ")");
}

double ratio(double a, double b) { return b != 0.0 ? a / b : kNaN; }

}  // namespace

std::vector<double> partition_curve(const std::vector<double>& overflow, const std::vector<double>& underflow) {
  require_same_size(overflow.size(), underflow.size(), "partition_curve");
  std::vector<double> out(overflow.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!(overflow[i] >= 0) || !(underflow[i] >= 0))
      throw InputError("partition_curve: flows must be >= 0 (class " + std::to_string(i) + ")");
    out[i] = ratio(overflow[i], overflow[i] + underflow[i]);
  }
  return out;
}

std::optional<double> cut_size(const std::vector<double>& d, const std::vector<double>& p, double level) {
  require_same_size(d.size(), p.size(), "cut_size");
  for (std::size_t i = 1; i < d.size(); ++i)
    if (!(d[i] > d[i - 1])) throw InputError("cut_size: diameters must increase (class " + std::to_string(i) + ")");
  int prev = -1;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (std::isnan(p[i])) continue;
    if (prev < 0) {
      if (p[i] > level) return std::nullopt;  // the curve starts above the level
      if (p[i] == level) return d[i];
    } else if (p[i] >= level) {
      const double p0 = p[prev], p1 = p[i];
      return p1 == p0 ? d[prev] : d[prev] + (level - p0) / (p1 - p0) * (d[i] - d[prev]);
    }
    prev = static_cast<int>(i);
  }
  return std::nullopt;
}

CutSizes cut_sizes(const std::vector<double>& d, const std::vector<double>& p) {
  CutSizes c;
  c.d25 = cut_size(d, p, 0.25);
  c.d50 = cut_size(d, p, 0.50);
  c.d75 = cut_size(d, p, 0.75);
  if (c.d25 && c.d75) c.ep = 0.5 * (*c.d75 - *c.d25);  // Eq. 2.6
  return c;
}

Efficiencies screen_efficiencies(const std::vector<double>& d, const std::vector<double>& feed,
                                 const std::vector<double>& over, const std::vector<double>& under, double cut) {
  require_same_size(d.size(), feed.size(), "screen_efficiencies");
  require_same_size(d.size(), over.size(), "screen_efficiencies");
  require_same_size(d.size(), under.size(), "screen_efficiencies");
  if (!(cut > 0)) throw InputError("screen_efficiencies: cut size must be > 0");
  double f = 0, o = 0, u = 0, fu = 0, ou = 0, uu = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    f += feed[i], o += over[i], u += under[i];
    if (d[i] < cut) fu += feed[i], ou += over[i], uu += under[i];
  }
  Efficiencies e;
  e.cut = cut;
  e.feed_undersize = ratio(fu, f);
  e.overflow_undersize = ratio(ou, o);
  e.underflow_undersize = ratio(uu, u);
  const double Mf = e.feed_undersize, Mo = e.overflow_undersize, Mu = e.underflow_undersize;
  e.eta_o = ratio(o * (1 - Mo), f * (1 - Mf));  // Eq. 2.1
  e.eta_u = ratio(u * Mu, f * Mf);              // Eq. 2.2
  e.overall = e.eta_o * e.eta_u;                // Eq. 2.3
  const double pe = 100 * Mf, pv = 100 * Mo;    // % undersize in the feed and in the overflow
  e.undersize_removal_percent = ratio(100 * (pe - pv), pe * (100 - pv)) * 100;  // Eq. 2.4
  const double cf = 1 - Mf, cc = 1 - Mo;  // fractions above the cut in the feed and the overflow
  e.overall_eq25 = ratio(cc - cf, cc * (1 - cf));  // Eq. 2.5
  return e;
}

Trend linear_trend(const std::vector<double>& t, const std::vector<double>& y) {
  require_same_size(t.size(), y.size(), "linear_trend");
  Trend r;
  r.n = static_cast<int>(t.size());
  if (r.n < 2) {
    r.intercept = r.n ? y[0] : 0;
    return r;
  }
  double mt = 0, my = 0;
  for (int i = 0; i < r.n; ++i) mt += t[i], my += y[i];
  mt /= r.n, my /= r.n;
  double stt = 0, sty = 0;
  for (int i = 0; i < r.n; ++i) stt += (t[i] - mt) * (t[i] - mt), sty += (t[i] - mt) * (y[i] - my);
  if (!(stt > 0)) throw InputError("linear_trend: all times are equal");
  r.slope = sty / stt;
  r.intercept = my - r.slope * mt;
  if (r.n > 2) {
    double sse = 0;
    for (int i = 0; i < r.n; ++i) {
      const double e = y[i] - (r.intercept + r.slope * t[i]);
      sse += e * e;
    }
    r.slope_se = std::sqrt(sse / (r.n - 2) / stt);
  }
  return r;
}

ScreenJudgement judge_screen(const std::vector<long>& fed, const std::vector<long>& out, const std::vector<double>& t,
                             const std::vector<double>& holdup, double window, double tolerance, double choke_fraction) {
  require_same_size(fed.size(), out.size(), "judge_screen");
  if (!(window > 0)) throw InputError("judge_screen: window must be > 0");
  ScreenJudgement j;
  j.holdup = linear_trend(t, holdup);
  long fed_total = 0;
  bool all_balanced = true;
  for (std::size_t i = 0; i < fed.size(); ++i) {
    ClassBalance b{fed[i], out[i], false};
    const double diff = std::abs(static_cast<double>(fed[i] - out[i]));
    b.balanced = diff <= tolerance * fed[i] + 3.0 * std::sqrt(static_cast<double>(fed[i] + out[i]));
    all_balanced = all_balanced && b.balanced;
    fed_total += fed[i];
    j.classes.push_back(b);
  }
  const double feed_rate = fed_total / window;
  std::ostringstream why;
  const bool growing = j.holdup.n > 2 && j.holdup.slope > 3.0 * j.holdup.slope_se &&
                       j.holdup.slope > choke_fraction * feed_rate;
  if (growing) {
    j.state = "choked";
    why << "hold-up grows by " << j.holdup.slope << " +- " << j.holdup.slope_se << " particles/s, more than "
        << choke_fraction << " of the feed rate " << feed_rate << "/s";
  } else if (all_balanced && fed_total > 0) {
    j.state = "steady";
    why << "every class balances (fed = underflow + overflow within " << tolerance
        << " of the feed plus 3 Poisson sigma) and the hold-up does not grow significantly";
  } else {
    j.state = "undetermined";
    if (fed_total == 0)
      why << "nothing was fed in the window";
    else
      why << "some class does not balance and the hold-up does not grow significantly (slope " << j.holdup.slope
          << " +- " << j.holdup.slope_se << "/s): run longer";
  }
  j.reason = why.str();
  return j;
}

}  // namespace sievelab
