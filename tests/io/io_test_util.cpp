#include "tests/io/io_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sievelab::test {

TempDir::TempDir() {
  std::string name = (std::filesystem::temp_directory_path() / "sievelab_io_XXXXXX").string();
  if (!::mkdtemp(name.data())) throw std::runtime_error("mkdtemp failed for " + name);
  dir_ = name;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

ParticleFrame sample_frame(std::size_t n) {
  ParticleFrame f;
  f.step = 12345678901L;
  f.time = 0.1 + 0.2;
  f.box_lo = {-0.1, 1.0 / 3.0, -2.5e-3};
  f.box_hi = {0.3, 2.0 / 3.0, 7.1};
  f.periodic = {true, false, true};
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) + 1.0;
    f.position.push_back({std::sin(x) * 0.1, std::sqrt(x) / 3.0, -std::exp(-x)});
    f.velocity.push_back({1e-310 * x, -std::cos(x), 1.0 / x});
    f.omega.push_back({std::log(x + 0.5) * 1e3, -1.7976931348623157e308, std::tan(x)});
    f.force.push_back({std::acos(-1.0) * x, -std::exp(1.0) / x, 6.02214076e23});
    f.radius.push_back(1e-3 * (1.0 + x / 7.0));
    f.id.push_back(1000000 + static_cast<int>(i) * 7);
    f.class_id.push_back(static_cast<int>(i % 3));
    f.scene_id.push_back(-static_cast<int>(i) - 1);
  }
  return f;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace sievelab::test
