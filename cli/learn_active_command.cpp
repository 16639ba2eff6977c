// `sievelab learn active DATA ...` (issue 8 §4): how many DEM cases an active-learning loop needs against
// space-filling and random designs of the same sizes (ml/active_learning.hpp). DATA is a finished
// dataset (a sweep's results table); the loop "runs" a case by revealing its row, and every round's GPR
// is scored on the held-out rows. Writes OUT.csv (the learning curves) and OUT.json (options, curves,
// the cases each strategy needs to reach --goal, the active loop's order of cases), both atomically
// after everything has been computed.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "ml/active_learning.hpp"
#include "ml/atomic_write.hpp"
#include "ml/error.hpp"
#include "ml/table.hpp"

namespace sievelab::cli {
namespace {
using namespace sievelab::ml;

struct ActiveArgs {
  std::string data, target, task = "regression", out;
  std::vector<std::string> features;
  ActiveStudyOptions study;
  double goal = 0;  // 0: none
  int restarts = 2;
};

void run_active(ActiveArgs a) {
  for (const auto& f : a.features)
    if (f == a.target) throw MlError("column '" + f + "' is given both as a feature and as the target");
  std::vector<std::string> columns = a.features;
  columns.push_back(a.target);
  const Table table = read_table(a.data, columns);  // a sweep's results.csv: its done cases
  if (table.skipped_rows > 0)
    std::cerr << "sievelab learn active: " << table.skipped_rows << " rows of cases not done left out of '" << a.data << "'\n";
  const Eigen::MatrixXd X = table.select(a.features);
  const Eigen::VectorXd y = table.select({a.target}).col(0);
  a.study.task = a.task == "classification" ? ActiveTask::classification : ActiveTask::regression;
  a.study.gpr.seed = a.study.seed;
  a.study.gpr.restarts = a.restarts;
  const ActiveStudy s = run_active_study(X, y, a.study);
  const bool cls = a.study.task == ActiveTask::classification;
  const char* metric = cls ? "accuracy" : "rmse";

  std::ostringstream csv;
  csv.precision(10);
  csv << "n," << metric << "_active," << metric << "_maximin," << metric << "_random_mean," << metric << "_random_min,"
      << metric << "_random_max\n";
  nlohmann::json curve = nlohmann::json::array();
  for (const CurvePoint& p : s.curve) {
    csv << p.n << ',' << p.active << ',' << p.maximin << ',' << p.random_mean << ',' << p.random_min << ',' << p.random_max << '\n';
    curve.push_back({{"n", p.n}, {"active", p.active}, {"maximin", p.maximin}, {"random_mean", p.random_mean},
                     {"random_min", p.random_min}, {"random_max", p.random_max}});
  }
  nlohmann::json j;
  j["data"] = a.data;
  j["features"] = a.features;
  j["target"] = a.target;
  j["task"] = a.task;
  j["metric"] = metric;
  j["acquisition"] = cls ? "straddle 1.96 sigma - |mu| (labels as -1/+1)" : "GPR predictive variance";
  j["gpr"] = "squared exponential, constant basis, " + std::to_string(a.restarts) + " restarts";
  j["options"] = {{"initial", a.study.initial}, {"per_round", a.study.per_round}, {"max_cases", a.study.max_cases},
                  {"test_fraction", a.study.test_fraction}, {"repeats", a.study.repeats}, {"seed", a.study.seed}};
  j["pool_rows"] = s.pool_size;
  j["test_rows"] = s.test_rows.size();
  j["curve"] = curve;
  j["active_order"] = s.order;
  if (a.goal > 0) {
    j["goal"] = a.goal;
    j["cases_to_reach_goal"] = {{"active", cases_to_reach(s.curve, &CurvePoint::active, a.goal, a.study.task)},
                                {"maximin", cases_to_reach(s.curve, &CurvePoint::maximin, a.goal, a.study.task)},
                                {"random_mean", cases_to_reach(s.curve, &CurvePoint::random_mean, a.goal, a.study.task)},
                                {"note", "0: not reached within the pool"}};
  }
  const std::string text = j.dump(1);
  write_file_atomically(a.out + ".csv", [&](std::ostream& o) { o << csv.str(); });
  write_file_atomically(a.out + ".json", [&](std::ostream& o) { o << text << "\n"; });
  const CurvePoint& last = s.curve.back();
  std::cout << "active learning on " << s.pool_size << " pool rows, " << s.test_rows.size() << " held out; " << metric
            << " at n = " << last.n << ": active " << last.active << ", maximin " << last.maximin << ", random "
            << last.random_mean << "\n";
  if (a.goal > 0)
    std::cout << "cases to reach " << a.goal << ": active " << j["cases_to_reach_goal"]["active"] << ", maximin "
              << j["cases_to_reach_goal"]["maximin"] << ", random " << j["cases_to_reach_goal"]["random_mean"]
              << " (0: not reached)\n";
  std::cout << "curves in " << a.out << ".csv, summary in " << a.out << ".json\n";
}

}  // namespace

void add_learn_active_command(CLI::App* learn) {
  auto a = std::make_shared<ActiveArgs>();
  auto* cmd = learn->add_subcommand("active", "active learning against space-filling and random designs of the same size (issue 8)");
  cmd->add_option("DATA", a->data, "a finished dataset (.csv, or .h5 with columns under /table)")->required();
  cmd->add_option("--features", a->features, "feature columns, comma separated")->required()->delimiter(',');
  cmd->add_option("--target", a->target, "the response column (classification: two label values)")->required();
  cmd->add_option("--task", a->task, "regression (largest variance next) or classification (straddle next)")
      ->check(CLI::IsMember({"regression", "classification"}));
  cmd->add_option("--initial", a->study.initial, "cases of the first (maximin) design")->check(CLI::Range(2, 1000000));
  cmd->add_option("--per-round", a->study.per_round, "cases added per round (a batch)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--max-cases", a->study.max_cases, "stop at this many cases (default: the whole pool)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--test-fraction", a->study.test_fraction, "rows held out for scoring")->check(CLI::Range(0.05, 0.95));
  cmd->add_option("--repeats", a->study.repeats, "random designs averaged per size")->check(CLI::Range(0, 1000));
  cmd->add_option("--seed", a->study.seed, "seed of the split, the random designs and the GPR restarts");
  cmd->add_option("--restarts", a->restarts, "GPR random restarts besides the default start")->check(CLI::Range(0, 100));
  cmd->add_option("--goal", a->goal, "the accuracy to reach: RMSE (regression) or accuracy (classification)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", a->out, "write OUT.csv and OUT.json")->required();
  cmd->callback([a] { run_active(*a); });
}

}  // namespace sievelab::cli
