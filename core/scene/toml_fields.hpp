#pragma once
// Typed access to a parsed TOML scene for the readers of scene_file.cpp and screen_parts.cpp: every value
// keeps the file, line and dotted key it came from, and every error names them (SourceRef::str).
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/scene/scene_spec.hpp"

namespace sievelab::scene_detail {

using Keys = std::vector<std::string>;

constexpr const char* kOverrideFile = "--set";

[[noreturn]] void fail(const SourceRef& at, const std::string& what);
// Only tables that an override created have no source region: they belong to "--set".
SourceRef locate(const toml::node& node, std::string key);
std::string show(double v);
std::string join(const Keys& items, const std::string& quote = "");
bool contains(const Keys& items, const std::string& item);
std::string type_name(const toml::node& n);

// A table with its location and dotted path; a value in it (absent: node is null, `at` is then the
// table's location with the value's key).
struct Table {
  const toml::table& t;
  SourceRef at;  // key "" for the top level
};
struct Field {
  const toml::node* node;
  SourceRef at;
};

std::string child_key(const SourceRef& parent, std::string_view k);
Field field(const Table& t, std::string_view k);
Field required(const Table& t, std::string_view k);
Field element(const toml::array& a, const Field& f, std::size_t i);
// Rejects keys not in `allowed`. A key in `others` (a key of another kind of the part) is named as such.
void check_keys(const Table& t, const Keys& allowed, const std::string& kind = "", const Keys& others = {});

[[noreturn]] void wrong_type(const Field& f, const std::string& expected);
double to_number(const Field& f);
std::int64_t to_integer(const Field& f);
std::string to_string(const Field& f);
bool to_bool(const Field& f);
const toml::array& to_array(const Field& f, const std::string& expected);
Table to_table(const Field& f);
std::string values(std::size_t n);

template <std::size_t N>
std::array<double, N> to_numbers(const Field& f) {
  const std::string expected = "an array of " + std::to_string(N) + " numbers";
  const toml::array& a = to_array(f, expected);
  if (a.size() != N) fail(f.at, "expected " + expected + ", got " + values(a.size()));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = to_number(element(a, f, i));
  return out;
}

std::string one_of(const Field& f, const Keys& choices);
int axis_index(const Field& f);
std::string reference(const Field& f, const Keys& known, const std::string& kind);
std::vector<std::string> references(const Field& f, const Keys& known, const std::string& kind);

template <class Spec>
Keys names(const std::vector<Spec>& parts) {
  Keys out;
  for (const Spec& p : parts) out.push_back(p.name);
  return out;
}

enum class Bound { any, positive, non_negative };
double bounded(const Field& f, Bound bound);
double number(const Table& t, std::string_view k, Bound bound = Bound::any);
double number_or(const Table& t, std::string_view k, double fallback, Bound bound = Bound::any);
int positive_count(const Field& f);
std::string string_or(const Table& t, std::string_view k, const std::string& fallback);
bool bool_or(const Table& t, std::string_view k, bool fallback);
std::array<double, 3> numbers_or(const Table& t, std::string_view k, const std::array<double, 3>& fallback);
std::array<double, 3> unit_vector(const Field& f);
// [min, max] with min < max (strict) or min <= max.
std::array<double, 2> range(const Field& f, bool strict);
void check_above(const Field& hi_field, const std::array<double, 3>& hi, const std::array<double, 3>& lo);

// The named parts of a table such as [materials]: each sub-table with its dotted path.
std::vector<std::pair<std::string, Table>> parts(const Field& f);
std::vector<std::pair<std::string, Table>> optional_parts(const Table& t, std::string_view k);
std::vector<std::pair<std::string, Table>> required_parts(const Table& t, std::string_view k, const std::string& what);

// An insertion or feed region (box or vertical cylinder), checked to meet the domain.
RegionSpec read_region(const Table& t, const SceneSpec& s);

}  // namespace sievelab::scene_detail
