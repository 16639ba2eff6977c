#include "ml/model_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "ml/atomic_write.hpp"
#include "ml/error.hpp"

namespace sievelab::ml {

std::vector<int> labels_from_column(const Eigen::VectorXd& column, const std::string& name) {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < column.size(); ++i) {
    const double v = column(i);
    if (v != std::round(v) || std::abs(v) > 1e9)
      throw MlError("classification target '" + name + "' row " + std::to_string(i) + ": value " + std::to_string(v) +
                    " is not an integer class label");
    out.push_back(static_cast<int>(std::lround(v)));
  }
  return out;
}

Model Model::train(Task task, const std::string& learner, const Table& table, const std::vector<std::string>& features,
                   const std::vector<std::string>& targets, const LearnerSettings& settings) {
  if (features.empty()) throw MlError("no features given");
  if (targets.empty()) throw MlError("no targets given");
  if (task == Task::classification && targets.size() != 1) throw MlError("classification takes exactly one target column");
  learner_info(task, learner);
  Model m;
  m.task_ = task;
  m.learner_ = learner;
  const Eigen::MatrixXd X = table.select(features);
  const Eigen::MatrixXd Y = table.select(targets);
  if (X.rows() < 3) throw MlError("'" + table.source + "': " + std::to_string(X.rows()) + " rows, need at least 3 to train");
  const auto fu = table.units_of(features);
  for (std::size_t j = 0; j < features.size(); ++j)
    m.features_.push_back({features[j], fu[j], X.col(static_cast<Eigen::Index>(j)).minCoeff(), X.col(static_cast<Eigen::Index>(j)).maxCoeff()});
  const auto tu = table.units_of(targets);
  for (std::size_t j = 0; j < targets.size(); ++j) m.targets_.push_back({targets[j], tu[j]});
  m.standardizer_ = Standardizer::fit(X);
  const Eigen::MatrixXd Z = m.standardizer_.apply(X);
  const int P = static_cast<int>(features.size());
  if (task == Task::regression) {
    for (Eigen::Index t = 0; t < Y.cols(); ++t) {
      auto r = make_regressor(learner, P, settings);
      r->fit(Z, Y.col(t));
      m.regressors_.push_back(std::move(r));
    }
  } else {
    m.classifier_ = make_classifier(learner, P, settings);
    m.classifier_->fit(Z, labels_from_column(Y.col(0), targets[0]));
  }
  return m;
}

nlohmann::json Model::to_json() const {
  nlohmann::json feats = nlohmann::json::array(), targs = nlohmann::json::array(), outs = nlohmann::json::array();
  for (const auto& f : features_) feats.push_back({{"name", f.name}, {"unit", f.unit}, {"min", f.min}, {"max", f.max}});
  for (const auto& t : targets_) targs.push_back({{"name", t.name}, {"unit", t.unit}});
  nlohmann::json hyper = nlohmann::json::array();
  if (task_ == Task::regression)
    for (const auto& r : regressors_) outs.push_back(r->to_json()), hyper.push_back(r->hyperparameters());
  else
    outs.push_back(classifier_->to_json()), hyper.push_back(classifier_->hyperparameters());
  return {{"format", "sievelab-model"},
          {"version", kModelFileVersion},
          {"task", task_name(task_)},
          {"learner", learner_},
          {"learner_name", learner_info(task_, learner_).display},
          {"hyperparameters", hyper},
          {"features", feats},
          {"targets", targs},
          {"standardizer", standardizer_.to_json()},
          {"outputs", outs}};
}

