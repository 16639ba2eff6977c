#pragma once
// A sweep file as read by sweep_file.cpp (format: docs/sweeps.md): a base scene, values set for every case,
// and the parts of the design, whose cases multiply: grid points × listed cases × Latin-hypercube samples
// × repeats (an absent part counts as one empty case).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene_spec.hpp"  // SourceRef
#include "core/sweep/expression.hpp"

namespace sievelab::sweep {

// One parameter value of a case. `key` is a dotted scene key (what `sievelab run --set key=value` takes)
// or a variable: a name without a dot, which is not passed to the scene but is a column of the results
// table and may be used in [derived] expressions (a label such as feed = "Feed-1", or A_over_D).
struct Value {
  std::string key;
  std::string literal;   // the value in TOML syntax, as --set gets it: 0.00117, "Feed-1", [0.0, 1.0]
  nlohmann::json json;   // the same value as JSON (manifest, results table)
  SourceRef where;       // where the sweep file gave it
};

inline bool is_variable(const std::string& key) { return key.find('.') == std::string::npos; }

struct GridAxis {
  std::string key;
  std::vector<Value> values;
  SourceRef where;
};

struct ListedCase {
  std::vector<Value> values;
  SourceRef where;
};

struct LhsRange {
  std::string key;
  double lo = 0, hi = 0;
  bool log = false;  // stratified in log(value)
  SourceRef where;
};

struct LhsDesign {
  int samples = 0;
  std::uint64_t seed = 1;
  std::vector<LhsRange> ranges;
  SourceRef where;
};

// A scene key computed per case from an arithmetic expression over the case's variables and its scene's
// values (before any derived key is applied), e.g. amplitude = "A_over_D * classes.bed.diameter".
struct Derived {
  std::string key;
  Expression expr;
  SourceRef where;
};

struct SweepSpec {
  std::string file;         // the sweep file as given
  std::string content_hash; // of its bytes (fnv1a64 hex): a rerun compares it with the manifest's
  std::string name, description;
  std::string base;         // the base scene, resolved against the sweep file's folder
  SourceRef base_where;
  std::vector<Value> fixed;         // [fixed]: set on every case, not a column
  std::vector<GridAxis> grid;       // [grid], in the file's order: the first axis varies slowest
  std::vector<ListedCase> cases;    // [[case]]
  std::optional<LhsDesign> lhs;     // [lhs]
  std::vector<Derived> derived;     // [derived]
  int repeats = 1;
  std::vector<std::int64_t> seeds;  // scene.seed of each repeat; empty: the base scene's seed
};

}  // namespace sievelab::sweep
