#include "core/io/hdf5_util.hpp"

#include <algorithm>
#include <cstring>

namespace sievelab::hdf5 {
namespace {

static_assert(sizeof(int) == 4, "int datasets are stored as int32");

// Walk callback keeping the description of the innermost entry (index 0 when walking upward).
herr_t keep_innermost(unsigned n, const H5E_error2_t* entry, void* out) {
  if (n == 0 && entry->desc) *static_cast<std::string*>(out) = entry->desc;
  return 0;
}

// Throws Error("<what> (HDF5: <innermost message>)"). Call it right after the failing HDF5 call, with the
// message built beforehand: most HDF5 calls (H5Iget_name too) clear the error stack.
[[noreturn]] void fail(const std::string& what) {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &detail);
  throw Error(detail.empty() ? what : what + " (HDF5: " + detail + ")");
}

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

std::string attribute_label(hid_t obj, const std::string& name) {
  return "attribute '" + name + "' of " + name_of(obj);
}

std::string link_label(hid_t loc, const std::string& name) {
  const std::string parent = name_of(loc);
  return (parent == "/" ? "/" : parent + "/") + name;
}

Handle scalar_or_simple_space(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return Handle(check_id(H5Screate(H5S_SCALAR), "cannot create a dataspace"), H5Sclose);
  return Handle(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                         "cannot create a dataspace"),
                H5Sclose);
}

Handle string_type(std::size_t size, H5T_cset_t cset) {
  Handle type(check_id(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
  check(H5Tset_size(type.get(), size), "cannot size a string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "cannot set string padding");
  check(H5Tset_cset(type.get(), cset), "cannot set a string character set");
  return type;
}

// Creates attribute `name` with this file type and shape (empty dims: scalar) and writes `data`.
void write_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t memory_type,
                     const std::vector<hsize_t>& dims, const void* data) {
  const std::string label = attribute_label(obj, name);
  const Handle space = scalar_or_simple_space(dims);
  const Handle attr(check_id(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                             "cannot create " + label),
                    H5Aclose);
  check(H5Awrite(attr.get(), memory_type, data), "cannot write " + label);
}

Handle open_attribute(hid_t obj, const std::string& name) {
  const std::string label = attribute_label(obj, name);
  if (!has_attribute(obj, name)) throw Error("missing " + label);
  return Handle(check_id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "cannot open " + label), H5Aclose);
}

std::size_t attribute_size(hid_t attr) {
  const Handle space(check_id(H5Aget_space(attr), "cannot get an attribute's dataspace"), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail("cannot count an attribute's elements");
  return static_cast<std::size_t>(n);
}

template <class T>
std::vector<T> read_numeric_attribute(hid_t obj, const std::string& name, hid_t memory_type) {
  const std::string label = attribute_label(obj, name);
  const Handle attr = open_attribute(obj, name);
  std::vector<T> values(attribute_size(attr.get()));
  check(H5Aread(attr.get(), memory_type, values.data()), "cannot read " + label + " as numbers");
  return values;
}

hsize_t element_count(const std::vector<hsize_t>& shape) {
  hsize_t n = 1;
  for (const hsize_t d : shape) n *= d;
  return n;
}

Handle write_dataset_typed(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                           hid_t file_type, hid_t memory_type, const void* data, const std::vector<hsize_t>& chunk) {
  const std::string label = "dataset " + link_label(loc, name);
  const Handle space = scalar_or_simple_space(shape);
  const Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "cannot create a property list"), H5Pclose);
  if (!chunk.empty()) {
    check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), "cannot chunk " + label);
    check(H5Pset_shuffle(dcpl.get()), "cannot shuffle " + label);
    check(H5Pset_deflate(dcpl.get(), 1), "cannot deflate " + label);
  }
  Handle dset(check_id(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                       "cannot create " + label),
              H5Dclose);
  if (element_count(shape) > 0)
    check(H5Dwrite(dset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot write " + label);
  return dset;
}

void read_dataset_typed(hid_t dset, hid_t memory_type, void* out) {
  if (element_count(dataset_shape(dset)) == 0) return;
  const std::string label = "cannot read dataset " + name_of(dset) + " as numbers";
  check(H5Dread(dset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out), label);
}

// File access properties: file locks are skipped where the file system has none (NFS, Lustre) instead of
// failing, and new files get HDF5 file format version 2 (readable by HDF5 1.8 and later).
Handle file_access(bool creating) {
  Handle fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "cannot create a property list"), H5Pclose);
  if (creating)
    check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "cannot set the file format version");
#if H5_VERSION_GE(1, 10, 7)
  check(H5Pset_file_locking(fapl.get(), true, true), "cannot set file locking");
#endif
  return fapl;
}

}  // namespace

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

void Handle::close() {
  const std::string label = "cannot close " + (H5Iget_type(id_) == H5I_FILE ? "the file" : name_of(id_));
  const hid_t id = id_;
  id_ = H5I_INVALID_HID;
  check(closer_(id), label);
}

Handle create_file(const std::string& path) {
  const Handle fapl = file_access(true);
  return Handle(check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "cannot create the file"),
                H5Fclose);
}

