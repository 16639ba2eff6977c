#include "core/run/feeder.hpp"

#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "core/run/scene_build.hpp"

namespace sievelab {

Feeder::Feeder(const SceneSpec& scene, int index) : scene_(&scene), index_(index) {
  const FeedSpec& f = scene.feeds.at(index);
  for (const FeedRate& r : f.rates) {
    const int id = scene.class_index(r.class_name);
    if (id < 0) throw InputError(f.where.str() + ": unknown class '" + r.class_name + "'");
    class_ids_.push_back(id);
  }
  fed_.assign(f.rates.size(), 0);
  next_time_ = f.start;
}

std::vector<ParticleSpec> Feeder::due(double t, const HostSnapshot& present) {
  const FeedSpec& f = scene_->feeds[index_];
  const double eps = 1e-9 * f.interval;
  if (t + eps < next_time_ || t > f.stop + eps) return {};
  next_time_ += f.interval * std::max(1.0, std::floor((t - next_time_) / f.interval + 1e-9) + 1.0);
  const double elapsed = std::min(t, f.stop) - f.start;
  std::mt19937_64 rng(derived_seed(scene_->seed ^ (0xFEEDull << 32) ^ static_cast<std::uint64_t>(index_),
                                   static_cast<std::uint64_t>(events_++)));
  std::vector<double> radii;
  std::vector<int> cls;
  for (std::size_t k = 0; k < fed_.size(); ++k) {
    const long total = static_cast<long>(std::floor(f.rates[k].rate * elapsed + 1e-9));
    const int n = static_cast<int>(std::max(0L, total - fed_[k]));
    const std::vector<double> r = draw_radii(scene_->classes[class_ids_[k]], n, rng);
    radii.insert(radii.end(), r.begin(), r.end());
    cls.insert(cls.end(), n, class_ids_[k]);
    fed_[k] += n;
  }
  if (radii.empty()) return {};
  // only the particles that can touch the region matter for the overlap check
  const RegionSpec& g = f.region;
  double reach = 0;
  for (const ClassSpec& c : scene_->classes) reach = std::max(reach, c.diameter_max);
  const bool box = g.shape == "box";
  const double lo[3] = {box ? g.x_lo : g.cx - g.radius, box ? g.y_lo : g.cy - g.radius, g.z_lo};
  const double hi[3] = {box ? g.x_hi : g.cx + g.radius, box ? g.y_hi : g.cy + g.radius, g.z_hi};
  std::vector<Sphere> near;
  for (std::size_t i = 0; i < present.size(); ++i) {
    bool inside = true;
    for (int a = 0; a < 3; ++a)
      inside = inside && (scene_->periodic[a] || (present.x[i][a] > lo[a] - reach && present.x[i][a] < hi[a] + reach));
    if (inside) near.push_back({present.x[i], present.radius[i]});
  }
  const DomainBounds domain{scene_->lo, scene_->hi, scene_->periodic};
  std::vector<std::array<double, 3>> xs;
  try {
    xs = generate_positions(g, radii, near, domain, rng());
  } catch (const InputError& e) {
    throw InputError(f.where.str() + ": cannot place " + std::to_string(radii.size()) + " particles at t = " +
                     std::to_string(t) + " s (make the region larger or the interval shorter): " + e.what());
  }
  std::vector<ParticleSpec> out(radii.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].x = xs[i];
    out[i].v = f.velocity;
    out[i].radius = radii[i];
    out[i].class_id = cls[i];
    out[i].material = scene_->material_index(scene_->classes[cls[i]].material);
  }
  return out;
}

void Feeder::check() const {
  const FeedSpec& f = scene_->feeds[index_];
  std::mt19937_64 rng(1);
  std::vector<double> radii;
  for (std::size_t k = 0; k < fed_.size(); ++k) {
    const std::vector<double> r =
        draw_radii(scene_->classes[class_ids_[k]], static_cast<int>(std::ceil(f.rates[k].rate * f.interval)), rng);
    radii.insert(radii.end(), r.begin(), r.end());
  }
  const DomainBounds domain{scene_->lo, scene_->hi, scene_->periodic};
  try {
    generate_positions(f.region, radii, {}, domain, rng());
  } catch (const InputError& e) {
    throw InputError(f.where.str() + ": one feed event (" + std::to_string(radii.size()) + " particles every " +
                     std::to_string(f.interval) + " s) does not fit the region: " + e.what());
  }
}

long Feeder::fed(int class_id) const {
  long n = 0;
  for (std::size_t k = 0; k < fed_.size(); ++k)
    if (class_ids_[k] == class_id) n += fed_[k];
  return n;
}

nlohmann::json Feeder::state() const { return {{"fed", fed_}, {"events", events_}, {"next_time", next_time_}}; }

void Feeder::restore(const nlohmann::json& j) {
  fed_ = j.at("fed").get<std::vector<long>>();
  events_ = j.at("events");
  next_time_ = j.at("next_time");
}

}  // namespace sievelab
