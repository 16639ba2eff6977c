// Reading spheres from H5MD files: sievelab's snapshots, and a file laid out the way other tools (LAMMPS
// `dump h5md`) write it: a group other than "all", several frames, box edges as a time-dependent element,
// no radius element (so --radius), or a fixed-in-time radius dataset.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "core/io/h5md.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/porosity/h5md_spheres.hpp"
#include "tests/common/error_message.hpp"
#include "tests/io/io_test_util.hpp"

namespace sievelab {
namespace {

using porosity::H5mdReadOptions;
using porosity::read_h5md_spheres;

TEST(H5mdSpheres, ReadsASievelabSnapshot) {
  const test::TempDir tmp;
  const ParticleFrame f = test::sample_frame(5);
  write_h5md_frame(tmp.path("s.h5"), f, H5mdMeta{});
  const porosity::SphereSet s = read_h5md_spheres(tmp.path("s.h5"));
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s.group, "all");
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(s.centre[i], f.position[i]);
    EXPECT_EQ(s.radius[i], f.radius[i]);
  }
  EXPECT_TRUE(s.has_box);
  EXPECT_EQ(s.box.lo, f.box_lo);
  EXPECT_EQ(s.box.hi, f.box_hi);
  EXPECT_EQ(s.periodic, f.periodic);
  EXPECT_EQ(s.step, f.step);
  EXPECT_EQ(s.time, f.time);
}

// Frame t of particle i is at (i + 10 t, 2 i, 3 i) mm; 3 frames, 4 particles; box edges grow with t.
void write_foreign(const std::string& path, bool with_radius) {
  using hdf5::Handle;
  Handle file = hdf5::create_file(path);
  {
    const Handle h5md = hdf5::create_group(file.get(), "h5md");
    hdf5::write_int_attribute(h5md.get(), "version", std::vector<int>{1, 0});
    const Handle particles = hdf5::create_group(file.get(), "particles");
    const Handle atoms = hdf5::create_group(particles.get(), "atoms");
    const Handle pos = hdf5::create_group(atoms.get(), "position");
    std::vector<double> xyz;
    for (int t = 0; t < 3; ++t)
      for (int i = 0; i < 4; ++i)
        for (double v : {1e-3 * (i + 10 * t), 2e-3 * i, 3e-3 * i}) xyz.push_back(v);
    hdf5::write_dataset(pos.get(), "value", {3, 4, 3}, xyz.data());
    const std::int64_t steps[3] = {0, 100, 200};
    hdf5::write_dataset(pos.get(), "step", {3}, steps);
    const double times[3] = {0, 0.5, 1.0};
    hdf5::write_dataset(pos.get(), "time", {3}, times);
    const Handle box = hdf5::create_group(atoms.get(), "box");
    hdf5::write_int_attribute(box.get(), "dimension", 3);
    hdf5::write_string_attribute(box.get(), "boundary", std::vector<std::string>{"periodic", "periodic", "none"});
    const Handle edges = hdf5::create_group(box.get(), "edges");
    const double e[9] = {0.1, 0.2, 0.3, 0.11, 0.2, 0.3, 0.12, 0.2, 0.3};
    hdf5::write_dataset(edges.get(), "value", {3, 3}, e);
    if (with_radius) {
      const double r[4] = {1e-3, 2e-3, 3e-3, 4e-3};
      hdf5::write_dataset(atoms.get(), "radius", {4}, r);  // fixed in time
    }
  }
  file.close();
}

TEST(H5mdSpheres, ReadsAnotherToolsLayout) {
  const test::TempDir tmp;
  const std::string path = tmp.path("lammps.h5");
  write_foreign(path, true);
  const porosity::SphereSet last = read_h5md_spheres(path);  // frame -1: the last
  ASSERT_EQ(last.size(), 4u);
  EXPECT_EQ(last.group, "atoms");
  EXPECT_EQ(last.step, 200);
  EXPECT_DOUBLE_EQ(last.time, 1.0);
  EXPECT_DOUBLE_EQ(last.centre[3][0], 1e-3 * 23);
  EXPECT_DOUBLE_EQ(last.centre[3][2], 9e-3);
  EXPECT_DOUBLE_EQ(last.radius[2], 3e-3);
  EXPECT_DOUBLE_EQ(last.box.hi[0], 0.12);
  EXPECT_DOUBLE_EQ(last.box.lo[0], 0.0);
  EXPECT_EQ(last.periodic, (std::array<bool, 3>{true, true, false}));
  H5mdReadOptions o;
  o.frame = 1;
  const porosity::SphereSet second = read_h5md_spheres(path, o);
  EXPECT_EQ(second.step, 100);
  EXPECT_DOUBLE_EQ(second.centre[1][0], 1e-3 * 11);
  EXPECT_DOUBLE_EQ(second.box.hi[0], 0.11);
  o.frame = 3;
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(path, o); }).find("frame 3 is out of range"), std::string::npos);
  o.frame = -1;
  o.group = "water";
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(path, o); }).find("no group /particles/water; the file has: atoms"),
            std::string::npos);
}

TEST(H5mdSpheres, NoRadiusElementNeedsARadius) {
  const test::TempDir tmp;
  const std::string path = tmp.path("noradius.h5");
  write_foreign(path, false);
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(path); }).find("give the radius with --radius"), std::string::npos);
  H5mdReadOptions o;
  o.radius = 0.0025;
  const porosity::SphereSet s = read_h5md_spheres(path, o);
  ASSERT_EQ(s.size(), 4u);
  for (double r : s.radius) EXPECT_EQ(r, 0.0025);
}

TEST(H5mdSpheres, MissingOrForeignFilesAreErrors) {
  const test::TempDir tmp;
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(tmp.path("none.h5")); }).find("does not exist"), std::string::npos);
  {
    std::ofstream(tmp.path("text.h5")) << "not hdf5";
  }
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(tmp.path("text.h5")); }).find("not an HDF5 file"), std::string::npos);
  {
    hdf5::Handle f = hdf5::create_file(tmp.path("empty.h5"));
    f.close();
  }
  EXPECT_NE(test::error_message([&] { read_h5md_spheres(tmp.path("empty.h5")); }).find("no /particles group"),
            std::string::npos);
}

}  // namespace
}  // namespace sievelab
