#include "core/porosity/h5md_spheres.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/errors.hpp"
#include "core/io/hdf5_util.hpp"

namespace sievelab::porosity {
namespace {

using hdf5::Handle;

std::string shape_text(const std::vector<hsize_t>& shape) {
  std::string text = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? "," : "") + std::to_string(shape[i]);
  return text + ")";
}

bool is_group(hid_t loc, const std::string& name) {
  const Handle obj(H5Oopen(loc, name.c_str(), H5P_DEFAULT), H5Oclose);
  if (obj.get() < 0) throw hdf5::Error("cannot open " + name);
  return H5Iget_type(obj.get()) == H5I_GROUP;
}

std::vector<std::string> children(hid_t group) {
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) throw hdf5::Error("cannot list " + hdf5::name_of(group));
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size < 0) throw hdf5::Error("cannot list " + hdf5::name_of(group));
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

// Reads the doubles of frame `t` of a dataset whose first axis is time (all of it when `t` < 0).
std::vector<double> read_doubles(hid_t dset, const std::vector<hsize_t>& shape, long t) {
  std::size_t per_frame = 1;
  for (std::size_t i = (t >= 0 ? 1 : 0); i < shape.size(); ++i) per_frame *= shape[i];
  std::vector<double> out(per_frame);
  if (t < 0) {
    if (per_frame) hdf5::read_dataset(dset, out.data());
    return out;
  }
  std::vector<hsize_t> start(shape.size(), 0), count = shape;
  start[0] = static_cast<hsize_t>(t);
  count[0] = 1;
  const Handle file_space(H5Dget_space(dset), H5Sclose);
  const Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  if (file_space.get() < 0 || mem_space.get() < 0 ||
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dread(dset, H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, out.data()) < 0)
    throw hdf5::Error("cannot read frame " + std::to_string(t) + " of " + hdf5::name_of(dset));
  return out;
}

// An H5MD element: time-dependent (a group holding value, step and time) or fixed in time (a dataset).
struct Element {
  std::optional<Handle> value;
  std::vector<hsize_t> shape;
  bool time_dependent = false;
  std::string where;
};

std::optional<Element> open_element(hid_t parent, const std::string& name, const std::string& where) {
  if (!hdf5::exists(parent, name)) return std::nullopt;
  Element e;
  e.where = where + "/" + name;
  if (is_group(parent, name)) {
    if (!hdf5::exists(parent, name + "/value")) throw hdf5::Error(e.where + " is a group without a value dataset");
    e.value.emplace(hdf5::open_dataset(parent, name + "/value"));
    e.time_dependent = true;
    e.where += "/value";
  } else {
    e.value.emplace(hdf5::open_dataset(parent, name));
  }
  e.shape = hdf5::dataset_shape(e.value->get());
  return e;
}

// Resolves a frame index (negative: from the end) against the number of frames of an element.
long resolve_frame(long frame, const Element& e) {
  const long frames = e.shape.empty() ? 0 : static_cast<long>(e.shape[0]);
  const long t = frame < 0 ? frames + frame : frame;
  if (t < 0 || t >= frames)
    throw InputError("frame " + std::to_string(frame) + " is out of range: " + e.where + " holds " +
                     std::to_string(frames) + " frames (0.." + std::to_string(frames - 1) + ", or -1 for the last)");
  return t;
}

// The 3 numbers of a box vector element (edges or offset) at frame t; a (3,3) matrix must be diagonal.
Vec3 read_box_vector(const Element& e, long frame) {
  std::vector<hsize_t> per(e.shape.begin() + (e.time_dependent ? 1 : 0), e.shape.end());
  const long t = e.time_dependent ? resolve_frame(frame, e) : -1;
  const std::vector<double> v = read_doubles(e.value->get(), e.shape, t);
  if (per == std::vector<hsize_t>{3}) return {v[0], v[1], v[2]};
  if (per == std::vector<hsize_t>{3, 3}) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j && v[3 * i + j] != 0)
          throw hdf5::Error(e.where + " is a triclinic box (off-diagonal edges); give --box");
    return {v[0], v[4], v[8]};
  }
  throw hdf5::Error(e.where + " has shape " + shape_text(e.shape) + ", expected 3 numbers per frame");
}

void read_box(hid_t grp, const std::string& where, long frame, SphereSet& s) {
  if (!hdf5::exists(grp, "box")) return;
  const Handle box = hdf5::open_group(grp, "box");
  const std::string bw = where + "/box";
  if (hdf5::has_attribute(box.get(), "boundary")) {
    const std::vector<std::string> b = hdf5::read_string_attribute(box.get(), "boundary");
    if (b.size() != 3) throw hdf5::Error(bw + " boundary does not name 3 axes (only 3-D files are read)");
    for (int a = 0; a < 3; ++a) s.periodic[a] = b[a] == "periodic";
  }
  if (hdf5::has_attribute(box.get(), "box_lo") && hdf5::has_attribute(box.get(), "box_hi")) {  // sievelab
    const std::vector<double> lo = hdf5::read_double_attribute(box.get(), "box_lo");
    const std::vector<double> hi = hdf5::read_double_attribute(box.get(), "box_hi");
    if (lo.size() != 3 || hi.size() != 3) throw hdf5::Error(bw + " box_lo/box_hi are not 3 numbers");
    s.box = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
    s.has_box = true;
    return;
  }
  const std::optional<Element> edges = open_element(box.get(), "edges", bw);
  if (!edges) return;
  const Vec3 e = read_box_vector(*edges, frame);
  Vec3 offset{0, 0, 0};
  if (const std::optional<Element> off = open_element(box.get(), "offset", bw)) offset = read_box_vector(*off, frame);
  for (int a = 0; a < 3; ++a) {
    s.box.lo[a] = offset[a];
    s.box.hi[a] = offset[a] + e[a];
  }
  s.has_box = true;
}

