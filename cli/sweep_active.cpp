// `sievelab sweep SWEEP.toml --out DIR --active KEY ...` (issue 8 §4): runs the sweep's cases in rounds
// chosen by active learning (ml/active_learning.hpp) instead of all of them. The sweep's design (grid,
// LHS) is the pool of candidates and its varying numeric parameters the features; round 0 runs a maximin
// design of --initial cases, every later round fits the GPR to KEY of the cases done and runs the
// --per-round cases it is least sure of (largest variance; for --active-task classification, KEY a 0/1 or
// true/false label, the straddle). It stops when the GPR's expected error over the cases not run,
// sqrt(mean predictive variance) (classification: the fraction of them still straddling the boundary),
// is at or below --goal, at --max-cases, or when the pool is exhausted. Each round is an ordinary sweep
// run of those cases (batched, resumable, MPI as always); DIR/active.json logs the rounds. Rerunning the
// command continues from the cases done. Failed cases are left out of the fit, and the candidates nearer
// to a failed case than to any done one are left for last (ml/active_learning.hpp: next_cases).
#include "cli/sweep_active.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include "core/errors.hpp"
#include "core/io/atomic_write.hpp"
#include "core/sweep/case_runner.hpp"
#include "core/sweep/manifest.hpp"
#include "ml/active_learning.hpp"
#include "ml/standardizer.hpp"

namespace sievelab::cli {

namespace {

namespace fs = std::filesystem;
using namespace sievelab::ml;

// The value of `key` in a done case's summary.json, as a number (true/false as 1/0).
double response_of(const sweep::CaseDir& cd, const std::string& key) {
  std::ifstream in(cd.summary());
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains(key))
    throw InputError(cd.summary() + ": no key '" + key + "' for --active (the summary's keys: see sievelab info)");
  const auto& v = j[key];
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (!v.is_number()) throw InputError(cd.summary() + ": '" + key + "' is not a number");
  return v.get<double>();
}

}  // namespace

