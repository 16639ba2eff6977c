#include "core/superellipse/pack_scene.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace sievelab::superellipse {

namespace {

[[noreturn]] void fail(const std::string& source, const toml::node& at, const std::string& msg) {
  throw std::invalid_argument(source + ":" + std::to_string(at.source().begin.line) + ": " + msg);
}

double number(const std::string& src, const std::string& key, const toml::node& n) {
  if (const auto* d = n.as_floating_point()) return d->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  fail(src, n, "'" + key + "' must be a number");
}

bool boolean(const std::string& src, const std::string& key, const toml::node& n) {
  if (const auto* b = n.as_boolean()) return b->get();
  fail(src, n, "'" + key + "' must be true or false");
}

std::string text(const std::string& src, const std::string& key, const toml::node& n) {
  if (const auto* s = n.as_string()) return s->get();
  fail(src, n, "'" + key + "' must be a string");
}

using Setter = std::function<void(const toml::node&)>;

// Applies every key of `table` through `setters`; a key without a setter is an error naming it.
void apply(const std::string& src, const std::string& prefix, const toml::table& table,
           const std::map<std::string, Setter>& setters) {
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    const auto it = setters.find(key);
    if (it == setters.end()) {
      std::string known;
      for (const auto& s : setters) known += (known.empty() ? "" : ", ") + s.first;
      fail(src, node, "unknown key '" + prefix + key + "' (known: " + known + ")");
    }
    it->second(node);
  }
}

}  // namespace

void validate_pack_spec(const PackSpec& s) {
  auto bad = [](const std::string& key, const std::string& what) {
    throw std::invalid_argument("pack scene: '" + key + "' " + what);
  };
  if (s.species.empty() || s.species.size() > 2) bad("shape", "must list one or two shapes");
  double total = 0.0;
  for (const PackSpecies& sp : s.species) {
    if (!(sp.eta > 1.0) || !std::isfinite(sp.eta)) bad("shape.eta", "must be > 1");
    if (!(sp.alpha >= 1.0) || !std::isfinite(sp.alpha)) bad("shape.alpha", "must be >= 1");
    if (!(sp.fraction > 0.0)) bad("shape.fraction", "must be > 0");
    total += sp.fraction;
  }
  if (std::fabs(total - 1.0) > 1e-9) bad("shape.fraction", "values must add up to 1");
  if (s.model != "table" && s.model != "exact") bad("pack.model", "must be \"table\" or \"exact\"");
  if (!(s.lambda > 0.0 && s.lambda < 1.0)) bad("pack.lambda", "must lie in (0, 1)");
  if (!(s.width >= 4.0)) bad("box.width", "must be at least 4 (units of D)");
  if (!(s.fill_height > 1.0)) bad("box.fill_height", "must be > 1 (units of D)");
  if (!(s.target_height > 0.0)) bad("box.target_height", "must be > 0 (units of D)");
  if (!(s.packing_estimate > 0.0 && s.packing_estimate < 1.0)) bad("box.packing_estimate", "must lie in (0, 1)");
  if (!(s.diameter > 0.0)) bad("particles.diameter", "must be > 0");
  if (!(s.density > 0.0)) bad("particles.density", "must be > 0");
  if (!(s.thickness > 0.0)) bad("particles.thickness", "must be > 0");
  if (!(s.youngs_modulus > 0.0)) bad("material.youngs_modulus", "must be > 0");
  if (!(s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5)) bad("material.poisson_ratio", "must lie in [0, 0.5)");
  if (!(s.gamma_n >= 0.0)) bad("material.gamma_n", "must be >= 0");
  if (!(s.gamma_t >= 0.0)) bad("material.gamma_t", "must be >= 0");
  if (!(s.mu >= 0.0)) bad("material.mu", "must be >= 0");
  if (!(s.mu_r >= 0.0)) bad("material.mu_r", "must be >= 0");
  if (!(s.dt > 0.0)) bad("run.dt", "must be > 0");
  if (!(s.gravity > 0.0)) bad("run.gravity", "must be > 0");
  if (!(s.max_time > 0.0)) bad("run.max_time", "must be > 0");
  if (!(s.min_time >= 0.0 && s.min_time <= s.max_time)) bad("run.min_time", "must lie in [0, max_time]");
  if (!(s.settle_speed > 0.0)) bad("run.settle_speed", "must be > 0");
  if (!(s.check_interval >= s.dt)) bad("run.check_interval", "must be >= dt");
  if (!(s.initial_gap >= 0.0)) bad("run.initial_gap", "must be >= 0");
  if (!(s.discard >= 0.0)) bad("analysis.discard", "must be >= 0");
  if (!(s.pixel > 0.0 && s.pixel <= 0.1)) bad("analysis.pixel", "must lie in (0, 0.1]");
}

