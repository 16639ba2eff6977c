#include "core/io/h5md.hpp"

#include "core/errors.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/hdf5_util.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace sievelab {
namespace {

using hdf5::Handle;

static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "3-vectors are stored as N x 3 doubles");

// Frames with at least this many particles get chunked, shuffled and deflated values (level 1), in chunks
// of this many particles (768 KiB of positions); smaller frames stay contiguous.
constexpr hsize_t kCompressFrom = 32768;
constexpr hsize_t kChunkParticles = 32768;

// ---------------------------------------------------------------------------------------------- writing

void check_lengths(const ParticleFrame& f) {
  const std::size_t n = f.size();
  const auto check = [n](std::size_t length, const char* name, bool may_be_empty) {
    if (length == n || (may_be_empty && length == 0)) return;
    throw std::invalid_argument("ParticleFrame: " + std::string(name) + " has " + std::to_string(length) +
                                " entries, position has " + std::to_string(n));
  };
  check(f.velocity.size(), "velocity", true);
  check(f.omega.size(), "omega", true);
  check(f.force.size(), "force", true);
  check(f.radius.size(), "radius", false);
  check(f.id.size(), "id", false);
  check(f.class_id.size(), "class_id", false);
  check(f.scene_id.size(), "scene_id", false);
}

// Chunk shape for a value dataset: none (contiguous) unless its particle axis (axis 1) is long.
std::vector<hsize_t> chunk_for(const std::vector<hsize_t>& shape) {
  if (shape.size() < 2 || shape[1] < kCompressFrom) return {};
  std::vector<hsize_t> chunk = shape;
  chunk[1] = std::min(shape[1], kChunkParticles);
  return chunk;
}

// One H5MD time-dependent element: group `name` holding step (1,), time (1,) and value of `shape`.
template <class T>
void write_element(hid_t parent, const char* name, const ParticleFrame& f, const std::vector<hsize_t>& shape,
                   const T* value, const char* unit) {
  const Handle group = hdf5::create_group(parent, name);
  const std::int64_t step = f.step;
  hdf5::write_dataset(group.get(), "step", {1}, &step);
  const Handle time = hdf5::write_dataset(group.get(), "time", {1}, &f.time);
  hdf5::write_string_attribute(time.get(), "unit", "s", H5T_CSET_ASCII);
  const Handle data = hdf5::write_dataset(group.get(), "value", shape, value, chunk_for(shape));
  hdf5::write_string_attribute(data.get(), "unit", unit, H5T_CSET_ASCII);
}

void write_vectors(hid_t all, const char* name, const ParticleFrame& f,
                   const std::vector<std::array<double, 3>>& v, const char* unit) {
  write_element(all, name, f, {1, v.size(), 3}, v.empty() ? nullptr : v.front().data(), unit);
}

template <class T>
void write_scalars(hid_t all, const char* name, const ParticleFrame& f, const std::vector<T>& v, const char* unit) {
  write_element(all, name, f, {1, v.size()}, v.data(), unit);
}

void write_metadata(hid_t file, const H5mdMeta& meta) {
  const Handle h5md = hdf5::create_group(file, "h5md");
  hdf5::write_int_attribute(h5md.get(), "version", std::vector<int>{1, 1});
  {
    const Handle author = hdf5::create_group(h5md.get(), "author");
    hdf5::write_string_attribute(author.get(), "name", meta.author);
  }
  {
    const Handle creator = hdf5::create_group(h5md.get(), "creator");
    hdf5::write_string_attribute(creator.get(), "name", meta.creator);
    hdf5::write_string_attribute(creator.get(), "version", meta.creator_version);
  }
  {
    const Handle modules = hdf5::create_group(h5md.get(), "modules");
    const Handle units = hdf5::create_group(modules.get(), "units");
    hdf5::write_int_attribute(units.get(), "version", std::vector<int>{1, 0});
    hdf5::write_string_attribute(units.get(), "system", "SI", H5T_CSET_ASCII);
  }
  const Handle parameters = hdf5::create_group(file, "parameters");
  hdf5::write_string_attribute(parameters.get(), "scene", meta.scene);
}

