#include "core/format_number.hpp"
#include "core/analyses/percolation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_set>

#include "core/errors.hpp"

namespace sievelab {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) { return format_number(v, 10); }

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

void check_record(const PassRecord& r, std::size_t index, const char* who) {
  const std::string at = std::string(who) + ": record " + std::to_string(index) + " (particle id " +
                         std::to_string(r.id) + "): ";
  if (!std::isfinite(r.t_enter) || !std::isfinite(r.t_exit) || !std::isfinite(r.z_enter) || !std::isfinite(r.z_exit))
    throw InputError(at + "times and heights must be finite (t_enter = " + num(r.t_enter) + ", t_exit = " +
                     num(r.t_exit) + ", z_enter = " + num(r.z_enter) + ", z_exit = " + num(r.z_exit) + ")");
  if (!(r.t_exit > r.t_enter))
    throw InputError(at + "t_exit = " + num(r.t_exit) + " s must be later than t_enter = " + num(r.t_enter) + " s");
  if (!(r.z_exit < r.z_enter))
    throw InputError(at + "z_exit = " + num(r.z_exit) + " m must be below z_enter = " + num(r.z_enter) +
                     " m (a pass goes down through the bed)");
}

// Mean and sample standard deviation (n − 1; 0 for n < 2).
void mean_std(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0;
  sd = 0;
  if (v.empty()) return;
  mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  if (v.size() < 2) return;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

PercolationVelocity percolation_velocity(const std::vector<PassRecord>& records, double bed_diameter, double g) {
  if (!finite_positive(bed_diameter))
    throw InputError("percolation_velocity: bed_diameter = " + num(bed_diameter) + " must be > 0 (m)");
  if (!finite_positive(g)) throw InputError("percolation_velocity: g = " + num(g) + " must be > 0 (m/s²)");
  PercolationVelocity out;
  if (records.empty()) return out;
  const double scale = std::sqrt(g * bed_diameter);
  std::vector<double> v;
  v.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const PassRecord& r = records[i];
    check_record(r, i, "percolation_velocity");
    v.push_back((r.z_enter - r.z_exit) / (r.t_exit - r.t_enter));
  }
  double mean = 0, sd = 0;
  mean_std(v, mean, sd);
  out.n = static_cast<int>(v.size());
  out.mean_velocity = mean;
  out.vp = mean / scale;
  out.vp_std = sd / scale;
  out.vp_sem = out.n >= 2 ? out.vp_std / std::sqrt(static_cast<double>(out.n)) : 0.0;
  return out;
}

ResidenceTimes residence_time_distribution(const std::vector<PassRecord>& records, int bins) {
  if (bins < 0)
    throw InputError("residence_time_distribution: bins = " + std::to_string(bins) + " must be >= 0 (0: automatic)");
  ResidenceTimes out;
  if (records.empty()) return out;
  std::vector<double> t;
  t.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    check_record(records[i], i, "residence_time_distribution");
    t.push_back(records[i].t_exit - records[i].t_enter);
  }
  std::sort(t.begin(), t.end());
  const std::size_t n = t.size();
  out.n = static_cast<int>(n);
  mean_std(t, out.mean, out.std);
  out.median = n % 2 == 1 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
  out.min = t.front();
  out.max = t.back();

  if (out.max == out.min) {
    out.edges = {out.min, out.max};
    out.counts = {out.n};
    return out;
  }
  int nb = bins;
  if (nb == 0) nb = static_cast<int>(std::ceil(std::log2(static_cast<double>(n)))) + 1;
  const double width = (out.max - out.min) / nb;
  out.edges.resize(static_cast<std::size_t>(nb) + 1);
  for (int k = 0; k <= nb; ++k) out.edges[static_cast<std::size_t>(k)] = out.min + k * width;
  out.edges.back() = out.max;
  out.counts.assign(static_cast<std::size_t>(nb), 0);
  for (double x : t) {
    int k = static_cast<int>((x - out.min) / width);
    k = std::min(std::max(k, 0), nb - 1);
    // Rounding in (x − min)/width may put a value at an edge into the neighbouring bin; the edges decide.
    while (k > 0 && x < out.edges[static_cast<std::size_t>(k)]) --k;
    while (k < nb - 1 && x >= out.edges[static_cast<std::size_t>(k) + 1]) ++k;
    ++out.counts[static_cast<std::size_t>(k)];
  }
  return out;
}

