#pragma once
// `sievelab sweep ... --active KEY`: the sweep's cases in active-learning rounds (cli/sweep_active.cpp).
#include <string>

#include "core/sweep/sweep_run.hpp"

namespace sievelab::cli {

struct ActiveSweepArgs {
  std::string key;                  // the summary.json key learned (e.g. vp); empty: not active
  std::string task = "regression";  // or classification (KEY a 0/1 or true/false label)
  int initial = 8;
  int per_round = 8;
  int max_cases = 0;  // 0: the whole design
  double goal = 0;    // stop when the estimate is at or below this (0: run until max_cases)
};

// Returns the sweep's exit status (0, 3 with failed cases, 130 interrupted).
int run_active_sweep(sweep::SweepOptions o, const ActiveSweepArgs& a);

}  // namespace sievelab::cli
