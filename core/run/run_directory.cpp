#include "core/run/run_directory.hpp"

#include <cstdio>
#include <filesystem>

#include "core/io/h5md.hpp"
#include "core/version.hpp"

namespace sievelab {

std::string RunPaths::snapshot_name(long step) const {
  char name[64];
  std::snprintf(name, sizeof name, "snapshots/snap_%010ld.h5", step);
  return name;
}

XdmfFrame write_snapshot(const RunPaths& paths, const HostSnapshot& h, const Box& box, long step, double time,
                         const std::string& scene_name) {
  ParticleFrame f;
  f.step = step;
  f.time = time;
  for (int a = 0; a < 3; ++a) {
    f.box_lo[a] = box.lo[a];
    f.box_hi[a] = box.hi[a];
    f.periodic[a] = box.periodic[a] != 0;
  }
  f.position = h.x;
  f.velocity = h.v;
  f.omega = h.w;
  f.force = h.force;
  f.radius = h.radius;
  f.id = h.tag;
  f.class_id = h.class_id;
  f.scene_id = h.scene_id;
  H5mdMeta meta;
  meta.creator_version = SIEVELAB_VERSION_STRING;
  meta.scene = scene_name;
  std::filesystem::create_directories(paths.snapshots_dir());
  const std::string rel = paths.snapshot_name(step);
  write_h5md_frame(paths.dir + "/" + rel, f, meta);
  XdmfFrame x;
  x.h5_file = rel;
  x.n = static_cast<long>(h.size());
  x.time = time;
  return x;
}

}  // namespace sievelab
