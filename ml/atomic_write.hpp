#pragma once
// Atomic file output: write to "<path>.tmp.<pid>" in the same directory, then rename over <path>.
// A crash or an exception thrown by the writer leaves no half-written file under the final name.
#include <functional>
#include <ostream>
#include <string>

namespace sievelab::ml {
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer);
// For writers that need a file name (HDF5, LIBSVM): `writer` receives the temporary name.
void write_path_atomically(const std::string& path, const std::function<void(const std::string&)>& writer);
}  // namespace sievelab::ml
