// `sievelab learn ...`: the scriptable replacement of MATLAB's Regression / Classification Learner
// (issue 6). Subcommands: list, compare, train, predict, threshold, process. All files are written atomically and only
// after every computation has succeeded, so a failing command leaves nothing behind.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "ml/atomic_write.hpp"
#include "ml/compare.hpp"
#include "ml/error.hpp"
#include "ml/model_file.hpp"
#include "ml/percolation_threshold.hpp"
#include "ml/process_model.hpp"
#include "ml/table.hpp"

namespace sievelab::cli {
namespace {
using namespace sievelab::ml;

struct CommonOptions {
  std::string data;
  std::vector<std::string> features, targets;
  std::string task = "regression";
  std::uint64_t seed = 1;
  int restarts = 2;
};

void add_data_options(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("DATA", o.data, "table of features and targets (.csv, or .h5/.hdf5 with columns under /table)")->required();
  cmd->add_option("--features", o.features, "feature columns, comma separated")->required()->delimiter(',');
  cmd->add_option("--targets", o.targets, "target columns, comma separated (regression: one model per target)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--task", o.task, "regression or classification")->check(CLI::IsMember({"regression", "classification"}));
  cmd->add_option("--seed", o.seed, "seed of the 70/30 split, bagging and GPR restarts");
  cmd->add_option("--restarts", o.restarts, "GPR random restarts besides the default start");
}

void check_disjoint(const CommonOptions& o) {
  for (const auto& t : o.targets)
    for (const auto& f : o.features)
      if (t == f) throw MlError("column '" + t + "' is given both as a feature and as a target");
}

// The features and targets of DATA (a sweep's results.csv gives its done cases; the note says how many not).
Table read_data(const CommonOptions& o) {
  std::vector<std::string> columns = o.features;
  columns.insert(columns.end(), o.targets.begin(), o.targets.end());
  Table t = read_table(o.data, columns);
  if (t.skipped_rows > 0)
    std::cerr << "sievelab learn: " << t.skipped_rows << " rows of cases not done left out of '" << o.data << "'\n";
  return t;
}

void list_learners() {
  for (Task t : {Task::regression, Task::classification}) {
    std::cout << task_name(t) << ":\n";
    for (const auto& l : learners(t)) std::cout << "  " << std::left << std::setw(26) << l.id << l.display << "\n";
  }
}

void run_compare(const CommonOptions& o, const std::vector<std::string>& only, double test_fraction, int kfold,
                 const std::string& out, bool json) {
  check_disjoint(o);
  const Table table = read_data(o);
  CompareOptions c;
  c.seed = o.seed;
  c.test_fraction = test_fraction;
  c.kfold = kfold;
  c.learners = only;
  c.settings.seed = o.seed;
  c.settings.gpr_restarts = o.restarts;
  const Comparison result = compare_learners(task_from_name(o.task), table, o.features, o.targets, c);
  const nlohmann::json j = comparison_to_json(result);
  if (!out.empty()) {
    write_comparison_csv(out + ".csv", result);
    const std::string text = j.dump(1);
    write_file_atomically(out + ".json", [&](std::ostream& s) { s << text << "\n"; });
  }
  if (json) {
    nlohmann::json brief = nlohmann::json::object();
    for (const auto& l : j.at("learners")) brief[l.at("id").get<std::string>()] = {{"name", l.at("name")}, {"metrics", l.at("metrics")}};
    std::cout << brief.dump(1) << "\n";
  } else {
    std::cout << format_comparison(result);
  }
}

void run_train(const CommonOptions& o, const std::string& learner, const std::string& out) {
  check_disjoint(o);
  const Table table = read_data(o);
  LearnerSettings s;
  s.seed = o.seed;
  s.gpr_restarts = o.restarts;
  const Model m = Model::train(task_from_name(o.task), learner, table, o.features, o.targets, s);
  m.save(out);
  std::cout << "trained " << learner_info(m.task(), learner).display << " on " << table.rows() << " rows of '" << o.data
            << "', saved to '" << out << "'\n";
}

void run_predict(const std::string& model_path, const std::string& data, const std::string& out) {
  const Model m = Model::load(model_path);
  const Table table = read_table(data, m.feature_names());  // a sweep's results.csv: its done cases
  if (table.skipped_rows > 0)
    std::cerr << "sievelab learn: " << table.skipped_rows << " rows of cases not done left out of '" << data << "'\n";
  const Eigen::MatrixXd X = table.select(m.feature_names());
  for (const auto& w : m.range_warnings(X)) std::cerr << "sievelab: warning: '" << data << "' " << w << "\n";
  std::ostringstream csv;
  csv.precision(17);
  if (m.task() == Task::regression) {
    const Eigen::MatrixXd P = m.predict(X);
    const Eigen::MatrixXd S = m.predict_std(X);
    for (std::size_t t = 0; t < m.targets().size(); ++t) {
      const auto& tg = m.targets()[t];
      csv << (t ? "," : "") << tg.name << (tg.unit.empty() ? "" : " [" + tg.unit + "]");
      if (S.size()) csv << "," << tg.name << "_std" << (tg.unit.empty() ? "" : " [" + tg.unit + "]");
    }
    csv << "\n";
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      for (Eigen::Index t = 0; t < P.cols(); ++t) {
        csv << (t ? "," : "") << P(i, t);
        if (S.size()) csv << "," << S(i, t);
      }
      csv << "\n";
    }
  } else {
    const auto labels = m.classify(X);
    const Eigen::VectorXd score = m.score(X);
    csv << m.targets()[0].name << ",score\n";
    for (std::size_t i = 0; i < labels.size(); ++i) csv << labels[i] << "," << score(static_cast<Eigen::Index>(i)) << "\n";
  }
  if (out.empty()) {
    std::cout << csv.str();
  } else {
    const std::string text = csv.str();
    write_file_atomically(out, [&](std::ostream& s) { s << text; });
  }
}

void run_threshold(const std::string& model_path, const std::vector<std::string>& columns, double level, double ratio_max,
                   const std::string& out, bool chart) {
  const auto m = std::make_shared<Model>(Model::load(model_path));
  if (m->task() != Task::regression || m->targets().size() != 1)
    throw MlError("'" + model_path + "': the threshold needs a single-target regression model of Vp(A, f, d/D)");
  const auto names = m->feature_names();
  if (columns.size() != 3) throw MlError("--columns needs three feature names: amplitude, frequency, size ratio");
  std::vector<Eigen::Index> pos;
  for (const auto& c : columns) {
    const auto it = std::find(names.begin(), names.end(), c);
    if (it == names.end()) throw MlError("'" + model_path + "' has no feature '" + c + "'");
    pos.push_back(it - names.begin());
  }
  if (names.size() != 3) throw MlError("'" + model_path + "': expected a model of exactly three features (A, f, d/D)");
  const PercolationVelocity vp = [&](double A, double f, double r) {
    Eigen::MatrixXd x(1, 3);
    x(0, pos[0]) = A, x(0, pos[1]) = f, x(0, pos[2]) = r;
    return m->predict(x)(0, 0);
  };
  ThresholdOptions o;
  o.level = level;
  o.ratio_max = ratio_max;
  const auto As = figure_3_17_amplitudes(), fs = figure_3_17_frequencies();
  const Eigen::MatrixXd th = threshold_matrix(vp, As, fs, o);
  write_threshold_csv(out + ".csv", As, fs, th);
  std::cout << "threshold size ratio (Vp = " << level << ") over the (A, f) matrix of Figure 3-17 -> '" << out << ".csv'\n";
  if (chart) {
    const int rc = write_threshold_contour_script(out + ".gp", out + ".csv", out + ".png", true);
    if (rc != 0) std::cerr << "sievelab: warning: gnuplot failed (exit " << rc << "); the script is '" << out << ".gp'\n";
    else std::cout << "contour chart -> '" << out << ".png'\n";
  }
}
Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<SegmentConditions> parse_segments(const std::vector<std::string>& specs, const std::string& option) {
  std::vector<SegmentConditions> out;
  for (const auto& spec : specs) {
    SegmentConditions c;
    char tail = 0;
    if (std::sscanf(spec.c_str(), "%lf:%lf:%lf%c", &c.amplitude, &c.frequency, &c.inclination, &tail) != 3)
      throw MlError(option + " '" + spec + "': expected A:f:theta (mm:Hz:degrees), e.g. 2:30:11");
    out.push_back(c);
  }
  if (out.empty()) throw MlError(option + ": at least one segment is needed");
  return out;
}

nlohmann::json deck_json(const Eigen::VectorXd& sizes, const DeckResult& r) {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& s : r.segments)
    segs.push_back({{"input", to_json_vector(s.input)}, {"passing", to_json_vector(s.passing)}, {"overflow", to_json_vector(s.overflow)}});
  nlohmann::json j = {{"segments", segs}, {"feed", to_json_vector(r.feed)}, {"underflow", to_json_vector(r.underflow)},
                      {"overflow", to_json_vector(r.overflow)}, {"partition", to_json_vector(r.partition)}, {"clamped", r.clamped}};
  try {
    const CutSizes c = cut_sizes(sizes, r.partition);
    j["d25"] = c.d25, j["d50"] = c.d50, j["d75"] = c.d75, j["ep"] = c.ep;
  } catch (const MlError& e) {
    j["cut_sizes_error"] = e.what();
  }
  return j;
}

