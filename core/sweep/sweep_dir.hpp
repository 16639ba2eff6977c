#pragma once
// The folder of a sweep (`sievelab sweep SWEEP.toml --out DIR`):
//   sweep.json        the manifest: the sweep file's hash and every case (id, parameters, --set overrides,
//                     scene hash); written atomically before any case runs
//   cases/<id>/       one ordinary run directory per case (core/run/run_directory.hpp), plus
//     run.log           the child's stdout and stderr
//     sweep_case.json   how the sweep ran it (command, host, rank, start time)
//     case_failed.json  why it failed (exit status, the end of its log), when it failed
//   results.csv, results.h5   one row per case: status, parameters, scalar summary values
//   failed.json       the failed cases with their errors
//   .sweep.lock, .sweep.busy  locks keeping two sweeps (or a sweep and the children of a killed one) apart
// A case is done when its summary.json exists: `sievelab run` writes it atomically as its last act.
#include <string>

namespace sievelab::sweep {

struct CaseDir {
  std::string dir;
  std::string summary() const { return dir + "/summary.json"; }
  std::string checkpoint() const { return dir + "/checkpoint.svl"; }
  std::string run_error() const { return dir + "/error.json"; }
  std::string log() const { return dir + "/run.log"; }
  std::string record() const { return dir + "/sweep_case.json"; }
  std::string failed() const { return dir + "/case_failed.json"; }
};

struct SweepDir {
  std::string dir;
  std::string manifest() const { return dir + "/sweep.json"; }
  std::string cases() const { return dir + "/cases"; }
  CaseDir case_dir(const std::string& id) const { return CaseDir{cases() + "/" + id}; }
  std::string results_csv() const { return dir + "/results.csv"; }
  std::string results_h5() const { return dir + "/results.h5"; }
  std::string failed() const { return dir + "/failed.json"; }
  std::string lock() const { return dir + "/.sweep.lock"; }
  std::string busy() const { return dir + "/.sweep.busy"; }
};

}  // namespace sievelab::sweep
