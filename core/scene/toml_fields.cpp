// Typed access to a parsed TOML scene (see toml_fields.hpp).
#include "core/scene/toml_fields.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab::scene_detail {


// ---------------------------------------------------------------------------------------------------
// Locations, messages

[[noreturn]] void fail(const SourceRef& at, const std::string& what) { throw InputError(at.str() + ": " + what); }

// Only tables that an override created have no source region: they belong to "--set".
SourceRef locate(const toml::node& node, std::string key) {
  const toml::source_region& src = node.source();
  SourceRef at;
  at.file = src.path ? *src.path : kOverrideFile;
  at.line = at.file == kOverrideFile ? 0 : static_cast<int>(src.begin.line);
  at.key = std::move(key);
  return at;
}

std::string show(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string join(const Keys& items, const std::string& quote) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + quote + item + quote;
  return out;
}

bool contains(const Keys& items, const std::string& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

// ---------------------------------------------------------------------------------------------------
// Tables and fields: a table with its location and dotted path; a value in it (absent: node is null,
// `at` is then the table's location with the value's key)


std::string child_key(const SourceRef& parent, std::string_view k) {
  return parent.key.empty() ? std::string(k) : parent.key + "." + std::string(k);
}

Field field(const Table& t, std::string_view k) {
  std::string key = child_key(t.at, k);
  if (const toml::node* n = t.t.get(k)) return {n, locate(*n, key)};
  SourceRef at = t.at;
  at.key = key;
  return {nullptr, at};
}

Field required(const Table& t, std::string_view k) {
  Field f = field(t, k);
  if (!f.node) fail(f.at, "required key missing from " + (t.at.key.empty() ? "the top level" : "[" + t.at.key + "]"));
  return f;
}

Field element(const toml::array& a, const Field& f, std::size_t i) {
  return {a.get(i), locate(*a.get(i), f.at.key + "[" + std::to_string(i) + "]")};
}

// Rejects keys not in `allowed`. A key in `others` (a key of another kind of the part) is named as such.
void check_keys(const Table& t, const Keys& allowed, const std::string& kind, const Keys& others) {
  for (auto&& [k, v] : t.t) {
    const std::string key(k.str());
    if (contains(allowed, key)) continue;
    Keys sorted = allowed;
    std::sort(sorted.begin(), sorted.end());
    const std::string what = contains(others, key) ? key + " is not a key of " + kind : "unknown key";
    fail(locate(v, child_key(t.at, key)), what + "; allowed here: " + join(sorted));
  }
}

// ---------------------------------------------------------------------------------------------------
// Conversions

[[noreturn]] void wrong_type(const Field& f, const std::string& expected) {
  fail(f.at, "expected " + expected + ", got " + type_name(*f.node));
}

double to_number(const Field& f) {
  if (const auto* i = f.node->as_integer()) return static_cast<double>(i->get());
  const auto* d = f.node->as_floating_point();
  if (!d) wrong_type(f, "a number");
  if (!std::isfinite(d->get())) fail(f.at, "expected a finite number (got " + show(d->get()) + ")");
  return d->get();
}

std::int64_t to_integer(const Field& f) {
  if (const auto* i = f.node->as_integer()) return i->get();
  if (const auto* d = f.node->as_floating_point()) fail(f.at, "expected an integer, got a float (" + show(d->get()) + ")");
  wrong_type(f, "an integer");
}

std::string to_string(const Field& f) {
  if (const auto* s = f.node->as_string()) return s->get();
  wrong_type(f, "a string");
}

bool to_bool(const Field& f) {
  if (const auto* b = f.node->as_boolean()) return b->get();
  wrong_type(f, "a boolean");
}

const toml::array& to_array(const Field& f, const std::string& expected) {
  if (const auto* a = f.node->as_array()) return *a;
  wrong_type(f, expected);
}

Table to_table(const Field& f) {
  if (const auto* t = f.node->as_table()) return {*t, f.at};
  wrong_type(f, "a table");
}

std::string values(std::size_t n) { return std::to_string(n) + (n == 1 ? " value" : " values"); }


std::string one_of(const Field& f, const Keys& choices) {
  std::string s = to_string(f);
  if (!contains(choices, s)) fail(f.at, "expected one of " + join(choices, "\"") + " (got \"" + s + "\")");
  return s;
}

int axis_index(const Field& f) { return one_of(f, {"x", "y", "z"})[0] - 'x'; }

std::string reference(const Field& f, const Keys& known, const std::string& kind) {
  std::string s = to_string(f);
  if (!contains(known, s)) fail(f.at, "unknown " + kind + " \"" + s + "\"; defined: " + join(known));
  return s;
}

std::vector<std::string> references(const Field& f, const Keys& known, const std::string& kind) {
  const toml::array& a = to_array(f, "an array of " + kind + " names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(reference(element(a, f, i), known, kind));
  return out;
}


// ---------------------------------------------------------------------------------------------------
// Typed getters: required (no fallback) or optional (with one)


double bounded(const Field& f, Bound bound) {
  const double v = to_number(f);
  if (bound == Bound::positive && !(v > 0)) fail(f.at, "must be > 0 (got " + show(v) + ")");
  if (bound == Bound::non_negative && !(v >= 0)) fail(f.at, "must be >= 0 (got " + show(v) + ")");
  return v;
}

double number(const Table& t, std::string_view k, Bound bound) { return bounded(required(t, k), bound); }

double number_or(const Table& t, std::string_view k, double fallback, Bound bound) {
  const Field f = field(t, k);
  return f.node ? bounded(f, bound) : fallback;
}

int positive_count(const Field& f) {
  const std::int64_t n = to_integer(f);
  if (n <= 0) fail(f.at, "must be > 0 (got " + std::to_string(n) + ")");
  if (n > INT_MAX) fail(f.at, "must be <= " + std::to_string(INT_MAX) + " (got " + std::to_string(n) + ")");
  return static_cast<int>(n);
}

std::string string_or(const Table& t, std::string_view k, const std::string& fallback) {
  const Field f = field(t, k);
  return f.node ? to_string(f) : fallback;
}

bool bool_or(const Table& t, std::string_view k, bool fallback) {
  const Field f = field(t, k);
  return f.node ? to_bool(f) : fallback;
}

std::array<double, 3> numbers_or(const Table& t, std::string_view k, const std::array<double, 3>& fallback) {
  const Field f = field(t, k);
  return f.node ? to_numbers<3>(f) : fallback;
}

std::array<double, 3> unit_vector(const Field& f) {
  std::array<double, 3> v = to_numbers<3>(f);
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0)) fail(f.at, "must be non-zero");
  for (double& c : v) c /= n;
  return v;
}

