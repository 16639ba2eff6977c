// Particles added and removed during a run, and checkpoints: after add_particles and apply_sinks the
// contact history of every surviving pair is the one it had; a restart from save_state continues the run
// exactly (bit for bit on Serial, where the kernels' summation order is fixed).
#include <gtest/gtest.h>

#include <map>

#include "tests/common/backend.hpp"
#include "core/errors.hpp"
#include "core/io/archive.hpp"
#include "core/scenes/settle.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;

namespace {

using PairHistory = std::map<std::pair<int, int>, std::array<double, 3>>;

// Tangential history of every listed pair, keyed by the tags (lower first, sign as stored for i < j).
PairHistory pair_history(const Simulation& sim) {
  const auto tags = sim.permutation_tags();
  const HostListRows list = host_rows(sim.neighbors(), sim.size());
  PairHistory out;
  for (int i = 0; i < sim.size(); ++i)
    for (int e = list.start[i]; e < list.start[i + 1]; ++e) {
      const int j = list.partner[e];
      std::array<double, 3> h = list.xi[e];
      int a = tags[i], b = tags[j];
      if (a > b) {
        std::swap(a, b);
        for (auto& c : h) c = -c;
      }
      if (h[0] != 0 || h[1] != 0 || h[2] != 0) out[{a, b}] = h;
    }
  return out;
}

SystemSpec vibrated_settle(int n) {
  SettleParams p;
  p.n = n;
  p.side = 0.012;
  SystemSpec s = settle_scene(p);
  set_vibration(s.walls[0], 2e-4, 40.0, {0, 0, 1}, 0.02);
  return s;
}


}  // namespace

TEST(DynamicParticles, AddKeepsHistoryAndContinuesTags) {
  Simulation sim(settle_scene([] { SettleParams p; p.n = 200; p.side = 0.012; return p; }()), test::test_options());
  sim.step(4000);
  const PairHistory before = pair_history(sim);
  ASSERT_GT(before.size(), 50u) << "the settled bed should have sliding contacts with history";
  ParticleSpec q;
  q.radius = 1e-3;
  q.x = {0.006, 0.006, 0.03};
  std::vector<ParticleSpec> more{q, q};
  more[1].x = {0.003, 0.003, 0.03};
  const int first = sim.add_particles(more);
  EXPECT_EQ(first, 200);
  EXPECT_EQ(sim.size(), 202);
  EXPECT_EQ(sim.next_tag(), 202);
  EXPECT_EQ(pair_history(sim), before);
  const HostSnapshot h = sim.snapshot();
  ASSERT_EQ(h.size(), 202u);
  EXPECT_EQ(h.tag[201], 201);
  EXPECT_DOUBLE_EQ(h.x[201][2], 0.03);
  // the new ones fall onto the bed: they interact
  sim.step(3000);
  EXPECT_LT(sim.snapshot().x[200][2], 0.03 - 1e-3);
}

TEST(DynamicParticles, SinkRemovesRecordsAndKeepsTheRest) {
  SettleParams p;
  p.n = 200;
  p.side = 0.012;
  Simulation sim(settle_scene(p), test::test_options());
  sim.step(4000);
  // two extra particles high above the bed; a sink above z = 0.05 takes them
  ParticleSpec q;
  q.radius = 1e-3;
  q.x = {0.006, 0.006, 0.08};
  q.v = {0, 0, 1.0};
  std::vector<ParticleSpec> extra{q, q};
  extra[1].x = {0.002, 0.01, 0.09};
  sim.add_particles(extra);
  const PairHistory before = pair_history(sim);
  Sink above;
  above.above = 0.05;
  const auto removed = sim.apply_sinks({Sink{}, above});
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_EQ(removed[0].tag, 200);
  EXPECT_EQ(removed[1].tag, 201);
  EXPECT_EQ(removed[0].sink, 1);
  EXPECT_DOUBLE_EQ(removed[1].x[2], 0.09);
  EXPECT_EQ(sim.size(), 200);
  EXPECT_EQ(pair_history(sim), before);
  EXPECT_TRUE(sim.apply_sinks({above}).empty());
  // tags are not reused
  EXPECT_EQ(sim.add_particles({q}), 202);
}