RadialDispersion fit_radial_dispersion(std::vector<double> radii, int n0, double delta_t) {
  if (!finite_positive(delta_t))
    throw InputError("fit_radial_dispersion: delta_t = " + num(delta_t) + " must be > 0 (s after release)");
  if (n0 < 2)
    throw InputError("fit_radial_dispersion: n0 = " + std::to_string(n0) +
                     " must be >= 2 (the total number of percolating particles)");
  if (radii.size() > static_cast<std::size_t>(n0))
    throw InputError("fit_radial_dispersion: " + std::to_string(radii.size()) + " radii given, but n0 = " +
                     std::to_string(n0) + " (there cannot be more particles present than released)");
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!std::isfinite(radii[i]) || radii[i] < 0)
      throw InputError("fit_radial_dispersion: radius " + std::to_string(i) + " = " + num(radii[i]) +
                       " must be >= 0 and finite (m)");
  std::sort(radii.begin(), radii.end());
  const int points = std::min(static_cast<int>(radii.size()), n0 - 1);
  if (points < 2)
    throw InputError("fit_radial_dispersion: " + std::to_string(points) + " fit point(s) (" +
                     std::to_string(radii.size()) + " radii, n0 = " + std::to_string(n0) + "); at least 2 needed");
  std::vector<double> x(static_cast<std::size_t>(points)), y(static_cast<std::size_t>(points));
  double sxy = 0, sxx = 0, sy = 0;
  for (int k = 1; k <= points; ++k) {
    const std::size_t i = static_cast<std::size_t>(k - 1);
    x[i] = std::log(static_cast<double>(n0) / static_cast<double>(n0 - k));
    y[i] = radii[i] * radii[i];
    sxy += x[i] * y[i];
    sxx += x[i] * x[i];
    sy += y[i];
  }
  RadialDispersion out;
  out.points = points;
  out.slope = sxy / sxx;
  out.er_m2_per_s = out.slope / (4.0 * delta_t);
  out.er_cm2_per_s = out.er_m2_per_s * 1e4;
  const double ymean = sy / points;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - out.slope * x[i];
    ss_res += e * e;
    ss_tot += (y[i] - ymean) * (y[i] - ymean);
  }
  out.r_squared = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 0.0;
  return out;
}

std::vector<double> horizontal_radii(const std::vector<std::array<double, 3>>& positions,
                                     std::array<double, 2> centre) {
  std::vector<double> r;
  r.reserve(positions.size());
  for (const auto& p : positions) r.push_back(std::hypot(p[0] - centre[0], p[1] - centre[1]));
  return r;
}

std::array<double, 2> horizontal_centroid(const std::vector<std::array<double, 3>>& positions) {
  if (positions.empty()) throw InputError("horizontal_centroid: no positions (the centre of an empty cloud)");
  double sx = 0, sy = 0;
  for (const auto& p : positions) {
    sx += p[0];
    sy += p[1];
  }
  const double n = static_cast<double>(positions.size());
  return {sx / n, sy / n};
}