PackSpec parse_pack_scene(const std::string& content, const std::string& src) {
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(content), std::string_view(src));
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(src + ":" + std::to_string(e.source().begin.line) +
                                ": TOML syntax error: " + std::string(e.description()));
  }
  PackSpec s;
  auto num = [&](double& out, const std::string& key) {
    return Setter([&out, key, &src](const toml::node& n) { out = number(src, key, n); });
  };
  auto str = [&](std::string& out, const std::string& key) {
    return Setter([&out, key, &src](const toml::node& n) { out = text(src, key, n); });
  };
  auto section = [&](const std::string& name, const std::map<std::string, Setter>& setters) {
    return Setter([&src, name, setters](const toml::node& n) {
      const toml::table* t = n.as_table();
      if (!t) fail(src, n, "'" + name + "' must be a table");
      apply(src, name + ".", *t, setters);
    });
  };
  std::map<std::string, Setter> top;
  top["pack"] = section("pack", {{"name", str(s.name, "pack.name")},
                                 {"model", str(s.model, "pack.model")},
                                 {"lambda", num(s.lambda, "pack.lambda")},
                                 {"table_beyond_validated_range", Setter([&](const toml::node& n) {
                                    s.table_beyond_validated_range =
                                        boolean(src, "pack.table_beyond_validated_range", n);
                                  })},
                                 {"table_cache", str(s.table_cache, "pack.table_cache")},
                                 {"seed", Setter([&](const toml::node& n) {
                                    const auto* i = n.as_integer();
                                    if (!i || i->get() < 0) fail(src, n, "'pack.seed' must be an integer >= 0");
                                    s.seed = static_cast<std::uint64_t>(i->get());
                                  })}});
  top["box"] = section("box", {{"width", num(s.width, "box.width")},
                               {"fill_height", num(s.fill_height, "box.fill_height")},
                               {"target_height", num(s.target_height, "box.target_height")},
                               {"packing_estimate", num(s.packing_estimate, "box.packing_estimate")}});
  top["particles"] = section("particles", {{"diameter", num(s.diameter, "particles.diameter")},
                                           {"density", num(s.density, "particles.density")},
                                           {"thickness", num(s.thickness, "particles.thickness")}});
  top["material"] = section("material", {{"youngs_modulus", num(s.youngs_modulus, "material.youngs_modulus")},
                                         {"poisson_ratio", num(s.poisson_ratio, "material.poisson_ratio")},
                                         {"gamma_n", num(s.gamma_n, "material.gamma_n")},
                                         {"gamma_t", num(s.gamma_t, "material.gamma_t")},
                                         {"mu", num(s.mu, "material.mu")},
                                         {"mu_r", num(s.mu_r, "material.mu_r")}});
  top["run"] = section("run", {{"dt", num(s.dt, "run.dt")},
                               {"gravity", num(s.gravity, "run.gravity")},
                               {"min_time", num(s.min_time, "run.min_time")},
                               {"max_time", num(s.max_time, "run.max_time")},
                               {"settle_speed", num(s.settle_speed, "run.settle_speed")},
                               {"check_interval", num(s.check_interval, "run.check_interval")},
                               {"initial_gap", num(s.initial_gap, "run.initial_gap")}});
  top["analysis"] = section("analysis", {{"discard", num(s.discard, "analysis.discard")},
                                         {"pixel", num(s.pixel, "analysis.pixel")}});
  top["shape"] = Setter([&](const toml::node& n) {
    const toml::array* arr = n.as_array();
    if (!arr || arr->empty()) fail(src, n, "'shape' must be an array of tables ([[shape]])");
    s.species.clear();
    for (const toml::node& e : *arr) {
      const toml::table* t = e.as_table();
      if (!t) fail(src, e, "'shape' entries must be tables");
      PackSpecies sp;
      apply(src, "shape.", *t,
            {{"eta", num(sp.eta, "shape.eta")},
             {"alpha", num(sp.alpha, "shape.alpha")},
             {"fraction", num(sp.fraction, "shape.fraction")}});
      s.species.push_back(sp);
    }
  });
  apply(src, "", doc, top);
  try {
    validate_pack_spec(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(src + ": " + e.what());
  }
  return s;
}

PackSpec load_pack_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_pack_scene(ss.str(), path);
}

}  // namespace sievelab::superellipse