TEST(DynamicParticles, WallsAndSinksSelectClasses) {
  // A floor that only class 0 feels: a class-1 sphere falls through it into a sink below; class 0 rests.
  test::Props pr;
  pr.gamma_n = 0.5;
  SystemSpec s = test::empty_system(pr, 0.05);
  s.gravity = {0, 0, -9.81};
  Wall floor = plane_wall({0, 0, 0}, {0, 0, 1}, 0);
  floor.class_mask = 1u << 0;
  s.add_wall(floor);
  ParticleSpec a = test::sphere(pr, {-0.01, 0, 0.002});
  ParticleSpec b = test::sphere(pr, {0.01, 0, 0.002});
  b.class_id = 1;
  s.add_particle(a);
  s.add_particle(b);
  Simulation sim(s, test::test_options());
  Sink below;
  below.below = -0.02;
  below.class_mask = 1u << 1;
  std::vector<RemovedParticle> gone;
  for (int k = 0; k < 200 && gone.empty(); ++k) {
    sim.step(100);
    gone = sim.apply_sinks({below});
  }
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].tag, 1);
  EXPECT_EQ(gone[0].class_id, 1);
  EXPECT_LT(gone[0].x[2], -0.02);
  const HostSnapshot h = sim.snapshot();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(h.x[0][2], pr.radius, 0.05 * pr.radius);  // resting on the floor (overlap below 5 % of r)
}

namespace {

// The same insertions and removals at the same steps in every run of the checkpoint tests.
void run_events(Simulation& sim, long from, long to) {
  for (long k = from; k < to; k += 500) {
    sim.step(500);
    if (k + 500 == 3000) {
      ParticleSpec q;
      q.radius = 1e-3;
      q.x = {0.006, 0.006, 0.045};  // above the falling lattice, thrown up into the sink
      q.v = {0, 0, 3.0};
      sim.add_particles({q});
    }
    Sink high;
    high.above = 0.05;
    sim.apply_sinks({high});
  }
}

// Largest difference in position, velocity and angular velocity between two snapshots of the same
// particles (rows matched by tag).
std::array<double, 3> max_difference(const HostSnapshot& a, const HostSnapshot& b) {
  std::map<int, std::size_t> row;
  for (std::size_t j = 0; j < b.size(); ++j) row[b.tag[j]] = j;
  std::array<double, 3> d{0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = row.at(a.tag[i]);
    for (int c = 0; c < 3; ++c) {
      d[0] = std::max(d[0], std::fabs(a.x[i][c] - b.x[j][c]));
      d[1] = std::max(d[1], std::fabs(a.v[i][c] - b.v[j][c]));
      d[2] = std::max(d[2], std::fabs(a.w[i][c] - b.w[j][c]));
    }
  }
  return d;
}

// The run from step 2000 to 5000 after `change` was applied to the state at step 2000: how far a
// disturbance at the checkpoint's moment carries by the end.
template <class Change>
HostSnapshot run_changed_at_2000(const SystemSpec& spec, Change change) {
  Simulation sim(spec, test::test_options());
  run_events(sim, 0, 2000);
  change(sim);
  run_events(sim, 2000, 5000);
  return sim.snapshot();
}

// Every velocity changed by a few units in the last place: the size of what unordered summation does.
void nudge_velocities(Simulation& sim) {
  const HostSnapshot h = sim.snapshot();
  for (std::size_t i = 0; i < h.size(); ++i)
    sim.set_velocity(h.tag[i], {h.v[i][0] * (1 + 1e-15), h.v[i][1] * (1 - 1e-15), h.v[i][2] * (1 + 2e-15)});
}

}  // namespace

