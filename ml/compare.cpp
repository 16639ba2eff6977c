#include "ml/compare.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

#include "ml/atomic_write.hpp"
#include "ml/error.hpp"
#include "ml/model_file.hpp"
#include "ml/roc.hpp"
#include "ml/split.hpp"

namespace sievelab::ml {

Table take_table_rows(const Table& t, const std::vector<int>& rows) {
  Table out = t;
  out.values.resize(static_cast<Eigen::Index>(rows.size()), t.values.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) out.values.row(static_cast<Eigen::Index>(i)) = t.values.row(rows[i]);
  return out;
}

namespace {
// Out-of-sample predictions of one learner: rows of `evaluation` (in order) predicted by models trained on the
// matching `training` sets.
struct Evaluation {
  std::vector<Split> parts;  // one (hold-out) or k (folds)
  std::vector<int> scored;   // all test rows in scoring order
};

void score_learner(LearnerScore& s, Task task, const Table& table, const std::vector<std::string>& features,
                   const std::vector<std::string>& targets, const Evaluation& ev, const LearnerSettings& settings) {
  const Eigen::MatrixXd Y = take_table_rows(table, ev.scored).select(targets);
  Eigen::MatrixXd P(Y.rows(), Y.cols());
  std::vector<int> labels;
  Eigen::VectorXd score(Y.rows());
  Eigen::Index row = 0;
  for (const auto& part : ev.parts) {
    const Table train = take_table_rows(table, part.train);
    const Eigen::MatrixXd Xtest = take_table_rows(table, part.test).select(features);
    const auto t0 = std::chrono::steady_clock::now();
    const Model m = Model::train(task, s.id, train, features, targets, settings);
    s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (task == Task::regression) {
      P.middleRows(row, Xtest.rows()) = m.predict(Xtest);
    } else {
      const auto pred = m.classify(Xtest);
      labels.insert(labels.end(), pred.begin(), pred.end());
      score.segment(row, Xtest.rows()) = m.score(Xtest);
    }
    row += Xtest.rows();
  }
  if (task == Task::regression) {
    for (Eigen::Index t = 0; t < P.cols(); ++t) {
      s.rmse.push_back(rmse(Y.col(t), P.col(t)));
      s.r2.push_back(r_squared(Y.col(t), P.col(t)));
      s.rmse_mean += s.rmse.back() / static_cast<double>(P.cols());
      s.r2_mean += s.r2.back() / static_cast<double>(P.cols());
    }
    return;
  }
  const auto truth = labels_from_column(Y.col(0), targets[0]);
  s.confusion = confusion_matrix(truth, labels);
  s.accuracy = s.confusion.accuracy();
  const int pos = static_cast<int>(s.confusion.classes.size()) - 1;
  s.ppv = s.confusion.ppv(pos);
  s.tpr = s.confusion.tpr(pos);
  std::vector<bool> positive;
  for (int v : truth) positive.push_back(v == s.confusion.classes.back());
  const bool both = std::find(positive.begin(), positive.end(), !positive.front()) != positive.end();
  if (both && s.confusion.classes.size() == 2) {
    s.roc = roc_curve(positive, score);
    s.auc = s.roc.auc;
  }
}
}  // namespace

Comparison compare_learners(Task task, const Table& table, const std::vector<std::string>& features,
                            const std::vector<std::string>& targets, const CompareOptions& options) {
  Comparison c;
  c.task = task;
  c.features = features;
  c.targets = targets;
  c.seed = options.seed;
  c.kfold = options.kfold;
  // validate the columns before any work
  table.select(features);
  const Eigen::MatrixXd Yall = table.select(targets);
  if (task == Task::classification) {
    if (targets.size() != 1) throw MlError("classification takes exactly one target column");
    labels_from_column(Yall.col(0), targets[0]);
  }
  Evaluation ev;
  try {
    if (options.kfold > 1) {
      ev.parts = kfold_splits(static_cast<int>(table.rows()), options.kfold, options.seed);
      for (const auto& f : ev.parts)
        if (f.train.size() < 3) throw MlError("too few rows for " + std::to_string(options.kfold) + "-fold cross-validation");
    } else {
      ev.parts = {holdout_split(static_cast<int>(table.rows()), options.test_fraction, options.seed, 2)};
    }
  } catch (const MlError& e) {
    throw MlError("'" + table.source + "': " + e.what());
  }
  for (const auto& p : ev.parts) ev.scored.insert(ev.scored.end(), p.test.begin(), p.test.end());
  c.train_rows = static_cast<int>(ev.parts.back().train.size());
  c.test_rows = static_cast<int>(ev.scored.size());
  std::vector<std::string> ids = options.learners;
  if (ids.empty())
    for (const auto& l : learners(task)) ids.push_back(l.id);
  for (const auto& id : ids) {
    LearnerScore s;
    s.id = id;
    s.name = learner_info(task, id).display;
    try {
      score_learner(s, task, table, features, targets, ev, options.settings);
    } catch (const std::exception& e) {
      s.error = e.what();
    }
    c.scores.push_back(std::move(s));
  }
  return c;
}

std::string format_comparison(const Comparison& c) {
  std::ostringstream o;
  o << std::fixed;
  o << (c.task == Task::regression ? "Regression" : "Classification") << ": ";
  if (c.kfold > 1)
    o << c.kfold << "-fold cross-validation over " << c.test_rows << " rows (seed " << c.seed << ")\n";
  else
    o << c.train_rows << " training rows, " << c.test_rows << " test rows (seed " << c.seed << ")\n";
  o << std::left << std::setw(32) << "Machine learning model";
  if (c.task == Task::regression) {
    for (const auto& t : c.targets) o << std::right << std::setw(12) << ("RMSE " + t);
    if (c.targets.size() > 1) o << std::setw(12) << "RMSE avg";
    for (const auto& t : c.targets) o << std::setw(10) << ("R2 " + t);
    if (c.targets.size() > 1) o << std::setw(10) << "R2 avg";
  } else {
    o << std::right << std::setw(14) << "Accuracy (%)" << std::setw(8) << "PPV" << std::setw(8) << "TPR" << std::setw(8) << "AUC";
  }
  o << std::setw(10) << "time (s)" << "\n";
  for (const auto& s : c.scores) {
    o << std::left << std::setw(32) << s.name << std::right;
    if (!s.error.empty()) {
      o << "  failed: " << s.error << "\n";
      continue;
    }
    if (c.task == Task::regression) {
      o << std::setprecision(6);
      for (double v : s.rmse) o << std::setw(12) << v;
      if (s.rmse.size() > 1) o << std::setw(12) << s.rmse_mean;
      o << std::setprecision(4);
      for (double v : s.r2) o << std::setw(10) << v;
      if (s.r2.size() > 1) o << std::setw(10) << s.r2_mean;
    } else {
      o << std::setprecision(1) << std::setw(14) << 100.0 * s.accuracy << std::setprecision(3) << std::setw(8) << s.ppv
        << std::setw(8) << s.tpr << std::setw(8) << s.auc;
    }
    o << std::setprecision(3) << std::setw(10) << s.seconds << "\n";
  }
  return o.str();
}

nlohmann::json comparison_to_json(const Comparison& c) {
  nlohmann::json learners_json = nlohmann::json::array();
  for (const auto& s : c.scores) {
    nlohmann::json m;
    if (!s.error.empty()) {
      m = {{"error", s.error}};
    } else if (c.task == Task::regression) {
      nlohmann::json per = nlohmann::json::object();
      for (std::size_t t = 0; t < c.targets.size(); ++t) per[c.targets[t]] = {{"rmse", s.rmse[t]}, {"r2", s.r2[t]}};
      m = {{"rmse_mean", s.rmse_mean}, {"r2_mean", s.r2_mean}, {"per_output", per}};
    } else {
      nlohmann::json conf = nlohmann::json::array();
      for (Eigen::Index i = 0; i < s.confusion.counts.rows(); ++i) {
        std::vector<int> row;
        for (Eigen::Index j = 0; j < s.confusion.counts.cols(); ++j) row.push_back(s.confusion.counts(i, j));
        conf.push_back(row);
      }
      m = {{"accuracy", s.accuracy}, {"ppv", s.ppv}, {"tpr", s.tpr}, {"auc", s.auc},
           {"confusion", {{"classes", s.confusion.classes}, {"counts", conf}}},
           {"roc", {{"fpr", s.roc.fpr}, {"tpr", s.roc.tpr}}}};
    }
    m["train_seconds"] = s.seconds;
    learners_json.push_back({{"id", s.id}, {"name", s.name}, {"metrics", m}});
  }
  return {{"task", task_name(c.task)}, {"features", c.features}, {"targets", c.targets}, {"train_rows", c.train_rows},
          {"test_rows", c.test_rows}, {"kfold", c.kfold}, {"seed", c.seed}, {"learners", learners_json}};
}

void write_comparison_csv(const std::string& path, const Comparison& c) {
  write_file_atomically(path, [&](std::ostream& o) {
    o << "learner,name";
    if (c.task == Task::regression) {
      for (const auto& n : c.targets) o << ",rmse_" << n;
      o << ",rmse_mean";
      for (const auto& n : c.targets) o << ",r2_" << n;
      o << ",r2_mean";
    } else {
      o << ",accuracy,ppv,tpr,auc";
    }
    o << ",train_seconds,error\n";
    for (const auto& s : c.scores) {
      o << s.id << ",\"" << s.name << "\"";
      if (s.error.empty()) {
        if (c.task == Task::regression) {
          for (double v : s.rmse) o << "," << v;
          o << "," << s.rmse_mean;
          for (double v : s.r2) o << "," << v;
          o << "," << s.r2_mean;
        } else {
          o << "," << s.accuracy << "," << s.ppv << "," << s.tpr << "," << s.auc;
        }
        o << "," << s.seconds << ",\n";
      } else {
        const std::size_t cols = c.task == Task::regression ? 2 * c.targets.size() + 2 : 4;
        for (std::size_t k = 0; k < cols; ++k) o << ",";
        std::string e = s.error;
        for (auto& ch : e) if (ch == '"' || ch == ',') ch = ' ';
        o << "," << s.seconds << ",\"" << e << "\"\n";
      }
    }
  });
}
}  // namespace sievelab::ml