void read_step_time(hid_t grp, long t, SphereSet& s) {
  if (hdf5::exists(grp, "position/step")) {
    const Handle d = hdf5::open_dataset(grp, "position/step");
    const std::vector<hsize_t> shape = hdf5::dataset_shape(d.get());
    if (shape.size() == 1 && static_cast<long>(shape[0]) > t) s.step = std::lround(read_doubles(d.get(), shape, t)[0]);
  }
  if (hdf5::exists(grp, "position/time")) {
    const Handle d = hdf5::open_dataset(grp, "position/time");
    const std::vector<hsize_t> shape = hdf5::dataset_shape(d.get());
    if (shape.size() == 1 && static_cast<long>(shape[0]) > t) s.time = read_doubles(d.get(), shape, t)[0];
  }
}

std::string pick_group(hid_t file, const std::string& wanted) {
  if (!hdf5::exists(file, "particles")) throw hdf5::Error("no /particles group, so no particles to read");
  const Handle particles = hdf5::open_group(file, "particles");
  const std::vector<std::string> names = children(particles.get());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  if (!wanted.empty()) {
    for (const std::string& n : names)
      if (n == wanted) return n;
    throw hdf5::Error("no group /particles/" + wanted + "; the file has: " + list);
  }
  if (names.size() == 1) return names[0];
  for (const std::string& n : names)
    if (n == "all") return n;
  throw hdf5::Error("/particles holds several groups (" + list + "); choose one with --group");
}

SphereSet read_file(const std::string& path, const H5mdReadOptions& opt) {
  const Handle file = hdf5::open_file_readonly(path);
  SphereSet s;
  s.group = pick_group(file.get(), opt.group);
  const std::string where = "/particles/" + s.group;
  const Handle grp = hdf5::open_group(file.get(), where);

  const std::optional<Element> pos = open_element(grp.get(), "position", where);
  if (!pos) throw hdf5::Error("no " + where + "/position");
  const long t = pos->time_dependent ? resolve_frame(opt.frame, *pos) : -1;
  const std::size_t base = pos->time_dependent ? 1 : 0;
  if (pos->shape.size() != base + 2 || pos->shape[base + 1] != 3)
    throw hdf5::Error(pos->where + " has shape " + shape_text(pos->shape) + ", expected " +
                      (pos->time_dependent ? "(T,N,3)" : "(N,3)"));
  const std::size_t n = pos->shape[base];
  const std::vector<double> xyz = read_doubles(pos->value->get(), pos->shape, t);
  s.centre.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.centre[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  if (pos->time_dependent) read_step_time(grp.get(), t, s);

  if (opt.radius) {
    if (!(*opt.radius > 0) || !std::isfinite(*opt.radius))
      throw InputError("--radius must be a positive number of metres (got " + std::to_string(*opt.radius) + ")");
    s.radius.assign(n, *opt.radius);
  } else {
    const std::optional<Element> rad = open_element(grp.get(), "radius", where);
    if (!rad) throw hdf5::Error("no " + where + "/radius element; give the radius with --radius");
    const std::size_t rb = rad->time_dependent ? 1 : 0;
    const std::vector<hsize_t> per(rad->shape.begin() + static_cast<long>(rb), rad->shape.end());
    const long tr = rad->time_dependent ? resolve_frame(opt.frame, *rad) : -1;
    const std::vector<double> r = read_doubles(rad->value->get(), rad->shape, tr);
    if (per.empty() || per == std::vector<hsize_t>{1}) {
      s.radius.assign(n, r.at(0));
    } else if (per == std::vector<hsize_t>{n} || per == std::vector<hsize_t>{n, 1}) {
      s.radius = r;
    } else {
      throw hdf5::Error(rad->where + " has shape " + shape_text(rad->shape) + ", which does not match " +
                        std::to_string(n) + " particles");
    }
    for (std::size_t i = 0; i < n; ++i)
      if (!(s.radius[i] > 0))
        throw hdf5::Error(rad->where + ": particle " + std::to_string(i) + " has radius " +
                          std::to_string(s.radius[i]) + " (must be > 0)");
  }
  read_box(grp.get(), where, opt.frame, s);
  return s;
}

}  // namespace

SphereSet read_h5md_spheres(const std::string& path, const H5mdReadOptions& options) {
  if (!std::ifstream(path)) throw InputError("cannot read H5MD file '" + path + "': it does not exist or is unreadable");
  const hdf5::QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError("cannot read H5MD file '" + path + "': not an HDF5 file");
  try {
    return read_file(path, options);
  } catch (const hdf5::Error& e) {
    throw InputError("cannot read H5MD file '" + path + "': " + e.what());
  } catch (const InputError& e) {
    throw InputError("cannot read H5MD file '" + path + "': " + e.what());
  }
}

}  // namespace sievelab::porosity