TEST(Checkpoint, RestartContinuesExactly) {
  const SystemSpec spec = vibrated_settle(240);
  Simulation ref(spec, test::test_options());
  run_events(ref, 0, 2000);
  ArchiveWriter w;
  ref.save_state(w);
  const std::string bytes = w.bytes();
  run_events(ref, 2000, 5000);

  Simulation restarted(spec, test::test_options());
  restarted.load_state(ArchiveReader(bytes, "test checkpoint"));
  EXPECT_EQ(restarted.steps(), 2000);
  run_events(restarted, 2000, 5000);

  const HostSnapshot a = ref.snapshot(), b = restarted.snapshot();
  ASSERT_EQ(a.size(), 240u);  // the thrown particle came and went
  EXPECT_EQ(ref.next_tag(), 241);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(ref.time(), restarted.time());
  if (test::is_serial()) {  // the kernels' summation order is fixed: bit for bit, history and rebuilds too
    EXPECT_EQ(a.tag, b.tag);
    EXPECT_EQ(max_difference(a, b), (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(pair_history(ref), pair_history(restarted));
    EXPECT_EQ(ref.rebuilds(), restarted.rebuilds());
    return;
  }
  // Threads and GPUs sum contact forces in a varying order, and the restarted run re-sorts its particles
  // at another step, so the two runs part by round-off that the bed amplifies (on an H100: 6e-9 m in
  // position, 2e-5 m/s, 0.08 rad/s after 3000 steps). The bound is what round-off does to this bed: the
  // same run with every velocity nudged by 1e-15 at the checkpoint's step (on Serial 1.9e-7 m, 9e-5 m/s,
  // 0.1 rad/s), with a factor 3 because chaos spreads by run. A lost contact history is 25-90 times that
  // (LostHistoryIsFarAboveRoundOff), so the bound still catches a restart that drops state.
  const std::array<double, 3> restart = max_difference(a, b);
  const std::array<double, 3> roundoff = max_difference(a, run_changed_at_2000(spec, nudge_velocities));
  const char* what[3] = {"position (m)", "velocity (m/s)", "angular velocity (rad/s)"};
  for (int q = 0; q < 3; ++q) EXPECT_LE(restart[q], 3.0 * roundoff[q]) << what[q];
}

// What the tolerance above must tell apart: a restart that forgot the tangential history moves the bed
// far more than round-off does.
TEST(Checkpoint, LostHistoryIsFarAboveRoundOff) {
  // In mixed precision FP32 rounding alone decorrelates this vibrated bed within the 3000 steps as much as a
  // lost history does (both 4.5e-6 m in position on Serial): there is nothing for the bound to tell apart.
  if (test::test_options().precision == Precision::Mixed)
    GTEST_SKIP() << "FP32 round-off moves this bed as much as a lost history (issue 9, mixed precision)";
  const SystemSpec spec = vibrated_settle(240);
  const HostSnapshot ref = run_changed_at_2000(spec, [](Simulation&) {});
  const auto roundoff = max_difference(ref, run_changed_at_2000(spec, nudge_velocities));
  const auto lost = max_difference(ref, run_changed_at_2000(spec, [](Simulation& s) { s.reset_history(); }));
  const char* what[3] = {"position (m)", "velocity (m/s)", "angular velocity (rad/s)"};
  for (int q = 0; q < 3; ++q) EXPECT_GT(lost[q], 10.0 * roundoff[q]) << what[q];
}

TEST(Checkpoint, RejectsAnotherScene) {
  Simulation a(vibrated_settle(100), test::test_options());
  ArchiveWriter w;
  a.save_state(w);
  SettleParams p;
  p.n = 100;
  p.side = 0.012;
  p.diameter = 0.0015;  // different dt rule and cut-off
  Simulation b(settle_scene(p), test::test_options());
  EXPECT_THROW(b.load_state(ArchiveReader(w.bytes(), "x")), InputError);
  EXPECT_THROW(ArchiveReader("not an archive", "file.ckpt"), InputError);
}