Model Model::from_json(const nlohmann::json& j, const std::string& source) {
  try {
    if (!j.is_object() || j.value("format", "") != "sievelab-model")
      throw MlError("'" + source + "' is not a sievelab model file (key \"format\" must be \"sievelab-model\")");
    const int version = j.at("version").get<int>();
    if (version != kModelFileVersion)
      throw MlError("'" + source + "': model file version " + std::to_string(version) + ", this sievelab reads version " +
                    std::to_string(kModelFileVersion));
    Model m;
    m.task_ = task_from_name(j.at("task").get<std::string>());
    m.learner_ = j.at("learner").get<std::string>();
    learner_info(m.task_, m.learner_);
    for (const auto& f : j.at("features"))
      m.features_.push_back({f.at("name").get<std::string>(), f.at("unit").get<std::string>(), f.at("min").get<double>(), f.at("max").get<double>()});
    for (const auto& t : j.at("targets")) m.targets_.push_back({t.at("name").get<std::string>(), t.at("unit").get<std::string>()});
    m.standardizer_ = Standardizer::from_json(j.at("standardizer"));
    if (m.standardizer_.mean.size() != static_cast<Eigen::Index>(m.features_.size()))
      throw MlError("'" + source + "': standardizer length differs from the number of features");
    for (const auto& o : j.at("outputs")) {
      if (m.task_ == Task::regression) m.regressors_.push_back(regressor_from_json(o));
      else m.classifier_ = classifier_from_json(o);
    }
    if (m.task_ == Task::regression && m.regressors_.size() != m.targets_.size())
      throw MlError("'" + source + "': " + std::to_string(m.regressors_.size()) + " outputs for " + std::to_string(m.targets_.size()) + " targets");
    if (m.task_ == Task::classification && !m.classifier_) throw MlError("'" + source + "': no classifier in \"outputs\"");
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw MlError("'" + source + "': malformed model file (" + std::string(e.what()) + ")");
  }
}

Model Model::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MlError("cannot open model file '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw MlError("'" + path + "' is not valid JSON (" + std::string(e.what()) + ")");
  }
  return from_json(j, path);
}

void Model::save(const std::string& path) const {
  const std::string text = to_json().dump(1);
  write_file_atomically(path, [&](std::ostream& out) { out << text << "\n"; });
}

std::vector<std::string> Model::feature_names() const {
  std::vector<std::string> n;
  for (const auto& f : features_) n.push_back(f.name);
  return n;
}

Eigen::MatrixXd Model::predict(const Eigen::MatrixXd& X) const {
  if (task_ != Task::regression) throw MlError("predict: this is a classification model; use classify");
  const Eigen::MatrixXd Z = standardizer_.apply(X);
  Eigen::MatrixXd out(X.rows(), static_cast<Eigen::Index>(regressors_.size()));
  for (std::size_t t = 0; t < regressors_.size(); ++t) out.col(static_cast<Eigen::Index>(t)) = regressors_[t]->predict(Z);
  return out;
}

Eigen::MatrixXd Model::predict_std(const Eigen::MatrixXd& X) const {
  if (task_ != Task::regression) return {};
  const Eigen::MatrixXd Z = standardizer_.apply(X);
  Eigen::MatrixXd out(X.rows(), static_cast<Eigen::Index>(regressors_.size()));
  for (std::size_t t = 0; t < regressors_.size(); ++t) {
    const Eigen::VectorXd v = regressors_[t]->predict_variance(Z);
    if (v.size() == 0) return {};
    out.col(static_cast<Eigen::Index>(t)) = v.cwiseSqrt();
  }
  return out;
}

std::vector<int> Model::classify(const Eigen::MatrixXd& X) const {
  if (task_ != Task::classification) throw MlError("classify: this is a regression model; use predict");
  return classifier_->predict(standardizer_.apply(X));
}

Eigen::VectorXd Model::score(const Eigen::MatrixXd& X) const {
  if (task_ != Task::classification) throw MlError("score: this is a regression model");
  return classifier_->score(standardizer_.apply(X));
}

std::vector<std::string> Model::range_warnings(const Eigen::MatrixXd& X) const {
  std::vector<std::string> w;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (std::size_t j = 0; j < features_.size(); ++j) {
      const double v = X(i, static_cast<Eigen::Index>(j));
      const auto& f = features_[j];
      if (v < f.min || v > f.max) {
        std::ostringstream s;
        s << "row " << i << ": " << f.name << " = " << v << (f.unit.empty() ? "" : " " + f.unit)
          << " lies outside the training range [" << f.min << ", " << f.max << "]";
        w.push_back(s.str());
      }
    }
  return w;
}
}  // namespace sievelab::ml
