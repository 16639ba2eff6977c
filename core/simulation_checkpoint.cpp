// Simulation::save_state / load_state: the whole device state, bit for bit, in row order (not tag order),
// with the neighbour list and both contact histories, so that a restarted run repeats the steps of the
// uninterrupted one exactly on a deterministic backend (Serial).
#include <cstring>
#include <string>

#include "core/errors.hpp"
#include "core/io/archive.hpp"
#include "core/simulation.hpp"

namespace sievelab {

namespace {

// A view's values on the host in logical row-major order (independent of the device layout).
template <class V>
auto flatten(const V& v) {
  using T = std::remove_const_t<typename V::value_type>;
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<T> out;
  out.reserve(h.size());
  if constexpr (V::rank == 1) {
    for (std::size_t i = 0; i < h.extent(0); ++i) out.push_back(h(i));
  } else if constexpr (V::rank == 2) {
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t j = 0; j < h.extent(1); ++j) out.push_back(h(i, j));
  } else {
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t j = 0; j < h.extent(1); ++j)
        for (std::size_t k = 0; k < h.extent(2); ++k) out.push_back(h(i, j, k));
  }
  return out;
}

template <class V>
std::vector<std::uint64_t> shape_of(const V& v) {
  std::vector<std::uint64_t> s;
  for (unsigned r = 0; r < V::rank; ++r) s.push_back(v.extent(r));
  return s;
}

template <class V>
void put_view(ArchiveWriter& w, const std::string& name, const V& v) {
  w.put(name, flatten(v), shape_of(v));
}

// Allocates `v` with the stored shape and fills it from the archive.
template <class V>
void get_view(const ArchiveReader& r, const std::string& name, V& v) {
  using T = std::remove_const_t<typename V::value_type>;
  const auto shape = r.shape(name);
  if (shape.size() != V::rank) throw InputError("checkpoint: '" + name + "' has the wrong rank");
  std::vector<T> data;
  if constexpr (std::is_same<T, double>::value) data = r.doubles(name);
  else data = r.int32s(name);
  for (unsigned d = V::rank_dynamic; d < V::rank; ++d)  // static extents ([3]) must match
    if (shape[d] != v.extent(d)) throw InputError("checkpoint: '" + name + "' has the wrong shape");
  if constexpr (V::rank_dynamic == 1) v = V(v.label(), shape[0]);
  else if constexpr (V::rank_dynamic == 2) v = V(v.label(), shape[0], shape[1]);
  else v = V(v.label(), shape[0], shape[1], shape[2]);
  if (data.size() != v.size()) throw InputError("checkpoint: '" + name + "' has the wrong size");
  auto h = Kokkos::create_mirror_view(v);
  std::size_t n = 0;
  if constexpr (V::rank == 1) {
    for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = data[n++];
  } else if constexpr (V::rank == 2) {
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t j = 0; j < h.extent(1); ++j) h(i, j) = data[n++];
  } else {
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t j = 0; j < h.extent(1); ++j)
        for (std::size_t k = 0; k < h.extent(2); ++k) h(i, j, k) = data[n++];
  }
  Kokkos::deep_copy(v, h);
}

// The neighbour list row by row, whatever its layout in memory: row starts, partners, ξ (entry, 3).
void put_list(ArchiveWriter& w, const HostListRows& h) {
  std::vector<double> xi;
  xi.reserve(3 * h.xi.size());
  for (const auto& e : h.xi) xi.insert(xi.end(), e.begin(), e.end());
  w.put("sim.list_start", std::vector<std::int32_t>(h.start.begin(), h.start.end()), {h.start.size()});
  w.put("sim.list_partner", std::vector<std::int32_t>(h.partner.begin(), h.partner.end()), {h.partner.size()});
  w.put("sim.list_xi", xi, {h.xi.size(), 3});
}

HostListRows get_list(const ArchiveReader& r, int np) {
  HostListRows h;
  std::vector<double> xi;
  if (r.has("sim.list_start")) {
    const auto start = r.int32s("sim.list_start");
    const auto partner = r.int32s("sim.list_partner");
    h.start.assign(start.begin(), start.end());
    h.partner.assign(partner.begin(), partner.end());
    xi = r.doubles("sim.list_xi");
  } else {  // checkpoints of earlier versions: padded rows, (row, slot) and (row, slot, 3)
    const auto shape = r.shape("sim.neigh");
    const auto neigh = r.int32s("sim.neigh");
    const auto nnum = r.int32s("sim.nnum");
    const auto hist = r.doubles("sim.pair_hist");
    if (shape.size() != 2 || shape[0] != nnum.size() || neigh.size() != shape[0] * shape[1] ||
        hist.size() != 3 * neigh.size())
      throw InputError("checkpoint: the neighbour list's arrays do not agree");
    const std::size_t cap = shape[1];
    h.start.push_back(0);
    for (std::size_t i = 0; i < nnum.size(); ++i) {
      if (nnum[i] < 0 || static_cast<std::size_t>(nnum[i]) > cap) throw InputError("checkpoint: a neighbour row is too long");
      for (int s = 0; s < nnum[i]; ++s) {
        h.partner.push_back(neigh[i * cap + s]);
        xi.insert(xi.end(), hist.begin() + 3 * (i * cap + s), hist.begin() + 3 * (i * cap + s + 1));
      }
      h.start.push_back(static_cast<int>(h.partner.size()));
    }
  }
  if (h.start.size() != static_cast<std::size_t>(np) + 1 || xi.size() != 3 * h.partner.size() ||
      h.start.front() != 0 || h.start.back() != static_cast<int>(h.partner.size()))
    throw InputError("checkpoint: inconsistent particle count or neighbour list");
  for (std::size_t i = 0; i + 1 < h.start.size(); ++i)
    if (h.start[i + 1] < h.start[i]) throw InputError("checkpoint: the neighbour list's row starts decrease");
  for (const int j : h.partner)
    if (j < 0 || j >= np) throw InputError("checkpoint: a neighbour index is out of range");
  h.xi.resize(h.partner.size());
  for (std::size_t e = 0; e < h.xi.size(); ++e) h.xi[e] = {xi[3 * e], xi[3 * e + 1], xi[3 * e + 2]};
  return h;
}

}  // namespace