void write_box(hid_t all, const ParticleFrame& f) {
  const Handle box = hdf5::create_group(all, "box");
  hdf5::write_int_attribute(box.get(), "dimension", 3);
  std::vector<std::string> boundary;
  std::array<double, 3> edges{};
  for (int a = 0; a < 3; ++a) {
    boundary.push_back(f.periodic[a] ? "periodic" : "none");
    edges[a] = f.box_hi[a] - f.box_lo[a];
  }
  hdf5::write_string_attribute(box.get(), "boundary", boundary);
  hdf5::write_double_attribute(box.get(), "box_lo", {f.box_lo.begin(), f.box_lo.end()});
  hdf5::write_double_attribute(box.get(), "box_hi", {f.box_hi.begin(), f.box_hi.end()});
  write_element(box.get(), "edges", f, {1, 3}, edges.data(), "m");
}

// Writes the whole layout to `file_path`; every HDF5 object is closed when this returns or throws.
void write_file(const std::string& file_path, const ParticleFrame& f, const H5mdMeta& meta) {
  Handle file = hdf5::create_file(file_path);
  write_metadata(file.get(), meta);
  {
    const Handle particles = hdf5::create_group(file.get(), "particles");
    const Handle all = hdf5::create_group(particles.get(), "all");
    write_box(all.get(), f);
    write_vectors(all.get(), "position", f, f.position, "m");
    if (!f.velocity.empty()) write_vectors(all.get(), "velocity", f, f.velocity, "m s-1");
    if (!f.omega.empty()) write_vectors(all.get(), "angular_velocity", f, f.omega, "s-1");
    if (!f.force.empty()) write_vectors(all.get(), "force", f, f.force, "N");
    write_scalars(all.get(), "radius", f, f.radius, "m");
    write_scalars(all.get(), "id", f, f.id, "");
    write_scalars(all.get(), "class_id", f, f.class_id, "");
    write_scalars(all.get(), "scene_id", f, f.scene_id, "");
  }
  file.close();
}

// ---------------------------------------------------------------------------------------------- reading

std::string shape_text(const std::vector<hsize_t>& shape) {
  std::string text = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? "," : "") + std::to_string(shape[i]);
  return text + ")";
}

Handle open_value(hid_t all, const std::string& element) {
  if (!hdf5::exists(all, element + "/value")) throw hdf5::Error("missing /particles/all/" + element + "/value");
  return hdf5::open_dataset(all, element + "/value");
}

// The number of particles: N of the position value's shape (1, N, 3).
std::size_t particle_count(hid_t all) {
  const std::vector<hsize_t> shape = hdf5::dataset_shape(open_value(all, "position").get());
  if (shape.size() != 3 || shape[0] != 1 || shape[2] != 3)
    throw hdf5::Error("/particles/all/position/value has shape " + shape_text(shape) + ", expected (1,N,3)");
  return shape[1];
}

// Opens <element>/value of `all` and checks that its shape is `expected`.
Handle open_value(hid_t all, const std::string& element, const std::vector<hsize_t>& expected) {
  Handle value = open_value(all, element);
  const std::vector<hsize_t> shape = hdf5::dataset_shape(value.get());
  if (shape != expected)
    throw hdf5::Error("/particles/all/" + element + "/value has shape " + shape_text(shape) + ", expected " +
                      shape_text(expected));
  return value;
}

// A 3-vector element of n particles; an element that is not stored gives an empty vector.
std::vector<std::array<double, 3>> read_vectors(hid_t all, const char* name, std::size_t n) {
  if (!hdf5::exists(all, name)) return {};
  const Handle value = open_value(all, name, {1, n, 3});
  std::vector<std::array<double, 3>> v(n);
  hdf5::read_dataset(value.get(), v.empty() ? nullptr : v.front().data());
  return v;
}

template <class T>
std::vector<T> read_scalars(hid_t all, const char* name, std::size_t n) {
  const Handle value = open_value(all, name, {1, n});
  std::vector<T> v(n);
  hdf5::read_dataset(value.get(), v.data());
  return v;
}

