#include "ml/libsvm_learner.hpp"

#include <libsvm/svm.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ml/error.hpp"

namespace sievelab::ml {
namespace {
void quiet(const char*) {}

// svm_node is {int index; double value;}: we store rows as contiguous svm_node arrays.
static_assert(sizeof(svm_node) == 2 * sizeof(double), "svm_node layout");

svm_node* node_at(std::vector<double>& storage, std::size_t k) { return reinterpret_cast<svm_node*>(storage.data()) + k; }

void fill_row(svm_node* dst, const Eigen::RowVectorXd& x) {
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    dst[j].index = static_cast<int>(j) + 1;
    dst[j].value = x(j);
  }
  dst[x.size()].index = -1;
  dst[x.size()].value = 0.0;
}

std::string temp_path() {
  const char* dir = std::getenv("TMPDIR");
  std::string path = std::string(dir ? dir : "/tmp") + "/sievelab-libsvm-XXXXXX";
  const int fd = ::mkstemp(path.data());
  if (fd < 0) throw MlError("cannot create a temporary file for a LIBSVM model in " + std::string(dir ? dir : "/tmp"));
  ::close(fd);
  return path;
}
}  // namespace

double interquartile_range(const Eigen::VectorXd& y) {
  std::vector<double> v(y.data(), y.data() + y.size());
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  auto quantile = [&](double q) {  // MATLAB prctile: sorted value i sits at (i - 0.5) / n
    const double pos = q * n - 0.5;
    if (pos <= 0) return v.front();
    if (pos >= n - 1) return v.back();
    const auto i = static_cast<std::size_t>(std::floor(pos));
    return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
  };
  return quantile(0.75) - quantile(0.25);
}

LibsvmModel::LibsvmModel() = default;
LibsvmModel::~LibsvmModel() { release(); }

void LibsvmModel::release() {
  if (model_ && owned_by_libsvm_) svm_free_and_destroy_model(&model_);
  model_ = nullptr;
  owned_by_libsvm_ = true;
  own_.reset();
}

nlohmann::json LibsvmModel::to_json() const {
  if (!model_) throw MlError("LIBSVM model used before training");
  const svm_model& m = *model_;
  const int k = m.nr_class, l = m.l;
  nlohmann::json sv = nlohmann::json::array(), coef = nlohmann::json::array();
  for (int i = 0; i < l; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (const svm_node* p = m.SV[i]; p->index != -1; ++p) row.push_back({p->index, p->value});
    sv.push_back(row);
  }
  for (int c = 0; c + 1 < k; ++c) coef.push_back(std::vector<double>(m.sv_coef[c], m.sv_coef[c] + l));
  return {{"svm_type", m.param.svm_type}, {"kernel_type", m.param.kernel_type}, {"degree", m.param.degree},
          {"gamma", m.param.gamma}, {"coef0", m.param.coef0}, {"nr_class", k},
          {"rho", std::vector<double>(m.rho, m.rho + k * (k - 1) / 2)},
          {"label", m.label ? std::vector<int>(m.label, m.label + k) : std::vector<int>()},
          {"nSV", m.nSV ? std::vector<int>(m.nSV, m.nSV + k) : std::vector<int>()},
          {"sv_coef", coef}, {"SV", sv}};
}

void LibsvmModel::from_json(const nlohmann::json& j) {
  release();
  own_ = std::make_unique<svm_model>();
  svm_model& m = *own_;
  m.param = svm_parameter{};
  m.param.svm_type = j.at("svm_type").get<int>();
  m.param.kernel_type = j.at("kernel_type").get<int>();
  m.param.degree = j.at("degree").get<int>();
  m.param.gamma = j.at("gamma").get<double>();
  m.param.coef0 = j.at("coef0").get<double>();
  m.nr_class = j.at("nr_class").get<int>();
  const auto& sv = j.at("SV");
  m.l = static_cast<int>(sv.size());
  std::size_t total = 0;
  for (const auto& row : sv) total += row.size() + 1;
  nodes_.assign(2 * total, 0.0);
  sv_rows_.clear();
  std::size_t k = 0;
  for (const auto& row : sv) {
    svm_node* start = node_at(nodes_, k);
    for (std::size_t e = 0; e < row.size(); ++e) {
      start[e].index = row.at(e).at(0).get<int>();
      start[e].value = row.at(e).at(1).get<double>();
    }
    start[row.size()].index = -1;
    sv_rows_.push_back(start);
    k += row.size() + 1;
  }
  coef_rows_.clear();
  for (const auto& c : j.at("sv_coef")) coef_rows_.push_back(c.get<std::vector<double>>());
  coef_ptrs_.clear();
  for (auto& c : coef_rows_) coef_ptrs_.push_back(c.data());
  rho_ = j.at("rho").get<std::vector<double>>();
  label_ = j.at("label").get<std::vector<int>>();
  nsv_ = j.at("nSV").get<std::vector<int>>();
  m.SV = sv_rows_.data();
  m.sv_coef = coef_ptrs_.data();
  m.rho = rho_.data();
  m.label = label_.empty() ? nullptr : label_.data();
  m.nSV = nsv_.empty() ? nullptr : nsv_.data();
  m.probA = nullptr;
  m.probB = nullptr;
  m.sv_indices = nullptr;
  m.free_sv = 0;
  model_ = own_.get();
  owned_by_libsvm_ = false;
}

