// The host's vectorised kick-drift (kokkos_kernels/integrate_chunked.hpp, SimOptions::kick_drift_chunks)
// against the row-at-a-time kernel GPUs launch: every row's update is the same arithmetic (one function,
// KickDriftKernel::row) and rows are independent, so positions, velocities and spins must agree bit for bit
// on every host backend, over steps with rebuilds (the monitor's largest displacement decides them: a wrong
// one shows as a different rebuild count). A work item of rows left out or run twice would show at once.
#include <gtest/gtest.h>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {

constexpr bool kHost = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;

void expect_chunked_equals_rows(bool lock_rotation) {
  // A GPU launches the row kernel for both settings, and its atomic force sums make two identical runs
  // differ in round-off: there is no second kernel to compare (the CUDA run of 2026-12-21 showed it).
  if (!kHost) GTEST_SKIP() << "GPU backends launch the row-at-a-time kick-drift only";
  const SystemSpec spec = falling_spheres_on_a_floor();
  SimOptions o = test_options();
  o.lock_rotation = lock_rotation;
  o.kick_drift_chunks = 0;
  Simulation rows(spec, o);
  o.kick_drift_chunks = 1;
  Simulation chunks(spec, o);
  rows.step(300);
  chunks.step(300);
  EXPECT_GT(chunks.rebuilds(), 1);
  EXPECT_EQ(rows.rebuilds(), chunks.rebuilds());
  const HostSnapshot a = rows.snapshot(), b = chunks.snapshot();
  ASSERT_EQ(a.size(), b.size());
  long differ = 0, spinning = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      differ += (a.x[i][c] != b.x[i][c]) + (a.v[i][c] != b.v[i][c]) + (a.w[i][c] != b.w[i][c]);
      spinning += a.w[i][c] != 0.0;
    }
  EXPECT_EQ(differ, 0) << "components of x, v, w that differ";
  EXPECT_GT(spinning, 0);  // the spins are there to compare (locked: the initial ones, kept)
}
}  // namespace

// (the first step of each is the one without the closing kick: both tags of each rotation switch run)
TEST(KickDrift, ChunkedEqualsRowByRowBitForBit) { expect_chunked_equals_rows(false); }
TEST(KickDrift, ChunkedEqualsRowByRowBitForBitWithRotationLocked) { expect_chunked_equals_rows(true); }
