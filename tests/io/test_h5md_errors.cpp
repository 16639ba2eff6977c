// Reading files that are not sievelab H5MD snapshots: one InputError naming the path and the problem, and
// nothing printed by HDF5 itself.
#include "core/errors.hpp"
#include "core/io/h5md.hpp"
#include "tests/io/io_test_util.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <functional>

namespace sievelab {
namespace {

using test::sample_frame;
using test::TempDir;

// Reads `path` expecting an InputError whose message contains the path and `problem`; HDF5 must print nothing.
void expect_input_error(const std::string& path, const std::string& problem) {
  testing::internal::CaptureStderr();
  try {
    read_h5md_frame(path);
    ADD_FAILURE() << "no exception reading " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'" + path + "'"), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// Writes a valid snapshot, then changes it with the HDF5 C API.
void write_and_modify(const std::string& path, const std::function<void(hid_t file)>& modify) {
  write_h5md_frame(path, sample_frame(4), H5mdMeta{});
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  modify(file);
  ASSERT_GE(H5Fclose(file), 0);
}

TEST(H5mdErrors, MissingFile) {
  TempDir tmp;
  expect_input_error(tmp.path("nothing.h5"), "does not exist");
}

TEST(H5mdErrors, NotAnHdf5File) {
  TempDir tmp;
  test::write_text_file(tmp.path("text.h5"), "step,x,y,z\n0,1,2,3\n");
  expect_input_error(tmp.path("text.h5"), "not an HDF5 file");
}

TEST(H5mdErrors, HdfFileWithoutH5mdGroup) {
  TempDir tmp;
  const hid_t file = H5Fcreate(tmp.path("plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Fclose(file), 0);
  expect_input_error(tmp.path("plain.h5"), "/h5md");
}

TEST(H5mdErrors, HdfFileWithoutParticlesAll) {
  TempDir tmp;
  write_and_modify(tmp.path("f.h5"), [](hid_t file) { ASSERT_GE(H5Ldelete(file, "/particles/all", H5P_DEFAULT), 0); });
  expect_input_error(tmp.path("f.h5"), "/particles/all");
}

TEST(H5mdErrors, MissingRequiredElement) {
  TempDir tmp;
  write_and_modify(tmp.path("f.h5"),
                   [](hid_t file) { ASSERT_GE(H5Ldelete(file, "/particles/all/class_id", H5P_DEFAULT), 0); });
  expect_input_error(tmp.path("f.h5"), "/particles/all/class_id/value");
}

TEST(H5mdErrors, ParticleCountsDisagree) {
  TempDir tmp;
  write_and_modify(tmp.path("f.h5"), [](hid_t file) {
    ASSERT_GE(H5Ldelete(file, "/particles/all/radius/value", H5P_DEFAULT), 0);
    const hsize_t dims[2] = {1, 5};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t dset = H5Dcreate2(file, "/particles/all/radius/value", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(dset, 0);
    H5Dclose(dset);
    H5Sclose(space);
  });
  expect_input_error(tmp.path("f.h5"), "/particles/all/radius/value has shape (1,5), expected (1,4)");
}

TEST(H5mdErrors, BadBoundaryString) {
  TempDir tmp;
  write_and_modify(tmp.path("f.h5"), [](hid_t file) {
    const hid_t box = H5Gopen2(file, "/particles/all/box", H5P_DEFAULT);
    ASSERT_GE(H5Adelete(box, "boundary"), 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 9);
    const hsize_t dims[1] = {3};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t attr = H5Acreate2(box, "boundary", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char values[3][9] = {"periodic", "none", "wrapped"};
    ASSERT_GE(H5Awrite(attr, type, values), 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Gclose(box);
  });
  expect_input_error(tmp.path("f.h5"), "'wrapped'");
}

TEST(H5mdErrors, VersionOfTheWrongType) {
  // HDF5 itself fails here (no conversion from string to int), and must stay quiet about it.
  TempDir tmp;
  write_and_modify(tmp.path("f.h5"), [](hid_t file) {
    const hid_t h5md = H5Gopen2(file, "/h5md", H5P_DEFAULT);
    ASSERT_GE(H5Adelete(h5md, "version"), 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 4);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(h5md, "version", type, space, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(attr, type, "1.1"), 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Gclose(h5md);
  });
  expect_input_error(tmp.path("f.h5"), "attribute 'version' of /h5md");
}

TEST(H5mdErrors, WriteFailurePrintsNothing) {
  TempDir tmp;
  testing::internal::CaptureStderr();
  EXPECT_THROW(write_h5md_frame(tmp.path("missing/f.h5"), sample_frame(), H5mdMeta{}), std::runtime_error);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace sievelab
