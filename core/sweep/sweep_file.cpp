// Sweep files: TOML text -> SweepSpec. The typed field helpers and the error style are the scene reader's
// (core/scene/toml_fields.hpp), so that a sweep error reads like a scene error: "file:line: key: ...".
#include "core/sweep/sweep_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/scene/toml_fields.hpp"
#include "core/scene/toml_includes.hpp"
#include "core/sweep/hash.hpp"

namespace sievelab::sweep {

std::string toml_float(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  // "5300" would read back as a TOML integer: keep it a float
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", c);
      out += u;
    } else out += ch;
  }
  return out + "\"";
}

namespace {

using namespace scene_detail;
namespace fs = std::filesystem;

// A value of a flattened table: its dotted key (relative to the table) and where it was written.
struct Leaf {
  std::string key;
  const toml::node* node;
  SourceRef at;
};

// Sub-tables are walked into, so `a.b = 1`, `"a.b" = 1` and `a = { b = 1 }` all give the key "a.b".
// toml++ keeps keys sorted, so the leaves are put back in the order the file wrote them.
void flatten_into(const toml::table& t, const std::string& prefix, const std::string& where_prefix,
                  std::vector<Leaf>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table()) flatten_into(*sub, key, where_prefix, out);
    else out.push_back({key, &v, locate(v, where_prefix + key)});
  }
}

std::vector<Leaf> flatten(const Table& t) {
  std::vector<Leaf> out;
  flatten_into(t.t, "", t.at.key.empty() ? "" : t.at.key + ".", out);
  std::stable_sort(out.begin(), out.end(), [](const Leaf& a, const Leaf& b) {
    const auto &sa = a.node->source().begin, &sb = b.node->source().begin;
    return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
  });
  return out;
}

bool bare_part(const std::string& p) {
  return !p.empty() && std::all_of(p.begin(), p.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// A scene key as `--set` takes it, or a variable usable in expressions.
void check_key(const Leaf& l) {
  if (is_variable(l.key)) {
    const bool ok = (std::isalpha(static_cast<unsigned char>(l.key[0])) || l.key[0] == '_') &&
                    std::all_of(l.key.begin(), l.key.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                    });
    if (!ok) fail(l.at, "a variable (a name without a dot) is letters, digits and '_', starting with a letter or '_'");
    return;
  }
  std::istringstream in(l.key);
  for (std::string part; std::getline(in, part, '.');)
    if (!bare_part(part)) fail(l.at, "expected a dotted scene key of letters, digits, '_' and '-'");
}

Value to_value(const toml::node& n, const std::string& key, const SourceRef& at) {
  Value v;
  v.key = key;
  v.where = at;
  if (const auto* i = n.as_integer()) {
    v.literal = std::to_string(i->get());
    v.json = i->get();
  } else if (n.is_floating_point()) {
    const double d = to_number(Field{&n, at});  // rejects inf and nan
    v.literal = toml_float(d);
    v.json = d;
  } else if (const auto* s = n.as_string()) {
    v.literal = toml_string(s->get());
    v.json = s->get();
  } else if (const auto* b = n.as_boolean()) {
    v.literal = b->get() ? "true" : "false";
    v.json = b->get();
  } else if (const auto* a = n.as_array()) {
    v.literal = "[";
    v.json = nlohmann::json::array();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Field e = element(*a, Field{&n, at}, i);
      if (e.node->is_table()) fail(e.at, "a sweep value is a number, string, boolean or array of them, not a table");
      const Value ev = to_value(*e.node, key, e.at);
      v.literal += (i ? ", " : "") + ev.literal;
      v.json.push_back(ev.json);
    }
    v.literal += "]";
  } else {
    fail(at, "expected a number, string, boolean or array, got " + type_name(n));
  }
  return v;
}

std::vector<Value> read_values(const Table& t) {
  std::vector<Value> out;
  for (const Leaf& l : flatten(t)) {
    check_key(l);
    out.push_back(to_value(*l.node, l.key, l.at));
  }
  return out;
}

// Every key may be set by one part of the sweep only (listed cases may share keys among themselves).
class KeyOwners {
 public:
  void claim(const std::string& key, const SourceRef& at, const std::string& part) {
    const auto it = owners_.find(key);
    if (it == owners_.end()) {
      owners_.emplace(key, std::make_pair(at, part));
      return;
    }
    if (it->second.second == part && part == "[[case]]") return;
    fail(at, "already set by " + it->second.second + " (" + it->second.first.str() +
                 "); a key may be given by one part of the sweep only");
  }
  bool has(const std::string& key) const { return owners_.count(key) > 0; }
  const SourceRef* where(const std::string& key) const {
    const auto it = owners_.find(key);
    return it == owners_.end() ? nullptr : &it->second.first;
  }