Handle open_file_readonly(const std::string& path) {
  const Handle fapl = file_access(false);
  return Handle(check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), "cannot open the file"), H5Fclose);
}

Handle create_group(hid_t loc, const std::string& name) {
  const std::string label = "cannot create group " + link_label(loc, name);
  return Handle(check_id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), label), H5Gclose);
}

Handle open_group(hid_t loc, const std::string& name) {
  const std::string label = "cannot open group " + link_label(loc, name);
  return Handle(check_id(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), label), H5Gclose);
}

Handle open_dataset(hid_t loc, const std::string& name) {
  const std::string label = "cannot open dataset " + link_label(loc, name);
  return Handle(check_id(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), label), H5Dclose);
}

bool exists(hid_t loc, const std::string& path) {
  std::string prefix = path.rfind('/', 0) == 0 ? "/" : "";
  std::size_t start = prefix.size();
  while (start < path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    prefix += path.substr(start, end - start);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    prefix += '/';
    start = end + 1;
  }
  return true;
}

bool has_attribute(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

void write_string_attribute(hid_t obj, const std::string& name, const std::string& value, H5T_cset_t cset) {
  const Handle type = string_type(value.size() + 1, cset);
  write_attribute(obj, name, type.get(), type.get(), {}, value.c_str());
}

void write_string_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::size_t size = 1;
  for (const std::string& v : values) size = std::max(size, v.size() + 1);
  std::vector<char> packed(values.size() * size, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&packed[i * size], values[i].data(), values[i].size());
  const Handle type = string_type(size, H5T_CSET_UTF8);
  write_attribute(obj, name, type.get(), type.get(), {values.size()}, packed.data());
}

void write_int_attribute(hid_t obj, const std::string& name, int value) {
  write_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, {}, &value);
}

void write_int_attribute(hid_t obj, const std::string& name, const std::vector<int>& values) {
  write_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, {values.size()}, values.data());
}

void write_double_attribute(hid_t obj, const std::string& name, const std::vector<double>& values) {
  write_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {values.size()}, values.data());
}

std::vector<std::string> read_string_attribute(hid_t obj, const std::string& name) {
  const std::string label = attribute_label(obj, name);
  const Handle attr = open_attribute(obj, name);
  const Handle type(check_id(H5Aget_type(attr.get()), "cannot get the type of " + label), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) throw Error(label + " is not a string");
  const std::size_t n = attribute_size(attr.get());
  std::vector<std::string> values;
  if (H5Tis_variable_str(type.get()) > 0) {
    const Handle memory = string_type(H5T_VARIABLE, H5Tget_cset(type.get()));
    std::vector<char*> texts(n, nullptr);
    check(H5Aread(attr.get(), memory.get(), texts.data()), "cannot read " + label);
    for (char* text : texts) {
      values.emplace_back(text ? text : "");
      H5free_memory(text);
    }
  } else {
    const std::size_t size = H5Tget_size(type.get());
    std::vector<char> packed(n * size);
    check(H5Aread(attr.get(), type.get(), packed.data()), "cannot read " + label);
    for (std::size_t i = 0; i < n; ++i) {
      const char* text = &packed[i * size];
      values.emplace_back(text, ::strnlen(text, size));
    }
  }
  return values;
}

std::vector<int> read_int_attribute(hid_t obj, const std::string& name) {
  return read_numeric_attribute<int>(obj, name, H5T_NATIVE_INT);
}

std::vector<double> read_double_attribute(hid_t obj, const std::string& name) {
  return read_numeric_attribute<double>(obj, name, H5T_NATIVE_DOUBLE);
}

Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape, const double* data,
                     const std::vector<hsize_t>& chunk) {
  return write_dataset_typed(loc, name, shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, chunk);
}

Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape, const int* data,
                     const std::vector<hsize_t>& chunk) {
  return write_dataset_typed(loc, name, shape, H5T_STD_I32LE, H5T_NATIVE_INT, data, chunk);
}

Handle write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                     const std::int64_t* data, const std::vector<hsize_t>& chunk) {
  return write_dataset_typed(loc, name, shape, H5T_STD_I64LE, H5T_NATIVE_INT64, data, chunk);
}

std::vector<hsize_t> dataset_shape(hid_t dset) {
  const std::string label = "cannot get the shape of dataset " + name_of(dset);
  const Handle space(check_id(H5Dget_space(dset), label), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(label);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), label);
  return dims;
}

void read_dataset(hid_t dset, double* out) { read_dataset_typed(dset, H5T_NATIVE_DOUBLE, out); }
void read_dataset(hid_t dset, int* out) { read_dataset_typed(dset, H5T_NATIVE_INT, out); }
void read_dataset(hid_t dset, std::int64_t* out) { read_dataset_typed(dset, H5T_NATIVE_INT64, out); }

std::string name_of(hid_t obj) {
  const ssize_t size = H5Iget_name(obj, nullptr, 0);
  if (size <= 0) return "(unnamed object)";
  std::string name(static_cast<std::size_t>(size) + 1, '\0');
  H5Iget_name(obj, name.data(), name.size());
  name.resize(static_cast<std::size_t>(size));
  return name;
}

}  // namespace sievelab::hdf5