int run_active_sweep(sweep::SweepOptions o, const ActiveSweepArgs& a) {
  if (a.initial < 2) throw InputError("sievelab sweep: --initial must be >= 2");
  if (a.per_round < 1) throw InputError("sievelab sweep: --per-round must be >= 1");
  const ActiveTask task = a.task == "classification" ? ActiveTask::classification : ActiveTask::regression;
  // round 0's preparation: the manifest written and checked, nothing run
  o.restrict_to_only = true;
  o.only.clear();
  int rc = sweep::run_sweep(o);
  if (rc == 130) return rc;
  const sweep::SweepDir d{fs::absolute(o.out).lexically_normal().string()};
  const sweep::Manifest m = sweep::read_manifest(d);
  const int n = static_cast<int>(m.cases.size());

  // features: the parameter columns that are numbers in every case and vary
  std::vector<std::string> features;
  for (const std::string& col : m.columns) {
    bool numeric = true, varies = false;
    for (const auto& c : m.cases) {
      numeric = numeric && c.params.contains(col) && c.params[col].is_number();
      if (!numeric) break;
      varies = varies || c.params[col] != m.cases.front().params[col];
    }
    if (numeric && varies) features.push_back(col);
  }
  if (features.empty()) throw InputError(m.sweep_file + ": no numeric parameter varies; --active needs features");
  Eigen::MatrixXd X(n, static_cast<Eigen::Index>(features.size()));
  for (int i = 0; i < n; ++i)
    for (std::size_t f = 0; f < features.size(); ++f) X(i, static_cast<Eigen::Index>(f)) = m.cases[i].params[features[f]].get<double>();
  const Eigen::MatrixXd Xs = Standardizer::fit(X).apply(X);
  const int max_cases = a.max_cases > 0 ? std::min(a.max_cases, n) : n;

  nlohmann::json rounds = nlohmann::json::array();
  std::string stop;
  for (int round = 0;; ++round) {
    std::vector<int> done, excluded;  // excluded: done or failed (never picked again)
    std::vector<double> values;
    for (int i = 0; i < n; ++i) {
      const sweep::CaseDir cd = d.case_dir(m.cases[i].id);
      const sweep::CaseState st = sweep::case_state(cd);
      if (st == sweep::CaseState::done) {
        done.push_back(i);
        values.push_back(response_of(cd, a.key));
      }
      if (st == sweep::CaseState::done || st == sweep::CaseState::failed) excluded.push_back(i);
    }
    Eigen::VectorXd y(static_cast<Eigen::Index>(values.size()));
    for (std::size_t k = 0; k < values.size(); ++k)
      y(static_cast<Eigen::Index>(k)) = task == ActiveTask::regression ? values[k] : (values[k] > 0.5 ? 1.0 : -1.0);
    nlohmann::json r = {{"round", round}, {"cases_done", done.size()}, {"cases_failed", excluded.size() - done.size()}};
    std::vector<int> picks;
    const int room = max_cases - static_cast<int>(excluded.size());
    if (room <= 0) stop = "--max-cases reached";
    else if (static_cast<int>(done.size()) < a.initial) {
      const std::vector<int> design = maximin_design(Xs, static_cast<int>(excluded.size()) + std::min(room, a.initial - static_cast<int>(done.size())), excluded);
      picks.assign(design.begin() + static_cast<std::ptrdiff_t>(excluded.size()), design.end());
      r["design"] = "maximin";
    } else {
      GaussianProcessRegressor gpr;  // squared exponential, constant basis, 2 restarts (seed 1)
      const Eigen::MatrixXd Xl = take_rows(Xs, done);
      gpr.fit(Xl, y);
      std::vector<int> rest;
      std::vector<char> ex(static_cast<std::size_t>(n), 0);
      for (const int i : excluded) ex[static_cast<std::size_t>(i)] = 1;
      for (int i = 0; i < n; ++i)
        if (!ex[static_cast<std::size_t>(i)]) rest.push_back(i);
      double estimate = 0;
      if (!rest.empty()) {
        const Eigen::MatrixXd Xr = take_rows(Xs, rest);
        if (task == ActiveTask::regression) {
          estimate = std::sqrt(std::max(0.0, gpr.predict_variance(Xr).mean()));
        } else {
          const Eigen::VectorXd s = acquisition(gpr, Xr, task);
          estimate = static_cast<double>((s.array() > 0).count()) / static_cast<double>(s.size());
        }
      }
      r["estimate"] = estimate;
      r["estimate_is"] = task == ActiveTask::regression ? "sqrt(mean GPR predictive variance) over the cases not run"
                                                        : "fraction of the cases not run whose 95 % band straddles the boundary";
      if (a.goal > 0 && estimate <= a.goal) stop = "goal reached";
      else {
        std::vector<int> failed;
        std::set_difference(excluded.begin(), excluded.end(), done.begin(), done.end(), std::back_inserter(failed));
        picks = next_cases(gpr, Xl, y, Xs, done, std::min(room, a.per_round), task, failed);
      }
      r["design"] = "active";
    }
    if (stop.empty() && picks.empty()) stop = "every case has run";
    nlohmann::json ids = nlohmann::json::array();
    for (const int i : picks) ids.push_back(m.cases[i].id);
    r["picked"] = ids;
    rounds.push_back(r);
    nlohmann::json log = {{"sweep", m.sweep_file}, {"key", a.key}, {"task", a.task}, {"features", features},
                          {"initial", a.initial}, {"per_round", a.per_round}, {"max_cases", max_cases}, {"goal", a.goal},
                          {"rounds", rounds}, {"stopped", stop.empty() ? nlohmann::json(nullptr) : nlohmann::json(stop)}};
    write_file_atomic(d.dir + "/active.json", log.dump(1) + "\n");
    if (!o.quiet) {
      std::cerr << "sievelab sweep --active: round " << round << ": " << done.size() << " cases done";
      if (r.contains("estimate")) std::cerr << ", estimate " << r["estimate"].get<double>();
      std::cerr << (stop.empty() ? "; running " + std::to_string(picks.size()) + " more" : "; stopped: " + stop) << "\n";
    }
    if (!stop.empty()) break;
    o.only.clear();
    for (const int i : picks) o.only.push_back(m.cases[i].index);
    rc = sweep::run_sweep(o);
    if (rc == 130) return rc;
  }
  return rc;
}

}  // namespace sievelab::cli
