// H5MD snapshots are written atomically: a temporary file in the same directory, then rename(2).
#include "core/io/h5md.hpp"
#include "tests/io/io_test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace sievelab {
namespace {

using test::sample_frame;
using test::TempDir;

TEST(H5mdAtomic, NoTemporaryFileRemains) {
  TempDir tmp;
  write_h5md_frame(tmp.path("a.h5"), sample_frame(), H5mdMeta{});
  write_h5md_frame(tmp.path("b.h5"), sample_frame(0), H5mdMeta{});
  EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"a.h5", "b.h5"}));
}

TEST(H5mdAtomic, MissingDirectoryThrowsAndLeavesNothing) {
  TempDir tmp;
  const std::string path = tmp.path("missing/f.h5");
  try {
    write_h5md_frame(path, sample_frame(), H5mdMeta{});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(tmp.entries().empty());
}

TEST(H5mdAtomic, ExistingFileIsReplacedWhole) {
  TempDir tmp;
  const std::string path = tmp.path("f.h5");
  write_h5md_frame(path, sample_frame(20000), H5mdMeta{});
  const auto big_size = std::filesystem::file_size(path);
  const ParticleFrame small = sample_frame(2);
  write_h5md_frame(path, small, H5mdMeta{});
  EXPECT_LT(std::filesystem::file_size(path), big_size / 4);
  EXPECT_EQ(read_h5md_frame(path).position, small.position);
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"f.h5"});
}

TEST(H5mdAtomic, ExistingNonHdf5FileIsReplaced) {
  TempDir tmp;
  const std::string path = tmp.path("f.h5");
  test::write_text_file(path, "not an HDF5 file, and longer than nothing\n");
  write_h5md_frame(path, sample_frame(3), H5mdMeta{});
  EXPECT_EQ(read_h5md_frame(path).size(), 3u);
}

TEST(H5mdAtomic, FailedRenameLeavesNoTemporaryFile) {
  // A directory at the final path: the temporary file is complete, but rename(2) onto it fails.
  TempDir tmp;
  const std::string path = tmp.path("f.h5");
  std::filesystem::create_directory(path);
  try {
    write_h5md_frame(path, sample_frame(), H5mdMeta{});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"f.h5"});
  EXPECT_TRUE(std::filesystem::is_directory(path));
}

}  // namespace
}  // namespace sievelab
