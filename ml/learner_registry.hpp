#pragma once
// Every learner of Tables 3-4 / 4-4 (regression) and 6-3 (classification) by id, with the thesis' name,
// a factory with MATLAB's presets and the loader of its JSON state.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ml/learner.hpp"

namespace sievelab::ml {

enum class Task { regression, classification };
std::string task_name(Task t);
Task task_from_name(const std::string& name);

struct LearnerInfo {
  std::string id;       // e.g. "gpr_exponential"
  std::string display;  // e.g. "Exponential GPR" (as the thesis tables print it)
};

const std::vector<LearnerInfo>& learners(Task task);
const LearnerInfo& learner_info(Task task, const std::string& id);  // throws listing the known ids

struct LearnerSettings {
  std::uint64_t seed = 1;
  int gpr_restarts = 2;
};

std::unique_ptr<Regressor> make_regressor(const std::string& id, int predictors, const LearnerSettings& s = {});
std::unique_ptr<Classifier> make_classifier(const std::string& id, int predictors, const LearnerSettings& s = {});
std::unique_ptr<Regressor> regressor_from_json(const nlohmann::json& j);
std::unique_ptr<Classifier> classifier_from_json(const nlohmann::json& j);
}  // namespace sievelab::ml
