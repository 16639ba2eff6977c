#pragma once
// Atomic file writes: the content goes to a temporary name in the same directory, then rename(2) moves it
// into place, so a killed run never leaves a half-written file under the final name.
#include <string>

namespace sievelab {

void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace sievelab
