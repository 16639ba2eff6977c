// Table files: round trip, cache, and errors that name the file and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/superellipse/table_file.hpp"

namespace se = sievelab::superellipse;
namespace fs = std::filesystem;

namespace {
fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sievelab_se_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
se::FourierTableModel small_model() {
  const se::ShapePair pair{se::make_shape(2.5, 2.0), se::make_shape(2.5, 2.0)};
  return se::make_fourier_table(pair, se::build_overlap_database(pair, 24), 0.02);
}
std::string error_of(const std::string& path) {
  try {
    se::load_fourier_table(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Saving and loading reproduces every kept coefficient bit for bit (JSON numbers are written with 17 digits).
TEST(TableFile, RoundTripKeepsEveryTerm) {
  const fs::path dir = scratch_dir("roundtrip");
  const se::FourierTableModel m = small_model();
  const std::string path = (dir / "t.json").string();
  se::save_fourier_table(m, path);
  for (const auto& e : fs::directory_iterator(dir))  // no temporary file left beside it
    EXPECT_EQ(e.path().filename(), "t.json") << e.path();
  const se::FourierTableModel back = se::load_fourier_table(path);
  EXPECT_EQ(back.n, 24);
  EXPECT_DOUBLE_EQ(back.lambda, 0.02);
  EXPECT_DOUBLE_EQ(back.shapes.i.eta, 2.5);
  ASSERT_EQ(back.n1y.terms.size(), m.n1y.terms.size());
  for (std::size_t k = 0; k < m.n1y.terms.size(); ++k) {
    EXPECT_EQ(back.n1y.terms[k].p, m.n1y.terms[k].p);
    EXPECT_DOUBLE_EQ(back.n1y.terms[k].re, m.n1y.terms[k].re);
    EXPECT_DOUBLE_EQ(back.n1y.terms[k].im, m.n1y.terms[k].im);
  }
  EXPECT_EQ(back.total_terms(), m.total_terms());
  fs::remove_all(dir);
}

// The cache builds once and then serves the stored file (checked by altering the stored file's x_max marker).
TEST(TableFile, CacheServesStoredTable) {
  const fs::path dir = scratch_dir("cache");
  const se::ShapePair pair{se::make_shape(2.0, 1.5), se::make_shape(2.0, 1.5)};
  const se::FourierTableModel first = se::load_or_build_fourier_table(dir.string(), pair, 0.05, 24);
  const fs::path file = dir / se::table_cache_name(pair, 0.05, 24);
  ASSERT_TRUE(fs::exists(file));
  nlohmann::json j;
  std::ifstream(file) >> j;
  j["series"]["h_max"]["x_max"] = 123.0;
  std::ofstream(file) << j.dump();
  const se::FourierTableModel second = se::load_or_build_fourier_table(dir.string(), pair, 0.05, 24);
  EXPECT_DOUBLE_EQ(second.h_max.x_max, 123.0);
  EXPECT_EQ(second.total_terms(), first.total_terms());
  fs::remove_all(dir);
}

TEST(TableFile, BadFilesGiveErrorsNamingFileAndKey) {
  const fs::path dir = scratch_dir("bad");
  const std::string path = (dir / "t.json").string();
  se::save_fourier_table(small_model(), path);
  nlohmann::json good;
  std::ifstream(path) >> good;
  auto write = [&](const nlohmann::json& j) { std::ofstream(path) << j.dump(); };

  nlohmann::json j = good;
  j["version"] = 99;
  write(j);
  EXPECT_NE(error_of(path).find("'version'"), std::string::npos) << error_of(path);
  EXPECT_NE(error_of(path).find(path), std::string::npos);

  j = good;
  j["series"].erase("n0y");
  write(j);
  EXPECT_NE(error_of(path).find("series.n0y"), std::string::npos) << error_of(path);

  j = good;
  j["shape_j"]["eta"] = 0.5;
  write(j);
  EXPECT_NE(error_of(path).find("shape_j"), std::string::npos) << error_of(path);

  j = good;
  j["series"]["h_max"]["terms"][0] = {999, 0, 1.0, 0.0};
  write(j);
  EXPECT_NE(error_of(path).find("series.h_max.terms[0]"), std::string::npos) << error_of(path);

  std::ofstream(path) << "{ not json";
  EXPECT_NE(error_of(path).find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of((dir / "missing.json").string()).find("cannot open"), std::string::npos);
  fs::remove_all(dir);
}