 private:
  std::map<std::string, std::pair<SourceRef, std::string>> owners_;
};

void read_header(const Table& root, const std::string& name, const std::string& base_dir, SweepSpec& s) {
  const Table t = to_table(required(root, "sweep"));
  check_keys(t, {"name", "description", "base", "repeats", "seed", "seeds"});
  s.name = string_or(t, "name", fs::path(name).stem().string());
  s.description = string_or(t, "description", "");
  const Field base = required(t, "base");
  const std::string given = to_string(base);
  if (given.empty()) fail(base.at, "must not be empty");
  // relative to the file that gives it: this one, or an included sweep file in another folder
  const auto& from = base.node->source().path;
  const fs::path dir = from && *from != name ? fs::path(*from).parent_path() : fs::path(base_dir);
  const fs::path resolved = fs::absolute(dir / given).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) fail(base.at, "no scene file at " + resolved.string());
  s.base = resolved.string();
  s.base_where = base.at;

  const Field repeats = field(t, "repeats"), seed = field(t, "seed"), seeds = field(t, "seeds");
  if (repeats.node) s.repeats = positive_count(repeats);
  if (seed.node && seeds.node) fail(seeds.at, "give either seed (the first of consecutive seeds) or seeds, not both");
  if (seeds.node) {
    const toml::array& a = to_array(seeds, "an array of integer seeds");
    if (a.empty()) fail(seeds.at, "must not be empty");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Field e = element(a, seeds, i);
      const std::int64_t v = to_integer(e);
      if (v < 0) fail(e.at, "must be >= 0 (got " + std::to_string(v) + ")");
      if (std::find(s.seeds.begin(), s.seeds.end(), v) != s.seeds.end()) fail(e.at, "seed listed twice");
      s.seeds.push_back(v);
    }
    if (repeats.node && static_cast<int>(s.seeds.size()) != s.repeats)
      fail(seeds.at, "has " + values(s.seeds.size()) + " but repeats = " + std::to_string(s.repeats));
    s.repeats = static_cast<int>(s.seeds.size());
  } else if (seed.node || s.repeats > 1) {
    // consecutive seeds from `seed` (1 when not given); one repeat without `seed` keeps the scene's own
    std::int64_t first = 1;
    if (seed.node) {
      first = to_integer(seed);
      if (first < 0) fail(seed.at, "must be >= 0 (got " + std::to_string(first) + ")");
    }
    for (int r = 0; r < s.repeats; ++r) s.seeds.push_back(first + r);
  }
}

void read_grid(const Table& t, SweepSpec& s, KeyOwners& owners) {
  for (const Leaf& l : flatten(t)) {
    check_key(l);
    owners.claim(l.key, l.at, "[grid]");
    GridAxis axis;
    axis.key = l.key;
    axis.where = l.at;
    const Field f{l.node, l.at};
    const toml::array& a = to_array(f, "an array of the values the axis takes");
    if (a.empty()) fail(l.at, "a grid axis needs at least one value");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Field e = element(a, f, i);
      if (e.node->is_table())
        fail(e.at, "grid values are numbers, strings, booleans or arrays; to set several keys together, use [[case]] tables");
      axis.values.push_back(to_value(*e.node, l.key, e.at));
    }
    s.grid.push_back(std::move(axis));
  }
}

void read_cases(const Field& f, SweepSpec& s, KeyOwners& owners) {
  const toml::array& a = to_array(f, "an array of tables ([[case]])");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Field e = element(a, f, i);
    ListedCase c;
    c.where = e.at;
    c.values = read_values(to_table(e));
    for (const Value& v : c.values) owners.claim(v.key, v.where, "[[case]]");
    s.cases.push_back(std::move(c));
  }
}

