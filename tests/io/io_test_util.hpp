#pragma once
// Helpers shared by the I/O tests: a scratch directory and a frame whose every field holds distinct,
// non-round values.
#include "core/io/h5md.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sievelab::test {

// A fresh directory under the system temporary directory, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // Names of the entries in the directory, sorted.
  std::vector<std::string> entries() const;

 private:
  std::string dir_;
};

// n particles with values that exercise every bit (irrational, tiny, huge, negative), step beyond 32 bits,
// an off-origin box and periodic x and z.
ParticleFrame sample_frame(std::size_t n = 4);

void write_text_file(const std::string& path, const std::string& text);
std::string read_text_file(const std::string& path);

}  // namespace sievelab::test
