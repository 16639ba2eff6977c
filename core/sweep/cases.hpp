#pragma once
// The cases of a sweep: the design of a SweepSpec expanded (grid points × listed cases × LHS samples ×
// repeats, in that nesting: the repeat varies fastest), each with a stable id, its parameter values (the
// columns of the results table) and the `--set` overrides its `sievelab run` child gets.
#include <string>
#include <vector>

#include "core/sweep/sweep_spec.hpp"

namespace sievelab::sweep {

struct Case {
  int index = 0;
  std::string id;           // "<index>-<hash of its parameters>", e.g. 0007-3fa2c1d9: the case's folder name
  int repeat = 0;
  std::vector<Value> params;      // grid, listed, LHS and derived values, and scene.seed when repeats set it
  std::vector<std::string> set;   // --set key=value for the scene: [fixed], then the params that are scene keys
  std::string scene_hash;         // of the case's resolved scene (cases_with_scenes): a changed base scene shows
};

// The design alone, no scene loaded: derived keys are not evaluated yet and scene_hash is empty.
std::vector<Case> expand_cases(const SweepSpec& s);

// The design, then every case's scene loaded as `sievelab run BASE --set ...` would load it: derived keys
// evaluated, listed cases that leave a scene key out given its base-scene value as their column value, and
// every scene validated. A case whose scene does not load throws InputError naming the sweep file, the
// line of the value (where it can tell) and the case.
std::vector<Case> cases_with_scenes(const SweepSpec& s);

// The parameter columns of the results table, in the design's order: grid axes, the keys of the listed
// cases, LHS ranges, derived keys, scene.seed (when repeats set it).
std::vector<std::string> param_columns(const SweepSpec& s);

// "key=value, key=value" of a case's parameters, for messages and --dry-run.
std::string describe(const Case& c);

}  // namespace sievelab::sweep