void read_lhs(const Table& t, SweepSpec& s, KeyOwners& owners) {
  check_keys(t, {"samples", "seed", "ranges", "log"});
  LhsDesign d;
  d.where = t.at;
  d.samples = positive_count(required(t, "samples"));
  if (const Field seed = field(t, "seed"); seed.node) {
    const std::int64_t v = to_integer(seed);
    if (v < 0) fail(seed.at, "must be >= 0 (got " + std::to_string(v) + ")");
    d.seed = static_cast<std::uint64_t>(v);
  }
  const Table ranges = to_table(required(t, "ranges"));
  for (const Leaf& l : flatten(ranges)) {
    check_key(l);
    owners.claim(l.key, l.at, "[lhs]");
    const std::array<double, 2> r = range(Field{l.node, l.at}, true);
    d.ranges.push_back({l.key, r[0], r[1], false, l.at});
  }
  if (d.ranges.empty()) fail(ranges.at, "needs at least one key = [lo, hi]");
  if (const Field log = field(t, "log"); log.node) {
    const toml::array& a = to_array(log, "an array of keys of lhs.ranges");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Field e = element(a, log, i);
      const std::string key = to_string(e);
      const auto it = std::find_if(d.ranges.begin(), d.ranges.end(), [&](const LhsRange& r) { return r.key == key; });
      if (it == d.ranges.end()) fail(e.at, "\"" + key + "\" is not a key of lhs.ranges");
      if (it->log) fail(e.at, "\"" + key + "\" listed twice");
      if (!(it->lo > 0))
        fail(e.at, "a log-scale range needs lo > 0 (" + it->where.str() + " starts at " + show(it->lo) + ")");
      it->log = true;
    }
  }
  s.lhs = std::move(d);
}

void read_derived(const Table& t, SweepSpec& s, KeyOwners& owners) {
  for (const Leaf& l : flatten(t)) {
    check_key(l);
    if (is_variable(l.key)) fail(l.at, "a derived key is a dotted scene key (it is passed to the scene)");
    owners.claim(l.key, l.at, "[derived]");
    const std::string text = to_string(Field{l.node, l.at});
    Derived d;
    d.key = l.key;
    d.where = l.at;
    try {
      d.expr = Expression::parse(text);
    } catch (const std::invalid_argument& e) {
      fail(l.at, std::string("bad expression: ") + e.what());
    }
    s.derived.push_back(std::move(d));
  }
  // Expressions see the scene before derived keys apply and the variables of the case.
  for (const Derived& d : s.derived)
    for (const std::string& name : d.expr.names()) {
      const auto other = std::find_if(s.derived.begin(), s.derived.end(), [&](const Derived& o) { return o.key == name; });
      if (other != s.derived.end())
        fail(d.where, "uses " + name + ", which is itself derived; expressions see the scene before derived keys apply");
      if (is_variable(name) && !owners.has(name))
        fail(d.where, "unknown variable " + name +
                          " (variables are the names without a dot given in [fixed], [grid], [[case]] or [lhs])");
    }
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& name, const std::string& base_dir) {
  std::vector<std::string> included;
  toml::table doc = scene_detail::resolve_includes(text, name, base_dir, &included);
  SweepSpec s;
  s.file = name;
  // what a resumed sweep must find unchanged: the file and the files it includes (a file without includes
  // keeps the hash of its text, so that existing sweep folders resume)
  std::string hashed = text;
  for (const std::string& t : included) hashed += "\n" + t;
  s.content_hash = hex_hash(hashed);
  const Table root{doc, SourceRef{name, 0, ""}};
  check_keys(root, {"sweep", "fixed", "grid", "case", "lhs", "derived"});
  read_header(root, name, base_dir, s);
  KeyOwners owners;
  if (const Field f = field(root, "fixed"); f.node) {
    s.fixed = read_values(to_table(f));
    for (const Value& v : s.fixed) owners.claim(v.key, v.where, "[fixed]");
  }
  if (const Field f = field(root, "grid"); f.node) read_grid(to_table(f), s, owners);
  if (const Field f = field(root, "case"); f.node) read_cases(f, s, owners);
  if (const Field f = field(root, "lhs"); f.node) read_lhs(to_table(f), s, owners);
  if (const Field f = field(root, "derived"); f.node) read_derived(to_table(f), s, owners);
  if (!s.seeds.empty())
    if (const SourceRef* at = owners.where("scene.seed"))
      fail(*at, "scene.seed is set per repeat by [sweep] seed/seeds/repeats; give it in one place only");
  return s;
}

SweepSpec load_sweep(const std::string& path) {
  const std::optional<std::string> text = scene_detail::read_file(path);
  if (!text) throw InputError(path + ": cannot open the sweep file");
  return parse_sweep(*text, path, fs::path(path).parent_path().string());
}

}  // namespace sievelab::sweep
