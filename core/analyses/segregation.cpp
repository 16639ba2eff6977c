#include "core/format_number.hpp"
#include "core/analyses/segregation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace sievelab {

namespace {

std::string num(double v) { return format_number(v, 10); }

void check_class(const std::vector<double>& z, const char* which, const char* who) {
  if (z.empty())
    throw InputError(std::string(who) + ": the " + which +
                     " class has no particles (expected at least one of each class)");
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!std::isfinite(z[i]))
      throw InputError(std::string(who) + ": " + which + " particle " + std::to_string(i) + ": z = " + num(z[i]) +
                       " must be finite");
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Fractions of the large particles in the top and bottom halves (by count, ties shared; see the header).
std::pair<double, double> halves(const std::vector<double>& z_large, const std::vector<double>& z_small) {
  std::vector<std::pair<double, bool>> all;  // (z, is_large)
  all.reserve(z_large.size() + z_small.size());
  for (double z : z_large) all.emplace_back(z, true);
  for (double z : z_small) all.emplace_back(z, false);
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t n = all.size();
  const std::size_t half = n / 2;
  const std::size_t bottom_end = half;    // ranks [0, half) are the bottom half
  const std::size_t top_begin = n - half;  // ranks [n − half, n) are the top half
  double top = 0, bottom = 0;
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;
    std::size_t large = 0;
    while (b < n && all[b].first == all[a].first) {
      if (all[b].second) ++large;
      ++b;
    }
    if (large > 0) {
      const double g = static_cast<double>(b - a);
      const std::size_t in_bottom = bottom_end > a ? std::min(b, bottom_end) - a : 0;
      const std::size_t in_top = b > top_begin ? b - std::max(a, top_begin) : 0;
      bottom += static_cast<double>(large) * static_cast<double>(in_bottom) / g;
      top += static_cast<double>(large) * static_cast<double>(in_top) / g;
    }
    a = b;
  }
  const double nl = static_cast<double>(z_large.size());
  return {top / nl, bottom / nl};
}

}  // namespace

Segregation segregation(const std::vector<double>& z_large, const std::vector<double>& z_small, double z0) {
  check_class(z_large, "large", "segregation");
  check_class(z_small, "small", "segregation");
  if (!std::isfinite(z0)) throw InputError("segregation: floor z0 = " + num(z0) + " must be finite");
  Segregation s;
  s.n_large = static_cast<int>(z_large.size());
  s.n_small = static_cast<int>(z_small.size());
  s.mean_height_large = mean(z_large) - z0;
  s.mean_height_small = mean(z_small) - z0;
  const double denom = 0.5 * (s.mean_height_large + s.mean_height_small);
  if (!(denom > 0))
    throw InputError("segregation: the mean heights above the floor z0 = " + num(z0) + " m are " +
                     num(s.mean_height_large) + " m (large) and " + num(s.mean_height_small) +
                     " m (small); their sum must be > 0 (is z0 the floor under the mixture?)");
  s.index = (s.mean_height_large - s.mean_height_small) / denom;
  const auto f = halves(z_large, z_small);
  s.large_top_fraction = f.first;
  s.large_bottom_fraction = f.second;
  s.top_bottom = f.first - f.second;
  return s;
}

double segregation_index(const std::vector<double>& z_large, const std::vector<double>& z_small, double z0) {
  return segregation(z_large, z_small, z0).index;
}

double segregation_top_bottom(const std::vector<double>& z_large, const std::vector<double>& z_small) {
  check_class(z_large, "large", "segregation_top_bottom");
  check_class(z_small, "small", "segregation_top_bottom");
  const auto f = halves(z_large, z_small);
  return f.first - f.second;
}

}  // namespace sievelab