void LibsvmModel::train(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int svm_type, const SvmOptions& opt,
                        double C, double eps) {
  release();
  svm_set_print_string_function(&quiet);
  const auto n = static_cast<std::size_t>(X.rows());
  const auto d = static_cast<std::size_t>(X.cols());
  nodes_.assign(2 * n * (d + 1), 0.0);
  std::vector<svm_node*> rows(n);
  std::vector<double> targets(y.data(), y.data() + y.size());
  for (std::size_t i = 0; i < n; ++i) {
    rows[i] = node_at(nodes_, i * (d + 1));
    fill_row(rows[i], X.row(static_cast<Eigen::Index>(i)));
  }
  svm_problem prob{};
  prob.l = static_cast<int>(n);
  prob.y = targets.data();
  prob.x = rows.data();
  svm_parameter p{};
  p.svm_type = svm_type;
  p.kernel_type = opt.kernel == SvmKernel::linear ? LINEAR : opt.kernel == SvmKernel::polynomial ? POLY : RBF;
  p.degree = opt.degree;
  p.gamma = opt.gamma > 0 ? opt.gamma : 1.0 / (opt.kernel_scale * opt.kernel_scale);
  p.coef0 = opt.kernel == SvmKernel::polynomial ? 1.0 : 0.0;
  p.cache_size = 100;
  p.eps = opt.tolerance;
  p.C = C;
  p.p = eps;
  p.shrinking = 1;
  p.probability = 0;
  if (const char* err = svm_check_parameter(&prob, &p)) throw MlError(std::string("LIBSVM parameter error: ") + err);
  model_ = svm_train(&prob, &p);
  // svm_train points the support vectors into prob.x rows, i.e. into nodes_ (kept); the row pointer
  // array itself is copied by LIBSVM into model->SV.
}

double LibsvmModel::predict_row(const Eigen::RowVectorXd& x, double* decision) const {
  if (!model_) throw MlError("LIBSVM model used before training");
  std::vector<double> buf(2 * (static_cast<std::size_t>(x.size()) + 1));
  svm_node* row = node_at(buf, 0);
  fill_row(row, x);
  if (decision) {
    const int k = svm_get_nr_class(model_);
    std::vector<double> dec(static_cast<std::size_t>(std::max(1, k * (k - 1) / 2)));
    const double label = svm_predict_values(model_, row, dec.data());
    *decision = dec[0];
    return label;
  }
  return svm_predict(model_, row);
}

std::vector<int> LibsvmModel::labels() const {
  std::vector<int> labels(static_cast<std::size_t>(svm_get_nr_class(model_)));
  svm_get_labels(model_, labels.data());
  return labels;
}

std::string LibsvmModel::save_text() const {
  const std::string path = temp_path();
  const int rc = svm_save_model(path.c_str(), model_);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::remove(path.c_str());
  if (rc != 0) throw MlError("LIBSVM could not save its model");
  return ss.str();
}

void LibsvmModel::load_text(const std::string& text) {
  release();
  const std::string path = temp_path();
  {
    std::ofstream out(path);
    out << text;
  }
  model_ = svm_load_model(path.c_str());
  std::remove(path.c_str());
  if (!model_) throw MlError("model file: the embedded LIBSVM model could not be read");
  nodes_.clear();  // a loaded model owns its support vectors (free_sv = 1)
}

nlohmann::json svm_options_to_json(const SvmOptions& o) {
  return {{"kernel", o.kernel == SvmKernel::linear ? "linear" : o.kernel == SvmKernel::polynomial ? "polynomial" : "gaussian"},
          {"degree", o.degree}, {"kernel_scale", o.kernel_scale}, {"gamma", o.gamma}, {"box", o.box}, {"epsilon", o.epsilon},
          {"tolerance", o.tolerance}, {"preset", o.preset}};
}

