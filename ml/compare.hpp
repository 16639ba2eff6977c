#pragma once
// The comparison tables of the thesis (Tables 3-4, 4-4, 6-3): every learner trained on the same seeded
// 70 % of the rows and scored on the other 30 %: RMSE and R^2 per output and on average (regression), or
// accuracy, confusion matrix, PPV / TPR (Eq. 6.6, 6.7) and ROC AUC (classification).
#include <string>
#include <vector>

#include "ml/learner_registry.hpp"
#include "ml/metrics.hpp"
#include "ml/roc.hpp"
#include "ml/table.hpp"

namespace sievelab::ml {

struct CompareOptions {
  double test_fraction = 0.3;
  int kfold = 0;  // > 1: k-fold cross-validation (metrics on the out-of-fold predictions of all rows) instead of
                  // the hold-out split
  std::uint64_t seed = 1;
  std::vector<std::string> learners;  // empty = every learner of the task
  LearnerSettings settings;
};

struct LearnerScore {
  std::string id, name;
  double seconds = 0.0;  // training time
  std::string error;     // non-empty when this learner failed (the others still run)
  // regression
  std::vector<double> rmse, r2;
  double rmse_mean = 0.0, r2_mean = 0.0;
  // classification (positive class = the largest label)
  double accuracy = 0.0, ppv = 0.0, tpr = 0.0, auc = 0.0;
  Confusion confusion;
  RocCurve roc;  // binary problems
};

struct Comparison {
  Task task = Task::regression;
  std::vector<std::string> features, targets;
  int train_rows = 0, test_rows = 0;  // k-fold: rows per training fold (last fold) and all rows scored
  int kfold = 0;
  std::uint64_t seed = 1;
  std::vector<LearnerScore> scores;
};

Comparison compare_learners(Task task, const Table& table, const std::vector<std::string>& features,
                            const std::vector<std::string>& targets, const CompareOptions& options = {});

Table take_table_rows(const Table& t, const std::vector<int>& rows);
std::string format_comparison(const Comparison& c);  // the printed table
nlohmann::json comparison_to_json(const Comparison& c);
void write_comparison_csv(const std::string& path, const Comparison& c);  // one row per learner, atomic
}  // namespace sievelab::ml
