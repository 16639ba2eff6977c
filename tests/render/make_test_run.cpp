// Writes a small run directory for the command-line tests of `sievelab render` and `sievelab porosity`:
// two snapshots (snapshots/snap_<step>.h5) of 27 spheres on a simple-cubic lattice (solid fraction pi/6
// in the box [0, 0.03]^3) and a summary.json whose parameters hold a floor and a cylinder.
// Usage: make_test_run DIR
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/h5md.hpp"

using namespace sievelab;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_test_run DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir + "/snapshots");
  for (long step : {0L, 100L}) {
    ParticleFrame f;
    f.step = step;
    f.time = 1e-3 * step;
    f.box_lo = {0, 0, 0};
    f.box_hi = {0.03, 0.03, 0.03};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          f.position.push_back({0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005 + 0.01 * k});
          f.velocity.push_back({0, 0, -0.01 * k * static_cast<double>(step)});
          f.radius.push_back(0.005);
          f.id.push_back(static_cast<int>(f.id.size()));
          f.class_id.push_back(k % 2);
          f.scene_id.push_back(0);
        }
    char name[64];
    std::snprintf(name, sizeof name, "/snapshots/snap_%010ld.h5", step);
    write_h5md_frame(dir + name, f, H5mdMeta{});
  }
  const nlohmann::json summary = {
      {"scene", "cli-test"},
      {"parameters",
       {{"walls",
         {{"floor", {{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}},
          {"tube", {{"type", "cylinder"}, {"axis_point", {0.015, 0.015, 0}}, {"axis", {0, 0, 1}}, {"radius", 0.03}}}}}}}};
  write_file_atomic(dir + "/summary.json", summary.dump(1));
  return 0;
}
