#include "core/run/percolation_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/format_number.hpp"

namespace sievelab {

PercolationTracker::PercolationTracker(const SceneSpec& scene) : unwrap_(scene.lo, scene.hi, scene.periodic) {
  const PercolationSpec& p = scene.percolation;
  bed_class_ = scene.class_index(p.bed_class);
  perc_class_ = scene.class_index(p.percolating_class);
  if (bed_class_ < 0 || perc_class_ < 0) throw InputError(p.where.str() + ": unknown bed or percolating class");
  const ClassSpec& bed = scene.classes[bed_class_];
  bed_diameter_ = 0.5 * (bed.diameter_min + bed.diameter_max);
  bed_bottom_ = p.bed_bottom;
  er_delta_t_ = p.er_delta_t;
}

void PercolationTracker::on_release(const HostSnapshot& h, const std::vector<int>& tags, double t) {
  released_ = true;
  t_release_ = t;
  n0_ = static_cast<int>(tags.size());
  bed_top_ = -1e300;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h.class_id[i] == bed_class_) bed_top_ = std::max(bed_top_, h.x[i][2] + h.radius[i]);
  if (bed_top_ == -1e300) throw InputError("percolation: the bed class has no particles when the percolating ones are released");
  std::map<int, std::size_t> row;
  for (std::size_t i = 0; i < h.size(); ++i) row[h.tag[i]] = i;
  std::vector<std::array<double, 3>> start;
  for (int tag : tags) {
    const auto& x = h.x[row.at(tag)];
    unwrap_.update(tag, x);
    Follow f;
    f.t_prev = t;
    f.z_prev = x[2];
    follow_[tag] = f;
    start.push_back(x);
  }
  centre_ = horizontal_centroid(start);
}

void PercolationTracker::on_sample(const HostSnapshot& h, double t) {
  if (!released_) return;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h.class_id[i] != perc_class_) continue;
    const auto it = follow_.find(h.tag[i]);
    if (it == follow_.end() || it->second.gone) continue;
    Follow& f = it->second;
    unwrap_.update(h.tag[i], h.x[i]);
    const double z = h.x[i][2];
    // crossing a level between the previous sample and this one, interpolated linearly in time
    auto crossing = [&](double level) { return f.t_prev + (t - f.t_prev) * (f.z_prev - level) / (f.z_prev - z); };
    if (f.t_enter < 0 && z < bed_top_) f.t_enter = f.z_prev >= bed_top_ ? crossing(bed_top_) : f.t_prev;
    if (f.t_exit < 0 && z < bed_bottom_) f.t_exit = f.z_prev >= bed_bottom_ ? crossing(bed_bottom_) : f.t_prev;
    f.t_prev = t;
    f.z_prev = z;
  }
  if (!er_done_ && t >= t_release_ + er_delta_t_ - 1e-12) {
    er_done_ = true;
    std::vector<std::array<double, 3>> xs;
    for (const auto& [tag, f] : follow_) xs.push_back(unwrap_.unwrapped(tag));  // the gone: where they left
    er_radii_ = horizontal_radii(xs, centre_);
  }
}

void PercolationTracker::on_removed(const std::vector<RemovedParticle>& removed, double t) {
  for (const auto& r : removed) {
    const auto it = follow_.find(r.tag);
    if (it == follow_.end() || it->second.gone) continue;
    Follow& f = it->second;
    f.gone = true;
    PassRecord rec;
    rec.id = r.tag;
    rec.t_enter = f.t_enter >= 0 ? f.t_enter : t_release_;
    rec.t_exit = f.t_exit >= 0 ? f.t_exit : t;
    rec.z_enter = bed_top_;
    rec.z_exit = bed_bottom_;
    if (rec.t_exit > rec.t_enter && rec.z_enter > rec.z_exit) records_.push_back(rec);
  }
}