SvmOptions svm_options_from_json(const nlohmann::json& j) {
  SvmOptions o;
  const auto k = j.at("kernel").get<std::string>();
  o.kernel = k == "linear" ? SvmKernel::linear : k == "polynomial" ? SvmKernel::polynomial : SvmKernel::gaussian;
  o.degree = j.at("degree").get<int>();
  o.kernel_scale = j.at("kernel_scale").get<double>();
  o.gamma = j.at("gamma").get<double>();
  o.box = j.at("box").get<double>();
  o.epsilon = j.at("epsilon").get<double>();
  o.tolerance = j.at("tolerance").get<double>();
  o.preset = j.at("preset").get<std::string>();
  return o;
}

void SvmRegressor::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const double iqr = interquartile_range(y);
  const double scale = iqr > 0 ? iqr : std::max(1e-12, (y.array() - y.mean()).abs().maxCoeff());
  C_ = opt_.box > 0 ? opt_.box : scale / 1.349;
  eps_ = opt_.epsilon >= 0 ? opt_.epsilon : scale / 13.49;
  model_ = std::make_shared<LibsvmModel>();
  model_->train(X, y, EPSILON_SVR, opt_, C_, eps_);
}

Eigen::VectorXd SvmRegressor::predict(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd out(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) out(i) = model_->predict_row(X.row(i));
  return out;
}

nlohmann::json SvmRegressor::hyperparameters() const {
  auto h = svm_options_to_json(opt_);
  h["box_used"] = C_;
  h["epsilon_used"] = eps_;
  return h;
}

nlohmann::json SvmRegressor::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"options", svm_options_to_json(opt_)},
          {"libsvm_model", model_->to_json()}};
}

std::unique_ptr<SvmRegressor> SvmRegressor::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<SvmRegressor>(svm_options_from_json(j.at("options")));
  m->C_ = j.at("hyperparameters").at("box_used").get<double>();
  m->eps_ = j.at("hyperparameters").at("epsilon_used").get<double>();
  m->model_ = std::make_shared<LibsvmModel>();
  m->model_->from_json(j.at("libsvm_model"));
  return m;
}

void SvmClassifier::fit(const Eigen::MatrixXd& X, const std::vector<int>& labels) {
  C_ = opt_.box > 0 ? opt_.box : 1.0;
  Eigen::VectorXd y(static_cast<Eigen::Index>(labels.size()));
  for (std::size_t i = 0; i < labels.size(); ++i) y(static_cast<Eigen::Index>(i)) = labels[i];
  model_ = std::make_shared<LibsvmModel>();
  model_->train(X, y, C_SVC, opt_, C_, 0.1);
}

std::vector<int> SvmClassifier::predict(const Eigen::MatrixXd& X) const {
  std::vector<int> out(static_cast<std::size_t>(X.rows()));
  for (Eigen::Index i = 0; i < X.rows(); ++i) out[static_cast<std::size_t>(i)] = static_cast<int>(std::lround(model_->predict_row(X.row(i))));
  return out;
}

Eigen::VectorXd SvmClassifier::score(const Eigen::MatrixXd& X) const {
  // binary C-SVC: the decision value is positive for labels()[0]; orient it so larger = larger label
  const auto labels = model_->labels();
  const double sign = labels.size() == 2 && labels[0] < labels[1] ? -1.0 : 1.0;
  Eigen::VectorXd out(X.rows());
  double dec = 0.0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    model_->predict_row(X.row(i), &dec);
    out(i) = sign * dec;
  }
  return out;
}

nlohmann::json SvmClassifier::hyperparameters() const {
  auto h = svm_options_to_json(opt_);
  h["box_used"] = C_;
  return h;
}

nlohmann::json SvmClassifier::to_json() const {
  return {{"kind", kind()}, {"hyperparameters", hyperparameters()}, {"options", svm_options_to_json(opt_)},
          {"libsvm_model", model_->to_json()}};
}

std::unique_ptr<SvmClassifier> SvmClassifier::from_json(const nlohmann::json& j) {
  auto m = std::make_unique<SvmClassifier>(svm_options_from_json(j.at("options")));
  m->C_ = j.at("hyperparameters").at("box_used").get<double>();
  m->model_ = std::make_shared<LibsvmModel>();
  m->model_->from_json(j.at("libsvm_model"));
  return m;
}
}  // namespace sievelab::ml
