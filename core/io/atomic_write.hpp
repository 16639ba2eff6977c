#pragma once
// Atomic file writes: the content goes to a temporary name in the same directory, then rename(2) moves it
// into place, so a killed run never leaves a half-written file under the final name.
#include <functional>
#include <string>

namespace sievelab {

// `write(tmp)` creates the file at the temporary path it is given (for libraries that write to a path,
// such as HDF5); then it is renamed onto `path`. When `write` throws or the rename fails, the temporary
// file is removed and the error propagates (a rename failure as std::runtime_error naming both paths).
void write_path_atomic(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace sievelab