// [min, max] with min < max (strict) or min <= max.
std::array<double, 2> range(const Field& f, bool strict) {
  const std::array<double, 2> r = to_numbers<2>(f);
  if (strict ? !(r[1] > r[0]) : !(r[1] >= r[0]))
    fail(f.at, std::string("expected [min, max] with max ") + (strict ? ">" : ">=") + " min (got [" + show(r[0]) +
                   ", " + show(r[1]) + "])");
  return r;
}

void check_above(const Field& hi_field, const std::array<double, 3>& hi, const std::array<double, 3>& lo) {
  for (int i = 0; i < 3; ++i)
    if (!(hi[i] > lo[i]))
      fail(hi_field.at, "must be > lo on every axis (got hi[" + std::to_string(i) + "] = " + show(hi[i]) + " <= lo[" +
                            std::to_string(i) + "] = " + show(lo[i]) + ")");
}

// The named parts of a table such as [materials]: each sub-table with its dotted path.
std::vector<std::pair<std::string, Table>> parts(const Field& f) {
  const Table parent = to_table(f);
  std::vector<std::pair<std::string, Table>> out;
  for (auto&& [k, v] : parent.t) {
    const std::string name(k.str());
    out.emplace_back(name, to_table(Field{&v, locate(v, child_key(parent.at, name))}));
  }
  return out;
}

std::vector<std::pair<std::string, Table>> optional_parts(const Table& t, std::string_view k) {
  const Field f = field(t, k);
  return f.node ? parts(f) : std::vector<std::pair<std::string, Table>>{};
}

std::vector<std::pair<std::string, Table>> required_parts(const Table& t, std::string_view k, const std::string& what) {
  const Field f = required(t, k);
  auto out = parts(f);
  if (out.empty()) fail(f.at, "at least one " + what + " is required ([" + f.at.key + ".<name>])");
  return out;
}


void read_box(const Table& t, RegionSpec& r) {
  check_keys(t, {"shape", "above_top", "lo", "hi"}, "a box region", {"centre", "radius", "z"});
  const std::array<double, 3> lo = to_numbers<3>(required(t, "lo"));
  const Field hi_field = required(t, "hi");
  const std::array<double, 3> hi = to_numbers<3>(hi_field);
  check_above(hi_field, hi, lo);
  r.x_lo = lo[0], r.y_lo = lo[1], r.z_lo = lo[2];
  r.x_hi = hi[0], r.y_hi = hi[1], r.z_hi = hi[2];
}

void read_cylinder(const Table& t, RegionSpec& r) {
  check_keys(t, {"shape", "above_top", "centre", "radius", "z"}, "a cylinder region", {"lo", "hi"});
  const std::array<double, 2> centre = to_numbers<2>(required(t, "centre"));
  r.cx = centre[0];
  r.cy = centre[1];
  r.radius = number(t, "radius", Bound::positive);
  const std::array<double, 2> z = range(required(t, "z"), true);
  r.z_lo = z[0];
  r.z_hi = z[1];
}

// A region that does not meet the domain along a non-periodic axis (x and y only when `above_top`).
void check_meets_domain(const RegionSpec& r, const SceneSpec& s) {
  const bool box = r.shape == "box";
  const std::array<double, 3> lo{box ? r.x_lo : r.cx - r.radius, box ? r.y_lo : r.cy - r.radius, r.z_lo};
  const std::array<double, 3> hi{box ? r.x_hi : r.cx + r.radius, box ? r.y_hi : r.cy + r.radius, r.z_hi};
  for (int i = 0; i < (r.above_top ? 2 : 3); ++i)
    if (!s.periodic[i] && (hi[i] <= s.lo[i] || lo[i] >= s.hi[i]))
      fail(r.where, std::string("lies outside the domain along ") + char('x' + i) + " ([" + show(lo[i]) + ", " +
                        show(hi[i]) + "] vs the domain's [" + show(s.lo[i]) + ", " + show(s.hi[i]) + "])");
}

RegionSpec read_region(const Table& t, const SceneSpec& s) {
  RegionSpec r;
  r.where = t.at;
  if (const Field shape = field(t, "shape"); shape.node) r.shape = one_of(shape, {"box", "cylinder"});
  r.above_top = bool_or(t, "above_top", false);
  if (r.shape == "box")
    read_box(t, r);
  else
    read_cylinder(t, r);
  check_meets_domain(r, s);
  return r;
}


}  // namespace sievelab::scene_detail