void Simulation::save_state(ArchiveWriter& w) const {
  w.put_scalar("sim.np", static_cast<std::int64_t>(np_));
  w.put_scalar("sim.nwalls", static_cast<std::int64_t>(nwalls_));
  w.put_scalar("sim.steps", static_cast<std::int64_t>(steps_));
  w.put_scalar("sim.rebuilds", static_cast<std::int64_t>(rebuilds_));
  w.put_scalar("sim.next_tag", static_cast<std::int64_t>(next_tag_));
  w.put_scalar("sim.capacity", static_cast<std::int64_t>(list_.capacity));
  w.put_scalar("sim.time", time_);
  w.put_scalar("sim.dt", dt_);
  w.put_scalar("sim.skin", skin_);
  w.put_scalar("sim.r_max", r_max_);
  put_view(w, "sim.x", s_.x);
  put_view(w, "sim.v", s_.v);
  put_view(w, "sim.w", s_.w);
  put_view(w, "sim.force", s_.force);
  put_view(w, "sim.torque", s_.torque);
  put_view(w, "sim.x_build", s_.x_build);
  put_view(w, "sim.radius", s_.radius);
  put_view(w, "sim.mass", s_.mass);
  put_view(w, "sim.inv_mass", s_.inv_mass);
  put_view(w, "sim.inv_inertia", s_.inv_inertia);
  put_view(w, "sim.w_inv_norm", s_.w_inv_norm);
  put_view(w, "sim.material", s_.material);
  put_view(w, "sim.class_id", s_.class_id);
  put_view(w, "sim.scene_id", s_.scene_id);
  put_view(w, "sim.tag", s_.tag);
  put_view(w, "sim.wall_hist", s_.wall_hist);
  put_list(w, host_rows(list_, np_));
  std::vector<std::int64_t> retired;  // scene, step of each scene taken out (their particles are gone)
  for (const RetiredScene& f : retired_) retired.insert(retired.end(), {f.scene, f.step});
  w.put("sim.retired", retired);
  for (std::size_t k = 0; k < retired_.size(); ++k) w.put_string("sim.retired." + std::to_string(k), retired_[k].reason);
}

void Simulation::load_state(const ArchiveReader& r) {
  // The simulation was built from the same scene: walls, materials and options must agree.
  if (r.scalar_int("sim.nwalls") != nwalls_)
    throw InputError("checkpoint: it has " + std::to_string(r.scalar_int("sim.nwalls")) + " walls, the scene " +
                     std::to_string(nwalls_));
  if (r.scalar_double("sim.dt") != dt_ || r.scalar_double("sim.skin") != skin_ || r.scalar_double("sim.r_max") != r_max_)
    throw InputError("checkpoint: dt, skin or the largest radius differ from the scene's; it belongs to another scene");
  np_ = static_cast<int>(r.scalar_int("sim.np"));
  steps_ = r.scalar_int("sim.steps");
  rebuilds_ = r.scalar_int("sim.rebuilds");
  next_tag_ = static_cast<int>(r.scalar_int("sim.next_tag"));
  list_.capacity = static_cast<int>(r.scalar_int("sim.capacity"));  // (padded lists: at least as wide again)
  time_ = r.scalar_double("sim.time");
  get_view(r, "sim.x", s_.x);
  get_view(r, "sim.v", s_.v);
  get_view(r, "sim.w", s_.w);
  get_view(r, "sim.force", s_.force);
  get_view(r, "sim.torque", s_.torque);
  get_view(r, "sim.x_build", s_.x_build);
  get_view(r, "sim.radius", s_.radius);
  get_view(r, "sim.mass", s_.mass);
  get_view(r, "sim.inv_mass", s_.inv_mass);
  get_view(r, "sim.inv_inertia", s_.inv_inertia);
  get_view(r, "sim.w_inv_norm", s_.w_inv_norm);
  get_view(r, "sim.material", s_.material);
  get_view(r, "sim.class_id", s_.class_id);
  get_view(r, "sim.scene_id", s_.scene_id);
  get_view(r, "sim.tag", s_.tag);
  get_view(r, "sim.wall_hist", s_.wall_hist);
  if (static_cast<int>(s_.x.extent(0)) != np_) throw InputError("checkpoint: inconsistent particle count");
  list_ = device_list(get_list(r, np_), list_);
  retired_.clear();
  if (r.has("sim.retired")) {  // absent in checkpoints of earlier versions
    const std::vector<std::int64_t> retired = r.int64s("sim.retired");
    for (std::size_t k = 0; 2 * k + 1 < retired.size(); ++k)
      retired_.push_back({static_cast<int>(retired[2 * k]), retired[2 * k + 1], 0.0,
                          r.string("sim.retired." + std::to_string(k))});
  }
  pair_blocks_planned_ = wall_rows_valid_ = false;  // (the scatter views are bound to the force arrays when next used)
  scene_row0_.clear();  // rows as saved; the next rebuild is a full one
  update_scenes();
}

}  // namespace sievelab
