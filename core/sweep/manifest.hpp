#pragma once
// DIR/sweep.json: what a sweep folder holds, written once before any case runs, and what a rerun of the
// same command checks it against, so that a folder never mixes cases of two different sweeps.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/sweep/cases.hpp"
#include "core/sweep/sweep_dir.hpp"

namespace sievelab::sweep {

struct ManifestCase {
  int index = 0;
  std::string id;
  int repeat = 0;
  nlohmann::json params = nlohmann::json::object();  // key -> value (the parameter columns)
  std::vector<std::string> set;                      // --set overrides of its `sievelab run`
  std::string scene_hash;
};

struct Manifest {
  std::string sweep_file, sweep_hash, name, description;
  std::string base;                  // the base scene (absolute path)
  std::vector<std::string> columns;  // parameter columns, in the design's order
  std::vector<ManifestCase> cases;
};

Manifest make_manifest(const SweepSpec& s, const std::vector<Case>& cases);
nlohmann::json to_json(const Manifest& m);

// Throws InputError when DIR holds no (readable) sweep.json.
Manifest read_manifest(const SweepDir& d);

// Writes DIR/sweep.json (atomically), or, when it is there already, checks that it describes the same
// cases: the same ids, overrides and resolved scenes. A sweep file whose text changed but whose cases did
// not (comments, layout) is accepted, and the manifest takes its new hash; the returned note says so.
// Anything else throws InputError saying what differs. With write = false (a dry run) nothing is written.
std::string write_or_check_manifest(const SweepDir& d, const Manifest& m, bool write = true);

}  // namespace sievelab::sweep