double velocity_amplitude_vb(double amplitude, double frequency, double bed_diameter, double g) {
  if (!std::isfinite(amplitude) || amplitude < 0)
    throw InputError("velocity_amplitude_vb: amplitude = " + num(amplitude) + " must be >= 0 and finite (m)");
  if (!std::isfinite(frequency) || frequency < 0)
    throw InputError("velocity_amplitude_vb: frequency = " + num(frequency) + " must be >= 0 and finite (Hz)");
  if (!finite_positive(bed_diameter))
    throw InputError("velocity_amplitude_vb: bed_diameter = " + num(bed_diameter) + " must be > 0 (m)");
  if (!finite_positive(g)) throw InputError("velocity_amplitude_vb: g = " + num(g) + " must be > 0 (m/s²)");
  return 2.0 * kPi * (amplitude / bed_diameter) * frequency * std::sqrt(bed_diameter / g);
}

PeriodicUnwrapper::PeriodicUnwrapper(std::array<double, 3> lo, std::array<double, 3> hi, std::array<bool, 3> periodic)
    : length_{0, 0, 0}, periodic_(periodic) {
  for (int a = 0; a < 3; ++a) {
    length_[a] = hi[a] - lo[a];
    if (periodic_[a] && !(std::isfinite(lo[a]) && std::isfinite(hi[a]) && length_[a] > 0))
      throw InputError(std::string("PeriodicUnwrapper: periodic axis ") + "xyz"[a] + " needs finite hi > lo (got lo = " +
                       num(lo[a]) + ", hi = " + num(hi[a]) + ")");
  }
}

std::array<double, 3> PeriodicUnwrapper::update(int id, const std::array<double, 3>& wrapped) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(wrapped[a]))
      throw InputError("PeriodicUnwrapper::update: particle id " + std::to_string(id) + ": position " + "xyz"[a] +
                       " = " + num(wrapped[a]) + " must be finite");
  auto it = state_.find(id);
  if (it == state_.end()) {
    state_.emplace(id, State{wrapped, wrapped});
    return wrapped;
  }
  State& s = it->second;
  for (int a = 0; a < 3; ++a) {
    double d = wrapped[a] - s.last_wrapped[a];
    if (periodic_[a]) d -= length_[a] * std::round(d / length_[a]);
    s.unwrapped[a] += d;
  }
  s.last_wrapped = wrapped;
  return s.unwrapped;
}

std::vector<std::array<double, 3>> PeriodicUnwrapper::sample(const std::vector<int>& ids,
                                                             const std::vector<std::array<double, 3>>& wrapped) {
  if (ids.size() != wrapped.size())
    throw InputError("PeriodicUnwrapper::sample: " + std::to_string(ids.size()) + " ids but " +
                     std::to_string(wrapped.size()) + " positions (expected one position per id)");
  std::unordered_set<int> seen;
  seen.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.insert(ids[i]).second)
      throw InputError("PeriodicUnwrapper::sample: particle id " + std::to_string(ids[i]) +
                       " is listed twice (expected each id once per sample)");
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(wrapped[i][a]))
        throw InputError("PeriodicUnwrapper::sample: particle id " + std::to_string(ids[i]) + ": position " +
                         "xyz"[a] + " = " + num(wrapped[i][a]) + " must be finite");
  }
  // Validated before anything changes, so a rejected sample leaves the tracked state as it was.
  for (auto it = state_.begin(); it != state_.end();) {
    if (seen.count(it->first) == 0)
      it = state_.erase(it);
    else
      ++it;
  }
  std::vector<std::array<double, 3>> out;
  out.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) out.push_back(update(ids[i], wrapped[i]));
  return out;
}

std::array<double, 3> PeriodicUnwrapper::last_wrapped(int id) const {
  auto it = state_.find(id);
  if (it == state_.end())
    throw InputError("PeriodicUnwrapper::last_wrapped: particle id " + std::to_string(id) + " is not tracked");
  return it->second.last_wrapped;
}

std::array<double, 3> PeriodicUnwrapper::unwrapped(int id) const {
  auto it = state_.find(id);
  if (it == state_.end())
    throw InputError("PeriodicUnwrapper::unwrapped: particle id " + std::to_string(id) + " is not tracked");
  return it->second.unwrapped;
}

}  // namespace sievelab
