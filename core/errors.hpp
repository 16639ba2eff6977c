#pragma once
#include <stdexcept>
#include <string>

namespace sievelab {

// Bad input: the message names the parameter, the value and what was expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that went wrong: the message names the step, the particle ids and the cause.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sievelab
