#pragma once
// A thin typed layer over the HDF5 C API for core/io/h5md.cpp: identifiers that close themselves, HDF5's
// error printing switched off, and whole-object reads and writes of attributes and datasets. Every failure
// throws hdf5::Error saying what was being done, followed by HDF5's own innermost message.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sievelab::hdf5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// While alive, HDF5 prints nothing on failure (failures come back as exceptions); restores the old handler.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Owns one HDF5 identifier and releases it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = H5I_INVALID_HID; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  // Closes now and throws if HDF5 reports a failure (for a file, the final flush to disk happens here).
  void close();

 private:
  hid_t id_;
  Closer closer_;
};

// Files in HDF5 file format version 2 (the 1.8 format H5MD recommends). create_file truncates.
Handle create_file(const std::string& path);
Handle open_file_readonly(const std::string& path);

Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);
Handle open_dataset(hid_t loc, const std::string& name);
// Whether every link along the '/'-separated path exists (H5Lexists checks only the last one).
bool exists(hid_t loc, const std::string& path);
bool has_attribute(hid_t obj, const std::string& name);

// Attributes: fixed-length, NUL-terminated strings (a scalar for one string, 1-D for several), int32 and
// float64 1-D arrays, and a scalar int32.
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value,
                            H5T_cset_t cset = H5T_CSET_UTF8);
void write_string_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values);
void write_int_attribute(hid_t obj, const std::string& name, int value);
void write_int_attribute(hid_t obj, const std::string& name, const std::vector<int>& values);
void write_double_attribute(hid_t obj, const std::string& name, const std::vector<double>& values);

// Reads every element of an attribute (a scalar gives one). Strings may be fixed- or variable-length.
std::vector<std::string> read_string_attribute(hid_t obj, const std::string& name);
std::vector<int> read_int_attribute(hid_t obj, const std::string& name);
std::vector<double> read_double_attribute(hid_t obj, const std::string& name);

// Creates dataset `name` of this shape (float64, int32 or int64 little-endian in the file) and writes all
// of `data` (row-major; may be null when the shape holds no elements). A non-empty `chunk` makes the
// dataset chunked, shuffled and deflated at level 1. Returns the open dataset, e.g. to attach attributes.
Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape, const double* data,
                     const std::vector<hsize_t>& chunk = {});
Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape, const int* data,
                     const std::vector<hsize_t>& chunk = {});
Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                     const std::int64_t* data, const std::vector<hsize_t>& chunk = {});

// The dimensions of a dataset, and all of its elements converted to the memory type of `out`, which must
// have room for the product of the dimensions.
std::vector<hsize_t> dataset_shape(hid_t dset);
void read_dataset(hid_t dset, double* out);
void read_dataset(hid_t dset, int* out);
void read_dataset(hid_t dset, std::int64_t* out);

// The path of an open object inside its file, for messages.
std::string name_of(hid_t obj);

}  // namespace sievelab::hdf5
