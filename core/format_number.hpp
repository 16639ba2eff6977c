#pragma once
// A number as it appears in error messages and CSV files: up to `digits` significant digits.
#include <sstream>
#include <string>

namespace sievelab {

inline std::string format_number(double v, int digits = 10) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace sievelab
