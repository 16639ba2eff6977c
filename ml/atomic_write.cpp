#include "ml/atomic_write.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "ml/error.hpp"

namespace sievelab::ml {
namespace {
std::string temporary_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

void commit(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw MlError("cannot rename '" + tmp + "' to '" + path + "'");
  }
}
}  // namespace

void write_path_atomically(const std::string& path, const std::function<void(const std::string&)>& writer) {
  const std::string tmp = temporary_name(path);
  try {
    writer(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  commit(tmp, path);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  write_path_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw MlError("cannot open '" + tmp + "' for writing (for '" + path + "')");
    out.precision(17);
    writer(out);
    out.flush();
    if (!out) throw MlError("write to '" + tmp + "' failed (for '" + path + "')");
  });
}
}  // namespace sievelab::ml