template <class T>
T read_single(hid_t group, const char* name) {
  const Handle dset = hdf5::open_dataset(group, name);
  if (hdf5::dataset_shape(dset.get()) != std::vector<hsize_t>{1})
    throw hdf5::Error(hdf5::name_of(dset.get()) + " does not hold exactly one value");
  T value{};
  hdf5::read_dataset(dset.get(), &value);
  return value;
}

std::array<double, 3> read_corner(hid_t box, const char* name) {
  const std::vector<double> v = hdf5::read_double_attribute(box, name);
  if (v.size() != 3) throw hdf5::Error("/particles/all/box attribute " + std::string(name) + " is not 3 numbers");
  return {v[0], v[1], v[2]};
}

void read_box(hid_t all, ParticleFrame& f) {
  if (!hdf5::exists(all, "box")) throw hdf5::Error("missing /particles/all/box");
  const Handle box = hdf5::open_group(all, "box");
  const std::vector<std::string> boundary = hdf5::read_string_attribute(box.get(), "boundary");
  if (boundary.size() != 3) throw hdf5::Error("/particles/all/box boundary does not name 3 axes");
  for (int a = 0; a < 3; ++a) {
    if (boundary[a] != "periodic" && boundary[a] != "none")
      throw hdf5::Error("/particles/all/box boundary '" + boundary[a] + "' is neither 'periodic' nor 'none'");
    f.periodic[a] = boundary[a] == "periodic";
  }
  f.box_lo = read_corner(box.get(), "box_lo");
  f.box_hi = read_corner(box.get(), "box_hi");
}

void check_h5md_version(hid_t file) {
  if (!hdf5::exists(file, "h5md")) throw hdf5::Error("no /h5md group, so not an H5MD file");
  const Handle h5md = hdf5::open_group(file, "h5md");
  const std::vector<int> version = hdf5::read_int_attribute(h5md.get(), "version");
  if (version.size() != 2 || version[0] != 1)
    throw hdf5::Error("/h5md version is not 1.x, the version this reader knows");
}

ParticleFrame read_file(const std::string& path) {
  const Handle file = hdf5::open_file_readonly(path);
  check_h5md_version(file.get());
  if (!hdf5::exists(file.get(), "particles/all")) throw hdf5::Error("no /particles/all group");
  const Handle all = hdf5::open_group(file.get(), "particles/all");

  ParticleFrame f;
  const std::size_t n = particle_count(all.get());
  {
    const Handle position = hdf5::open_group(all.get(), "position");
    f.step = static_cast<long>(read_single<std::int64_t>(position.get(), "step"));
    f.time = read_single<double>(position.get(), "time");
  }
  read_box(all.get(), f);
  f.position = read_vectors(all.get(), "position", n);
  f.velocity = read_vectors(all.get(), "velocity", n);
  f.omega = read_vectors(all.get(), "angular_velocity", n);
  f.force = read_vectors(all.get(), "force", n);
  f.radius = read_scalars<double>(all.get(), "radius", n);
  f.id = read_scalars<int>(all.get(), "id", n);
  f.class_id = read_scalars<int>(all.get(), "class_id", n);
  f.scene_id = read_scalars<int>(all.get(), "scene_id", n);
  return f;
}

}  // namespace

void write_h5md_frame(const std::string& path, const ParticleFrame& frame, const H5mdMeta& meta) {
  check_lengths(frame);
  const hdf5::QuietErrors quiet;
  try {
    write_path_atomic(path, [&](const std::string& tmp) {
      try {
        write_file(tmp, frame, meta);
      } catch (const hdf5::Error& e) {
        throw std::runtime_error("writing '" + tmp + "' failed: " + std::string(e.what()));
      }
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write H5MD file '" + path + "': " + e.what());
  }
}

ParticleFrame read_h5md_frame(const std::string& path) {
  if (!std::ifstream(path))
    throw InputError("cannot read H5MD file '" + path + "': it does not exist or is unreadable");
  const hdf5::QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError("cannot read H5MD file '" + path + "': not an HDF5 file");
  try {
    return read_file(path);
  } catch (const hdf5::Error& e) {
    throw InputError("cannot read H5MD file '" + path + "': " + e.what());
  }
}

}  // namespace sievelab
