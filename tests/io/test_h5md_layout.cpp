// The H5MD layout itself, checked with the HDF5 C API (so a reader other than ours, e.g. h5py or another
// H5MD tool, finds what the H5MD 1.1 specification promises).
#include "core/io/h5md.hpp"
#include "tests/io/io_test_util.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <map>
#include <set>

namespace sievelab {
namespace {

using test::sample_frame;
using test::TempDir;

// The whole of a fixed-length string attribute (one string per element), or a failure.
std::vector<std::string> string_attribute(hid_t obj, const char* name) {
  std::vector<std::string> values;
  if (H5Aexists(obj, name) <= 0) {
    ADD_FAILURE() << "no attribute " << name;
    return values;
  }
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  const hid_t space = H5Aget_space(attr);
  EXPECT_EQ(H5Tget_class(type), H5T_STRING) << name;
  EXPECT_EQ(H5Tis_variable_str(type), 0) << name << " should be fixed-length";
  const std::size_t size = H5Tget_size(type);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<char> packed(n * size);
  EXPECT_GE(H5Aread(attr, type, packed.data()), 0);
  for (std::size_t i = 0; i < n; ++i) values.emplace_back(&packed[i * size], ::strnlen(&packed[i * size], size));
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(attr);
  return values;
}

std::vector<int> int_attribute(hid_t obj, const char* name) {
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << name;
  const hid_t space = H5Aget_space(attr);
  const hid_t type = H5Aget_type(attr);
  EXPECT_TRUE(H5Tequal(type, H5T_STD_I32LE) > 0) << name << " should be int32";
  std::vector<int> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  EXPECT_GE(H5Aread(attr, H5T_NATIVE_INT, values.data()), 0);
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attr);
  return values;
}

std::vector<hsize_t> shape(hid_t dset) {
  const hid_t space = H5Dget_space(dset);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  return dims;
}

bool has_type(hid_t dset, hid_t expected) {
  const hid_t type = H5Dget_type(dset);
  const bool same = H5Tequal(type, expected) > 0;
  H5Tclose(type);
  return same;
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::set<std::string>*>(names)->insert(name);
  return 0;
}

// Checks one time-dependent element: step int64 (1,), time float64 (1,) in "s", value of this shape and unit.
void expect_element(hid_t parent, const std::string& name, const std::vector<hsize_t>& value_shape,
                    hid_t value_type, const std::string& unit, long step) {
  SCOPED_TRACE(name);
  const hid_t group = H5Gopen2(parent, name.c_str(), H5P_DEFAULT);
  ASSERT_GE(group, 0);
  const hid_t step_set = H5Dopen2(group, "step", H5P_DEFAULT);
  ASSERT_GE(step_set, 0);
  EXPECT_TRUE(has_type(step_set, H5T_STD_I64LE));
  EXPECT_EQ(shape(step_set), std::vector<hsize_t>{1});
  long long stored_step = 0;
  H5Dread(step_set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, &stored_step);
  EXPECT_EQ(stored_step, step);
  H5Dclose(step_set);
  const hid_t time = H5Dopen2(group, "time", H5P_DEFAULT);
  ASSERT_GE(time, 0);
  EXPECT_TRUE(has_type(time, H5T_IEEE_F64LE));
  EXPECT_EQ(shape(time), std::vector<hsize_t>{1});
  EXPECT_EQ(string_attribute(time, "unit"), std::vector<std::string>{"s"});
  H5Dclose(time);
  const hid_t value = H5Dopen2(group, "value", H5P_DEFAULT);
  ASSERT_GE(value, 0);
  EXPECT_TRUE(has_type(value, value_type));
  EXPECT_EQ(shape(value), value_shape);
  EXPECT_EQ(string_attribute(value, "unit"), std::vector<std::string>{unit});
  H5Dclose(value);
  H5Gclose(group);
}

class H5mdLayout : public testing::Test {
 protected:
  void open(const ParticleFrame& frame) {
    H5mdMeta meta;
    meta.author = "Ada Lovelace";
    meta.creator_version = "0.1.0";
    meta.scene = "sieve_2d_vibrated";
    write_h5md_frame(tmp_.path("f.h5"), frame, meta);
    file_ = H5Fopen(tmp_.path("f.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
  }
  TempDir tmp_;
  hid_t file_ = -1;
};

TEST_F(H5mdLayout, H5mdGroupAndParameters) {
  open(sample_frame());
  const hid_t h5md = H5Gopen2(file_, "/h5md", H5P_DEFAULT);
  ASSERT_GE(h5md, 0);
  EXPECT_EQ(int_attribute(h5md, "version"), (std::vector<int>{1, 1}));
  H5Gclose(h5md);
  const hid_t author = H5Gopen2(file_, "/h5md/author", H5P_DEFAULT);
  EXPECT_EQ(string_attribute(author, "name"), std::vector<std::string>{"Ada Lovelace"});
  H5Gclose(author);
  const hid_t creator = H5Gopen2(file_, "/h5md/creator", H5P_DEFAULT);
  EXPECT_EQ(string_attribute(creator, "name"), std::vector<std::string>{"sievelab"});
  EXPECT_EQ(string_attribute(creator, "version"), std::vector<std::string>{"0.1.0"});
  H5Gclose(creator);
  const hid_t units = H5Gopen2(file_, "/h5md/modules/units", H5P_DEFAULT);
  EXPECT_EQ(int_attribute(units, "version"), (std::vector<int>{1, 0}));
  EXPECT_EQ(string_attribute(units, "system"), std::vector<std::string>{"SI"});
  H5Gclose(units);
  const hid_t parameters = H5Gopen2(file_, "/parameters", H5P_DEFAULT);
  EXPECT_EQ(string_attribute(parameters, "scene"), std::vector<std::string>{"sieve_2d_vibrated"});
  H5Gclose(parameters);
}

TEST_F(H5mdLayout, EveryElementHasStepTimeAndValueWithUnit) {
  const ParticleFrame frame = sample_frame(6);
  open(frame);
  const hid_t all = H5Gopen2(file_, "/particles/all", H5P_DEFAULT);
  ASSERT_GE(all, 0);
  const std::map<std::string, std::string> vectors = {
      {"position", "m"}, {"velocity", "m s-1"}, {"angular_velocity", "s-1"}, {"force", "N"}};
  const std::map<std::string, std::pair<hid_t, std::string>> scalars = {{"radius", {H5T_IEEE_F64LE, "m"}},
                                                                        {"id", {H5T_STD_I32LE, ""}},
                                                                        {"class_id", {H5T_STD_I32LE, ""}},
                                                                        {"scene_id", {H5T_STD_I32LE, ""}}};
  std::set<std::string> names;
  H5Literate(all, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_name, &names);
  std::set<std::string> expected = {"box"};
  for (const auto& [name, unit] : vectors) {
    expected.insert(name);
    expect_element(all, name, {1, 6, 3}, H5T_IEEE_F64LE, unit, frame.step);
  }
  for (const auto& [name, type_unit] : scalars) {
    expected.insert(name);
    expect_element(all, name, {1, 6}, type_unit.first, type_unit.second, frame.step);
  }
  EXPECT_EQ(names, expected);
  H5Gclose(all);
}

TEST_F(H5mdLayout, Box) {
  const ParticleFrame frame = sample_frame();
  open(frame);
  const hid_t box = H5Gopen2(file_, "/particles/all/box", H5P_DEFAULT);
  ASSERT_GE(box, 0);
  EXPECT_EQ(int_attribute(box, "dimension"), std::vector<int>{3});
  EXPECT_EQ(string_attribute(box, "boundary"), (std::vector<std::string>{"periodic", "none", "periodic"}));
  expect_element(box, "edges", {1, 3}, H5T_IEEE_F64LE, "m", frame.step);
  double edges[3] = {};
  const hid_t value = H5Dopen2(box, "edges/value", H5P_DEFAULT);
  H5Dread(value, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, edges);
  H5Dclose(value);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(edges[a], frame.box_hi[a] - frame.box_lo[a]);
  EXPECT_GT(H5Aexists(box, "box_lo"), 0);
  EXPECT_GT(H5Aexists(box, "box_hi"), 0);
  H5Gclose(box);
}

TEST_F(H5mdLayout, OptionalVectorsAbsentWhenEmpty) {
  ParticleFrame frame = sample_frame();
  frame.velocity.clear();
  frame.force.clear();
  open(frame);
  EXPECT_EQ(H5Lexists(file_, "/particles/all/velocity", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file_, "/particles/all/angular_velocity", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(file_, "/particles/all/force", H5P_DEFAULT), 0);
}

TEST_F(H5mdLayout, ZeroParticlesGiveEmptyDatasets) {
  open(sample_frame(0));
  const hid_t all = H5Gopen2(file_, "/particles/all", H5P_DEFAULT);
  ASSERT_GE(all, 0);
  expect_element(all, "position", {1, 0, 3}, H5T_IEEE_F64LE, "m", 12345678901L);
  expect_element(all, "id", {1, 0}, H5T_STD_I32LE, "", 12345678901L);
  H5Gclose(all);
}

TEST_F(H5mdLayout, LargeFramesAreChunkedAndDeflated) {
  open(sample_frame(40000));
  const hid_t value = H5Dopen2(file_, "/particles/all/position/value", H5P_DEFAULT);
  ASSERT_GE(value, 0);
  const hid_t dcpl = H5Dget_create_plist(value);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  bool deflated = false;
  for (int i = 0; i < H5Pget_nfilters(dcpl); ++i) {
    unsigned flags = 0;
    std::size_t n_values = 0;
    deflated |= H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &n_values, nullptr, 0, nullptr, nullptr) ==
                H5Z_FILTER_DEFLATE;
  }
  EXPECT_TRUE(deflated);
  H5Pclose(dcpl);
  H5Dclose(value);
}

TEST_F(H5mdLayout, SmallFramesAreContiguous) {
  open(sample_frame(10));
  const hid_t value = H5Dopen2(file_, "/particles/all/position/value", H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(value);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CONTIGUOUS);
  H5Pclose(dcpl);
  H5Dclose(value);
}

}  // namespace
}  // namespace sievelab