struct ProcessOptions {
  std::string model, bottom_model;
  std::vector<double> sizes, feed;
  std::vector<std::string> segments, bottom_segments;
  bool fraction = false;
};

void run_process(const ProcessOptions& o) {
  if (o.sizes.size() != o.feed.size())
    throw MlError("--sizes has " + std::to_string(o.sizes.size()) + " classes but --feed " + std::to_string(o.feed.size()));
  const Eigen::VectorXd d = to_vector(o.sizes), feed = to_vector(o.feed);
  const auto top = parse_segments(o.segments, "--segment");
  const auto fp1 = passing_from_model(std::make_shared<Model>(Model::load(o.model)), o.fraction);
  nlohmann::json out;
  if (o.bottom_model.empty()) {
    out = {{"deck", deck_json(d, run_deck(d, feed, top, fp1))}};
  } else {
    const auto bottom = parse_segments(o.bottom_segments, "--bottom-segment");
    const auto fp2 = passing_from_model(std::make_shared<Model>(Model::load(o.bottom_model)), o.fraction);
    const auto r = run_double_layer(d, feed, top, bottom, fp1, fp2);
    out = {{"top", deck_json(d, r.top)}, {"bottom", deck_json(d, r.bottom)}};
  }
  out["sizes"] = o.sizes;
  out["passing_target"] = o.fraction ? "fraction" : "rate";
  std::cout << out.dump(1) << "\n";
}
}  // namespace

