// The superellipse kernels inside a Kokkos parallel_for on the default execution space: the exact solver, the
// table lookup (grids copied into a View) and the Table 7-2 force give the same numbers as the same functions
// called on the host (bitwise for Serial/OpenMP; 1e-12 leaves room for fused multiply-add on a GPU).
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <vector>

#include "core/superellipse/fourier_table.hpp"
#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/contact_force.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"

namespace se = sievelab::superellipse;

namespace {
// The kernel lives in a free function: nvcc refuses an extended lambda inside a TEST body (a private member).
void run_contacts(int n, const Kokkos::View<se::Body*>& vi, const Kokkos::View<se::Body*>& vj,
                  const se::FourierTableView& tv, const se::PairMaterial& mat, const Kokkos::View<double*>& depth_exact,
                  const Kokkos::View<double*>& depth_table, const Kokkos::View<double*>& force_x) {
  Kokkos::parallel_for(
      "superellipse_contacts", n, KOKKOS_LAMBDA(const int k) {
        const se::ContactGeometry g = se::solve_common_normal(vi(k), vj(k));
        depth_exact(k) = g.ok() ? g.depth : -1.0;
        depth_table(k) = se::table_contact(tv, vi(k), vj(k)).depth;
        const se::ParticleState2D pi{vi(k).shape, vi(k).position, vi(k).angle, {0.0, 0.0}, 0.0, 1.0};
        const se::ParticleState2D pj{vj(k).shape, vj(k).position, vj(k).angle, {-0.1, 0.0}, 0.0, 1.0};
        double xi = 0.0;
        force_x(k) = se::contact_force(pi, pj, g, mat, 1e-5, xi).force_i.x;
      });
}
}  // namespace

TEST(SuperellipseKernels, SameResultsInsideParallelFor) {
  Kokkos::ScopeGuard guard;
  const se::Shape s = se::make_shape(2.5, 2.0);
  const se::ShapePair pair{s, s};
  const se::FourierTableGrids grids =
      se::evaluate_fourier_table(se::make_fourier_table(pair, se::build_overlap_database(pair, 36), 0.02));
  const int n = 64;
  std::vector<se::Body> bi(n), bj(n);
  for (int k = 0; k < n; ++k) {
    const double theta = 0.37 * k, phi = 0.91 * k, ai = 0.13 * k;
    const se::OnsetResult on = se::onset_contact(s, s, theta, phi);
    ASSERT_TRUE(on.ok());
    bi[k] = {s, {0.1 * k, -0.05 * k}, ai};
    bj[k] = {s, bi[k].position + (0.97 * on.h_max) * se::unit_from_angle(theta + ai), ai + phi};
  }
  using View = Kokkos::View<double*>;
  View depth_exact("depth_exact", n), depth_table("depth_table", n), force_x("force_x", n);
  Kokkos::View<se::Body*> vi("bi", n), vj("bj", n);
  Kokkos::View<double*> nodes("nodes", grids.interleaved.size());
  {
    auto hi = Kokkos::create_mirror_view(vi), hj = Kokkos::create_mirror_view(vj);
    auto hn = Kokkos::create_mirror_view(nodes);
    for (int k = 0; k < n; ++k) {
      hi(k) = bi[k];
      hj(k) = bj[k];
    }
    for (std::size_t k = 0; k < grids.interleaved.size(); ++k) hn(k) = grids.interleaved[k];
    Kokkos::deep_copy(vi, hi);
    Kokkos::deep_copy(vj, hj);
    Kokkos::deep_copy(nodes, hn);
  }
  const se::FourierTableView tv{grids.values.n, nodes.data(), nullptr, 1.0};
  const se::PairMaterial mat{1e7, 0.29, 1e7, 0.29, 0.3, 0.3, 0.3, 0.005};
  run_contacts(n, vi, vj, tv, mat, depth_exact, depth_table, force_x);
  auto he = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), depth_exact);
  auto ht = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), depth_table);
  auto hf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), force_x);
  const se::FourierTableView host_tv = grids.view();
  for (int k = 0; k < n; ++k) {
    const se::ContactGeometry g = se::solve_common_normal(bi[k], bj[k]);
    ASSERT_TRUE(g.ok());
    EXPECT_NEAR(he(k), g.depth, 1e-12);
    EXPECT_NEAR(ht(k), se::table_contact(host_tv, bi[k], bj[k]).depth, 1e-12);
    const se::ParticleState2D pi{s, bi[k].position, bi[k].angle, {0.0, 0.0}, 0.0, 1.0};
    const se::ParticleState2D pj{s, bj[k].position, bj[k].angle, {-0.1, 0.0}, 0.0, 1.0};
    double xi = 0.0;
    const double fx = se::contact_force(pi, pj, g, mat, 1e-5, xi).force_i.x;
    EXPECT_NEAR(hf(k), fx, 1e-12 * (1.0 + std::fabs(fx)));
  }
}
