#include "core/sweep/cases.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/scene/scene_file.hpp"
#include "core/sweep/hash.hpp"
#include "core/sweep/lhs.hpp"
#include "core/sweep/sweep_file.hpp"

namespace sievelab::sweep {
namespace {

using Point = std::vector<Value>;

std::vector<Point> times(const std::vector<Point>& points, const std::vector<Point>& levels) {
  std::vector<Point> out;
  out.reserve(points.size() * levels.size());
  for (const Point& p : points)
    for (const Point& l : levels) {
      Point q = p;
      q.insert(q.end(), l.begin(), l.end());
      out.push_back(std::move(q));
    }
  return out;
}

std::vector<Point> lhs_points(const LhsDesign& d) {
  const auto unit = latin_hypercube(d.samples, static_cast<int>(d.ranges.size()), d.seed);
  std::vector<Point> out;
  for (const auto& u : unit) {
    Point p;
    for (std::size_t k = 0; k < d.ranges.size(); ++k) {
      const LhsRange& r = d.ranges[k];
      const double v = scale_unit(u[k], r.lo, r.hi, r.log);
      p.push_back(Value{r.key, toml_float(v), v, r.where});
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::string case_id(int index, int width, const Point& params) {
  std::vector<std::string> lines;
  for (const Value& v : params) lines.push_back(v.key + "=" + v.literal);
  std::sort(lines.begin(), lines.end());
  std::string canonical;
  for (const std::string& l : lines) canonical += l + "\n";
  std::string n = std::to_string(index);
  if (static_cast<int>(n.size()) < width) n.insert(0, static_cast<std::size_t>(width) - n.size(), '0');
  return n + "-" + hex_hash(canonical, 8);
}

// The value at a dotted key of a resolved scene (JSON), or null.
const nlohmann::json* at_key(const nlohmann::json& scene, const std::string& key) {
  const nlohmann::json* j = &scene;
  std::istringstream in(key);
  for (std::string part; std::getline(in, part, '.');) {
    if (!j->is_object()) return nullptr;
    const auto it = j->find(part);
    if (it == j->end()) return nullptr;
    j = &*it;
  }
  return j;
}

std::vector<std::string> components(const std::string& key) {
  std::vector<std::string> out;
  std::istringstream in(key);
  for (std::string part; std::getline(in, part, '.');) out.push_back(part);
  return out;
}

// The sweep value an error of the scene reader ("--set: key: ...") is about: the one with that key, or
// else the one sharing the most leading components with it, two at least (an override that created a new
// table, such as a misspelt wall name, is reported at another key of that table).
const Value* value_for(const std::string& key, const std::vector<const Value*>& values) {
  const std::vector<std::string> k = components(key);
  const Value* best = nullptr;
  std::size_t best_n = 1;
  for (const Value* v : values) {
    if (v->key == key) return v;
    const std::vector<std::string> c = components(v->key);
    std::size_t n = 0;
    while (n < k.size() && n < c.size() && k[n] == c[n]) ++n;
    if (n > best_n) best = v, best_n = n;
  }
  return best;
}

SceneSpec load_case_scene(const SweepSpec& s, const Case& c) {
  try {
    return load_scene(s.base, c.set);
  } catch (const InputError& e) {
    std::string msg = e.what();
    SourceRef at{s.file, 0, ""};
    const std::string prefix = "--set: ";
    if (msg.rfind(prefix, 0) == 0) {
      const std::size_t end = msg.find(": ", prefix.size());
      if (end != std::string::npos) {
        std::vector<const Value*> values;
        for (const Value& v : s.fixed) values.push_back(&v);
        for (const Value& v : c.params) values.push_back(&v);
        const std::string key = msg.substr(prefix.size(), end - prefix.size());
        if (const Value* v = value_for(key, values)) {
          at = v->where;
          msg = (key == v->key ? "" : key + ": ") + msg.substr(end + 2);
        }
      }
    }
    throw InputError(at.str() + ": case " + c.id + " (" + describe(c) + "): the scene rejects it: " + msg);
  }
}

}  // namespace

std::string describe(const Case& c) {
  std::string out;
  for (const Value& v : c.params) out += (out.empty() ? "" : ", ") + v.key + "=" + v.literal;
  return out.empty() ? "the base scene" : out;
}

std::vector<std::string> param_columns(const SweepSpec& s) {
  std::vector<std::string> out;
  const auto add = [&](const std::string& key) {
    if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
  };
  for (const GridAxis& a : s.grid) add(a.key);
  for (const ListedCase& c : s.cases)
    for (const Value& v : c.values) add(v.key);
  if (s.lhs)
    for (const LhsRange& r : s.lhs->ranges) add(r.key);
  for (const Derived& d : s.derived) add(d.key);
  if (!s.seeds.empty()) add("scene.seed");
  return out;
}

std::vector<Case> expand_cases(const SweepSpec& s) {
  std::vector<Point> points = {Point{}};
  for (const GridAxis& axis : s.grid) {
    std::vector<Point> levels;
    for (const Value& v : axis.values) levels.push_back({v});
    points = times(points, levels);
  }
  if (!s.cases.empty()) {
    std::vector<Point> listed;
    for (const ListedCase& c : s.cases) listed.push_back(c.values);
    points = times(points, listed);
  }
  if (s.lhs) points = times(points, lhs_points(*s.lhs));

  const std::size_t n = points.size() * static_cast<std::size_t>(s.repeats);
  const int width = std::max<int>(4, static_cast<int>(std::to_string(n == 0 ? 0 : n - 1).size()));
  std::vector<Case> out;
  out.reserve(n);
  for (const Point& p : points)
    for (int r = 0; r < s.repeats; ++r) {
      Case c;
      c.index = static_cast<int>(out.size());
      c.repeat = r;
      c.params = p;
      if (!s.seeds.empty()) {
        const std::int64_t seed = s.seeds[static_cast<std::size_t>(r)];
        c.params.push_back(Value{"scene.seed", std::to_string(seed), seed, SourceRef{s.file, 0, "sweep.seeds"}});
      }
      c.id = case_id(c.index, width, c.params);
      for (const Value& v : s.fixed)
        if (!is_variable(v.key)) c.set.push_back(v.key + "=" + v.literal);
      for (const Value& v : c.params)
        if (!is_variable(v.key)) c.set.push_back(v.key + "=" + v.literal);
      out.push_back(std::move(c));
    }
  return out;
}

std::vector<Case> cases_with_scenes(const SweepSpec& s) {
  std::vector<Case> cases = expand_cases(s);
  std::vector<std::string> listed_keys;  // scene keys some listed case gives: a column for every case
  for (const ListedCase& lc : s.cases)
    for (const Value& v : lc.values)
      if (!is_variable(v.key) && std::find(listed_keys.begin(), listed_keys.end(), v.key) == listed_keys.end())
        listed_keys.push_back(v.key);

  for (Case& c : cases) {
    SceneSpec scene = load_case_scene(s, c);
    if (!s.derived.empty()) {
      const nlohmann::json before = nlohmann::json::parse(scene.resolved_json);
      std::vector<Value> derived;
      for (const Derived& d : s.derived) {
        const auto lookup = [&](const std::string& name) -> double {
          const nlohmann::json* j = nullptr;
          if (is_variable(name)) {
            for (const Value& v : c.params)
              if (v.key == name) j = &v.json;
            for (const Value& v : s.fixed)
              if (v.key == name) j = &v.json;
            if (!j) throw std::invalid_argument("variable " + name + " is not given in this case");
          } else {
            j = at_key(before, name);
            if (!j) throw std::invalid_argument(name + " is not a value of the case's scene");
          }
          if (!j->is_number()) throw std::invalid_argument(name + " is not a number (" + j->dump() + ")");
          return j->get<double>();
        };
        try {
          const double v = d.expr.evaluate(lookup);
          derived.push_back(Value{d.key, toml_float(v), v, d.where});
        } catch (const std::exception& e) {
          throw InputError(d.where.str() + ": case " + c.id + " (" + describe(c) + "): cannot evaluate \"" +
                           d.expr.text() + "\": " + e.what());
        }
      }
      for (const Value& v : derived) {
        c.params.push_back(v);
        c.set.push_back(v.key + "=" + v.literal);
      }
      scene = load_case_scene(s, c);
    }
    const nlohmann::json resolved = nlohmann::json::parse(scene.resolved_json);
    for (const std::string& key : listed_keys) {
      const bool given = std::any_of(c.params.begin(), c.params.end(), [&](const Value& v) { return v.key == key; });
      if (given) continue;
      if (const nlohmann::json* j = at_key(resolved, key))
        c.params.push_back(Value{key, j->dump(), *j, SourceRef{s.base, 0, key}});
    }
    c.scene_hash = hex_hash(scene.resolved_json);
  }
  return cases;
}

}  // namespace sievelab::sweep