void add_learn_command(CLI::App& app) {
  auto* learn = app.add_subcommand("learn", "machine learning: compare learners, train and use models (thesis ch. 3-6)");
  learn->require_subcommand(1);

  learn->add_subcommand("list", "list the learners of Tables 3-4 / 4-4 / 6-3")->callback(list_learners);

  auto* compare = learn->add_subcommand("compare", "train every applicable learner on 70 % of DATA, score it on 30 %");
  auto co = std::make_shared<CommonOptions>();
  auto only = std::make_shared<std::vector<std::string>>();
  auto fraction = std::make_shared<double>(0.3);
  auto kfold = std::make_shared<int>(0);
  auto out = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  add_data_options(compare, *co);
  compare->add_option("--learners", *only, "only these learner ids (see `learn list`), comma separated")->delimiter(',');
  compare->add_option("--test-fraction", *fraction, "fraction of rows held out for scoring");
  compare->add_option("--kfold", *kfold, "k-fold cross-validation instead of the hold-out split (k >= 2)");
  compare->add_option("--out", *out, "write the table to OUT.csv and OUT.json");
  compare->add_flag("--json", *json, "print one JSON object (per learner: name and metrics) instead of the table");
  compare->callback([=] { run_compare(*co, *only, *fraction, *kfold, *out, *json); });

  auto* train = learn->add_subcommand("train", "train one learner on all rows of DATA and save a model file");
  auto to = std::make_shared<CommonOptions>();
  auto learner = std::make_shared<std::string>();
  auto model_out = std::make_shared<std::string>();
  add_data_options(train, *to);
  train->add_option("--learner", *learner, "learner id (see `learn list`)")->required();
  train->add_option("--out", *model_out, "model file to write (JSON)")->required();
  train->callback([=] { run_train(*to, *learner, *model_out); });

  auto* predict = learn->add_subcommand("predict", "evaluate a model file on the rows of DATA");
  auto model = std::make_shared<std::string>();
  auto data = std::make_shared<std::string>();
  auto pred_out = std::make_shared<std::string>();
  predict->add_option("MODEL", *model, "model file written by `learn train`")->required();
  predict->add_option("DATA", *data, "table holding the model's feature columns")->required();
  predict->add_option("--out", *pred_out, "write predictions as CSV here instead of standard output");
  predict->callback([=] { run_predict(*model, *data, *pred_out); });

  auto* threshold = learn->add_subcommand("threshold", "percolation threshold d/D where a Vp(A, f, d/D) model falls to 0.01");
  auto tmodel = std::make_shared<std::string>();
  auto columns = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"A", "f", "ratio"});
  auto level = std::make_shared<double>(0.01);
  auto ratio_max = std::make_shared<double>(1.0);
  auto tout = std::make_shared<std::string>();
  auto chart = std::make_shared<bool>(false);
  threshold->add_option("MODEL", *tmodel, "Vp model file")->required();
  threshold->add_option("--columns", *columns, "feature names of amplitude, frequency and size ratio")->delimiter(',');
  threshold->add_option("--level", *level, "Vp at the threshold");
  threshold->add_option("--ratio-max", *ratio_max, "largest d/D searched");
  threshold->add_option("--out", *tout, "write OUT.csv (and OUT.gp, OUT.png with --chart)")->required();
  threshold->add_flag("--chart", *chart, "draw the contour chart with gnuplot (pngcairo)");
  threshold->callback([=] { run_threshold(*tmodel, *columns, *level, *ratio_max, *tout, *chart); });

  auto* process = learn->add_subcommand("process", "segment process model (Eq. 4.5-4.8; double layer Eq. 5.5-5.10) from f_p models");
  auto po = std::make_shared<ProcessOptions>();
  process->add_option("MODEL", po->model, "f_p model: features among d1..dK, I1..IK, A, f, theta; one target per class")->required();
  process->add_option("--sizes", po->sizes, "class sizes d_i (mm), comma separated")->required()->delimiter(',');
  process->add_option("--feed", po->feed, "feed rates n_i (1/s) of the first segment, comma separated")->required()->delimiter(',');
  process->add_option("--segment", po->segments, "A:f:theta of each segment, feed end first (repeat the option)")->required();
  process->add_flag("--fraction", po->fraction, "the models predict P_i / I_i (else P_i)");
  process->add_option("--bottom-model", po->bottom_model, "f_p2 of the bottom layer (double-layer screen)");
  process->add_option("--bottom-segment", po->bottom_segments, "A:f:theta of each bottom-layer segment");
  process->callback([=] { run_process(*po); });

  add_learn_active_command(learn);  // learn_active_command.cpp
}
}  // namespace sievelab::cli
