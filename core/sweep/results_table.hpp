#pragma once
// The results table of a sweep: one row per case of the manifest, in case order, whatever its state.
// Columns, in this order:
//   case_index, case_id, repeat, status (done, failed, interrupted, pending), error (of a failed case)
//   param.<key>   every parameter of the design (manifest columns), e.g. param.walls.floor.vibration.amplitude
//   <key>         every scalar of the cases' summary.json, sorted: nested objects flattened with dots
//                 (efficiency.overall_eq2_3), arrays of up to 64 scalars as key[0], key[1], ...; longer
//                 arrays, arrays of objects, the whole-scene "parameters" object and "outputs" (the names of
//                 the run's files) are left out (they stay in each case's summary.json). Booleans become
//                 1 and 0.
// A column is numeric unless one of its values is a string. Missing values: an empty CSV field, NaN (or
// "") in HDF5.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/sweep/manifest.hpp"

namespace sievelab::sweep {

struct Column {
  std::string name;
  std::string kind;  // "case", "parameter" or "result"
  bool text = false;
  std::vector<nlohmann::json> cells;  // null where missing
};

struct ResultsTable {
  std::vector<Column> columns;
  std::size_t rows = 0;
  int done = 0, failed = 0, interrupted = 0, pending = 0;
};

ResultsTable collect_results(const Manifest& m, const SweepDir& d);

// DIR/results.csv, DIR/results.h5 and DIR/failed.json, each written atomically.
void write_results(const ResultsTable& t, const Manifest& m, const SweepDir& d);

// The scalars of a summary as (flattened key, value).
std::vector<std::pair<std::string, nlohmann::json>> summary_scalars(const nlohmann::json& summary);

}  // namespace sievelab::sweep
