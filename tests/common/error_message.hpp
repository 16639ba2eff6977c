#pragma once
// The message of the exception of type E that `f` throws, or a marker when it throws none (tests compare
// error messages: every input error must name the file, line, key or value it is about).
#include <string>

#include "core/errors.hpp"

namespace sievelab::test {

template <class E = InputError, class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace sievelab::test
