// Speed targets of issue 6 section 4, plus the fraction-vs-rate passing-function comparison:
//   GPR training on 1000 points x 10 features (target < 10 s on 2 cores),
//   GPR prediction throughput (target >= 1e5 points / s),
//   one full process-model evaluation, 4 segments x 7 classes (target < 1 ms).
// Usage: bench_ml [--quick]   (prints one JSON object)
#include <chrono>
#include <ctime>
#include <cstring>
#include <iostream>
#include <memory>
#include <random>

#include "bench/common/machine_info.hpp"
#include "ml/gpr.hpp"
#include "ml/model_file.hpp"
#include "ml/process_model.hpp"
#include "ml/synthetic_screen.hpp"

using namespace sievelab::ml;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// process CPU time (all threads): on a shared machine it separates our work from waiting for a core
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

nlohmann::json bench_gpr(int n, int d, int restarts) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> e(0, 0.05);
  Eigen::MatrixXd X(n, d);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) X(i, j) = u(rng);
    y(i) = std::sin(X.row(i).sum()) + 0.3 * X(i, 0) * X(i, 1) + e(rng);
  }
  GprOptions o;
  o.kernel = GprKernel::squared_exponential;
  o.restarts = restarts;
  GaussianProcessRegressor gp(o);
  auto t0 = Clock::now();
  double c0 = cpu_seconds();
  gp.fit(X, y);
  const double train = seconds_since(t0), train_cpu = cpu_seconds() - c0;
  const int m = 100000;
  Eigen::MatrixXd Xq(m, d);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < d; ++j) Xq(i, j) = u(rng);
  t0 = Clock::now();
  c0 = cpu_seconds();
  const Eigen::VectorXd mean = gp.predict(Xq);
  const double pred = seconds_since(t0), pred_cpu = cpu_seconds() - c0;
  const int mv = 10000;
  t0 = Clock::now();
  const Eigen::VectorXd var = gp.predict_variance(Xq.topRows(mv));
  const double pred_var = seconds_since(t0);
  return {{"train_points", n}, {"features", d}, {"kernel", "squared_exponential"}, {"restarts", restarts},
          {"train_seconds", train}, {"gradient_evaluations", gp.gradient_evaluations()}, {"train_cpu_seconds", train_cpu}, {"log_marginal_likelihood", gp.fitted_log_marginal_likelihood()},
          {"predict_points", m}, {"predict_seconds", pred}, {"predict_cpu_seconds", pred_cpu}, {"predict_points_per_second", m / pred},
          {"predict_variance_points", mv}, {"predict_variance_points_per_second", mv / pred_var},
          {"checksum", mean.sum() + var.sum()}};
}

Eigen::VectorXd sizes7() {
  Eigen::VectorXd s(7);
  s << 1.1, 1.3, 1.5, 1.8, 2.0, 2.3, 3.7;
  return s;
}
Eigen::VectorXd feed7() {
  Eigen::VectorXd n(7);
  n << 900, 800, 700, 600, 500, 400, 150;
  return n;
}

nlohmann::json bench_process_model() {
  const SyntheticScreen screen;
  const Table data = screen.segment_table(sizes7(), 250, 17, 1.8, 3.2, 25, 45, 7, 24, 100, 1000);
  LearnerSettings s;
  s.gpr_restarts = 0;
  const std::vector<std::string> fractions{"p1", "p2", "p3", "p4", "p5", "p6"}, rates{"P1", "P2", "P3", "P4", "P5", "P6"};
  std::vector<std::string> rate_features{"I1", "I2", "I3", "I4", "I5", "I6", "I7", "A", "f", "theta"};
  auto t0 = Clock::now();
  auto frac = std::make_shared<Model>(Model::train(Task::regression, "gpr_squared_exponential", data, {"A", "f", "theta"}, fractions, s));
  const double train_frac = seconds_since(t0);
  auto rate = std::make_shared<Model>(Model::train(Task::regression, "gpr_squared_exponential", data, rate_features, rates, s));
  const std::vector<SegmentConditions> segs{{2.0, 30, 22}, {2.5, 30, 17}, {3.0, 35, 13}, {2.0, 40, 9}};
  const auto fp = passing_from_model(frac, true);
  const int reps = 2000;
  double sink = 0.0;
  t0 = Clock::now();
  for (int r = 0; r < reps; ++r) sink += run_deck(sizes7(), feed7(), segs, fp).overflow.sum();
  const double per_eval = seconds_since(t0) / reps;
  // side by side: passing fraction (0 <= P <= I by construction) against passing rate, vs the exact law
  const auto exact = run_deck(sizes7(), feed7(), segs, screen.passing_function());
  const auto by_frac = run_deck(sizes7(), feed7(), segs, fp);
  const auto by_rate = run_deck(sizes7(), feed7(), segs, passing_from_model(rate, false));
  auto summary = [&](const DeckResult& r) {
    const CutSizes c = cut_sizes(sizes7(), r.partition);
    return nlohmann::json{{"d50_mm", c.d50}, {"ep_mm", c.ep}, {"max_partition_error", (r.partition - exact.partition).cwiseAbs().maxCoeff()},
                          {"clamped_entries", r.clamped}};
  };
  const CutSizes ce = cut_sizes(sizes7(), exact.partition);
  return {{"segments", 4}, {"classes", 7}, {"passing_model", "squared-exponential GPR, 6 outputs, 250 training rows"},
          {"fraction_model_train_seconds", train_frac}, {"evaluation_seconds", per_eval}, {"checksum", sink},
          {"passing_target_comparison",
           {{"exact", {{"d50_mm", ce.d50}, {"ep_mm", ce.ep}}}, {"fraction_target", summary(by_frac)}, {"rate_target", summary(by_rate)}}}};
}
}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  nlohmann::json out;
  out["benchmark"] = "bench_ml";
  out["machine"] = sievelab::bench::machine_info();
  out["command"] = std::string(argv[0]) + (quick ? " --quick" : "");
  out["gpr"] = bench_gpr(quick ? 300 : 1000, 10, 2);
  out["process_model"] = bench_process_model();
  out["targets"] = {{"gpr_train_seconds_max", 10.0}, {"gpr_predict_points_per_second_min", 1e5}, {"process_model_seconds_max", 1e-3}};
  std::cout << out.dump(1) << "\n";
  return 0;
}
