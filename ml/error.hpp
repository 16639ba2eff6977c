#pragma once
// The one exception type of sievelab_ml: every message names the file, column or key and what was expected.
#include <stdexcept>
#include <string>

namespace sievelab::ml {
class MlError : public std::runtime_error {
 public:
  explicit MlError(const std::string& what) : std::runtime_error(what) {}
};
}  // namespace sievelab::ml
