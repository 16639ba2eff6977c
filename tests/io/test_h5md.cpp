// H5MD snapshots: what is written comes back bit for bit, and bad frames are refused before anything is written.
#include "core/io/h5md.hpp"
#include "tests/io/io_test_util.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace sievelab {
namespace {

using test::sample_frame;
using test::TempDir;

// Every field compared with == (doubles too: the file must hold exactly what was written).
void expect_same(const ParticleFrame& a, const ParticleFrame& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.box_lo, b.box_lo);
  EXPECT_EQ(a.box_hi, b.box_hi);
  EXPECT_EQ(a.periodic, b.periodic);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.class_id, b.class_id);
  EXPECT_EQ(a.scene_id, b.scene_id);
}

TEST(H5md, RoundTripIsBitExact) {
  TempDir tmp;
  const ParticleFrame frame = sample_frame(5);
  write_h5md_frame(tmp.path("f.h5"), frame, H5mdMeta{});
  const ParticleFrame back = read_h5md_frame(tmp.path("f.h5"));
  ASSERT_EQ(back.size(), 5u);
  expect_same(back, frame);
}

TEST(H5md, BoxCornersComeBackExactlyNotAsLoPlusEdges) {
  // -0.1 + (0.3 - -0.1) is 0.30000000000000004: the reader must return the stored hi, not lo + edges.
  ASSERT_NE(-0.1 + (0.3 - -0.1), 0.3);
  TempDir tmp;
  write_h5md_frame(tmp.path("f.h5"), sample_frame(), H5mdMeta{});
  EXPECT_EQ(read_h5md_frame(tmp.path("f.h5")).box_hi[0], 0.3);
}

TEST(H5md, FramesWithoutOptionalVectorsRoundTripAsEmpty) {
  TempDir tmp;
  ParticleFrame frame = sample_frame(3);
  frame.velocity.clear();
  frame.omega.clear();
  frame.force.clear();
  write_h5md_frame(tmp.path("f.h5"), frame, H5mdMeta{});
  const ParticleFrame back = read_h5md_frame(tmp.path("f.h5"));
  EXPECT_TRUE(back.velocity.empty());
  EXPECT_TRUE(back.omega.empty());
  EXPECT_TRUE(back.force.empty());
  expect_same(back, frame);
}

TEST(H5md, OnlySomeOptionalVectorsStored) {
  TempDir tmp;
  ParticleFrame frame = sample_frame(3);
  frame.omega.clear();
  write_h5md_frame(tmp.path("f.h5"), frame, H5mdMeta{});
  const ParticleFrame back = read_h5md_frame(tmp.path("f.h5"));
  EXPECT_EQ(back.velocity, frame.velocity);
  EXPECT_TRUE(back.omega.empty());
  EXPECT_EQ(back.force, frame.force);
}

TEST(H5md, ZeroParticlesRoundTrip) {
  TempDir tmp;
  const ParticleFrame frame = sample_frame(0);
  write_h5md_frame(tmp.path("empty.h5"), frame, H5mdMeta{});
  const ParticleFrame back = read_h5md_frame(tmp.path("empty.h5"));
  EXPECT_EQ(back.size(), 0u);
  expect_same(back, frame);
}

TEST(H5md, LargeCompressedFrameRoundTrips) {
  // Above the compression threshold, with a partial last chunk.
  TempDir tmp;
  const ParticleFrame frame = sample_frame(70001);
  write_h5md_frame(tmp.path("big.h5"), frame, H5mdMeta{});
  expect_same(read_h5md_frame(tmp.path("big.h5")), frame);
}

TEST(H5md, MismatchedLengthsAreRefusedAndNothingIsWritten) {
  const std::vector<std::pair<const char*, std::function<void(ParticleFrame&)>>> breakages = {
      {"velocity", [](ParticleFrame& f) { f.velocity.pop_back(); }},
      {"omega", [](ParticleFrame& f) { f.omega.push_back({0, 0, 0}); }},
      {"force", [](ParticleFrame& f) { f.force.resize(1); }},
      {"radius", [](ParticleFrame& f) { f.radius.clear(); }},
      {"id", [](ParticleFrame& f) { f.id.pop_back(); }},
      {"class_id", [](ParticleFrame& f) { f.class_id.push_back(1); }},
      {"scene_id", [](ParticleFrame& f) { f.scene_id.clear(); }},
  };
  for (const auto& [name, breakage] : breakages) {
    SCOPED_TRACE(name);
    TempDir tmp;
    ParticleFrame frame = sample_frame(4);
    breakage(frame);
    try {
      write_h5md_frame(tmp.path("f.h5"), frame, H5mdMeta{});
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_TRUE(tmp.entries().empty());
  }
}

}  // namespace
}  // namespace sievelab