nlohmann::json PercolationTracker::results(double t_end) const {
  nlohmann::json j;
  j["n0"] = n0_;
  j["released_at_s"] = t_release_;
  j["bed_top_m"] = bed_top_;
  j["bed_bottom_m"] = bed_bottom_;
  j["bed_diameter_m"] = bed_diameter_;
  const int passed = static_cast<int>(records_.size());
  j["n_passed"] = passed;
  j["fraction_passed"] = n0_ > 0 ? static_cast<double>(passed) / n0_ : 0.0;
  int jammed = 0;  // still in the bed at the end: entered it, never left
  for (const auto& [tag, f] : follow_)
    if (!f.gone && f.t_enter >= 0) ++jammed;
  j["n_jammed"] = jammed;
  j["n_on_top"] = n0_ - passed - jammed;
  const PercolationVelocity v = percolation_velocity(records_, bed_diameter_);
  j["vp"] = v.vp;  // Eq. 3.6
  j["vp_std"] = v.vp_std;
  j["vp_sem"] = v.vp_sem;
  j["mean_velocity_m_per_s"] = v.mean_velocity;
  const ResidenceTimes rt = residence_time_distribution(records_);
  j["residence_time_s"] = {{"mean", rt.mean}, {"median", rt.median}, {"std", rt.std}, {"min", rt.min},
                           {"max", rt.max},   {"edges", rt.edges},   {"counts", rt.counts}};
  j["er_delta_t_s"] = er_delta_t_;
  if (er_done_ && er_radii_.size() >= 3 && n0_ >= 3) {
    const RadialDispersion e = fit_radial_dispersion(er_radii_, n0_, er_delta_t_);
    j["er_cm2_per_s"] = e.er_cm2_per_s;  // Eq. 3.7
    j["er_fit_r_squared"] = e.r_squared;
    j["er_fit_points"] = e.points;
  } else {
    j["er_cm2_per_s"] = nullptr;
    j["er_note"] = "not measured: the run ended before release + er_delta_t (" + std::to_string(t_end) + " s)";
  }
  return j;
}

std::string PercolationTracker::passes_csv() const {
  std::string o = "# percolating particles that passed the bed; v_p,i = (z_enter - z_exit)/(t_exit - t_enter) (Eq. 3.6)\n"
                  "tag,t_enter_s,t_exit_s,z_enter_m,z_exit_m,v_p_m_per_s\n";
  for (const auto& r : records_)
    o += std::to_string(r.id) + ',' + format_number(r.t_enter) + ',' + format_number(r.t_exit) + ',' +
         format_number(r.z_enter) + ',' + format_number(r.z_exit) + ',' +
         format_number((r.z_enter - r.z_exit) / (r.t_exit - r.t_enter)) + '\n';
  return o;
}

std::string PercolationTracker::dispersion_csv() const {
  // Eq. 3.7: r² = 4·Er·Δt·ln(N0/(N0 − N)), N the fines within r at Δt after release (sorted radii)
  std::string o = "# radial dispersion at dt = " + format_number(er_delta_t_) + " s after release, N0 = " +
                  std::to_string(n0_) + " (Eq. 3.7)\nN,r_m,ln_N0_over_N0_minus_N,r2_m2\n";
  std::vector<double> r = er_radii_;
  std::sort(r.begin(), r.end());
  for (std::size_t k = 1; k <= r.size() && static_cast<int>(k) < n0_; ++k)
    o += std::to_string(k) + ',' + format_number(r[k - 1]) + ',' +
         format_number(std::log(static_cast<double>(n0_) / (n0_ - static_cast<double>(k)))) + ',' +
         format_number(r[k - 1] * r[k - 1]) + '\n';
  return o;
}

nlohmann::json PercolationTracker::state() const {
  nlohmann::json j;
  j["released"] = released_;
  j["er_done"] = er_done_;
  j["t_release"] = t_release_;
  j["bed_top"] = bed_top_;
  j["centre"] = centre_;
  j["n0"] = n0_;
  j["er_radii"] = er_radii_;
  nlohmann::json fs = nlohmann::json::array();
  for (const auto& [tag, f] : follow_)
    fs.push_back({tag, unwrap_.last_wrapped(tag), unwrap_.unwrapped(tag), f.t_prev, f.z_prev, f.t_enter, f.t_exit,
                  f.gone});
  j["follow"] = fs;
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : records_) rs.push_back({r.id, r.t_enter, r.t_exit, r.z_enter, r.z_exit});
  j["records"] = rs;
  return j;
}

void PercolationTracker::restore(const nlohmann::json& j) {
  released_ = j.at("released");
  er_done_ = j.at("er_done");
  t_release_ = j.at("t_release");
  bed_top_ = j.at("bed_top");
  centre_ = j.at("centre");
  n0_ = j.at("n0");
  er_radii_ = j.at("er_radii").get<std::vector<double>>();
  follow_.clear();
  unwrap_.clear();
  for (const auto& e : j.at("follow")) {
    unwrap_.restore(e[0].get<int>(), e[1].get<std::array<double, 3>>(), e[2].get<std::array<double, 3>>());
    Follow f;
    f.t_prev = e[3];
    f.z_prev = e[4];
    f.t_enter = e[5];
    f.t_exit = e[6];
    f.gone = e[7];
    follow_[e[0].get<int>()] = f;
  }
  records_.clear();
  for (const auto& e : j.at("records")) records_.push_back({e[0], e[1], e[2], e[3], e[4]});
}

}  // namespace sievelab
