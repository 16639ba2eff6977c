#include "core/superellipse/fourier_series.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace sievelab::superellipse {

int FourierSeries::full_spectrum_terms() const {
  int count = 0;
  for (const FourierTerm& t : terms) count += (t.q == 0 || 2 * t.q == n) ? 1 : 2;
  return count;
}

namespace {
// RAII for FFTW buffers and plans.
struct FftwBuffer {
  explicit FftwBuffer(std::size_t bytes) : ptr(fftw_malloc(bytes)) {
    if (!ptr) throw std::bad_alloc();
  }
  ~FftwBuffer() { fftw_free(ptr); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  void* ptr;
};
struct FftwPlan {
  explicit FftwPlan(fftw_plan p) : plan(p) {
    if (!plan) throw std::runtime_error("FFTW could not create a plan");
  }
  ~FftwPlan() { fftw_destroy_plan(plan); }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
  fftw_plan plan;
};
}  // namespace

FourierSeries truncated_dft(const std::vector<double>& grid, int n, double lambda) {
  if (n < 2 || grid.size() != static_cast<std::size_t>(n) * n)
    throw std::invalid_argument("truncated_dft: grid has " + std::to_string(grid.size()) +
                                " values, expected n^2 = " + std::to_string(static_cast<long long>(n) * n));
  if (!(lambda > 0.0 && lambda < 1.0))
    throw std::invalid_argument("truncated_dft: lambda must lie in (0, 1), got " + std::to_string(lambda));
  const int nq = n / 2 + 1;
  FftwBuffer in(sizeof(double) * n * n), out(sizeof(fftw_complex) * n * nq);
  auto* x = static_cast<double*>(in.ptr);
  auto* c = static_cast<fftw_complex*>(out.ptr);
  FftwPlan plan(fftw_plan_dft_r2c_2d(n, n, x, c, FFTW_ESTIMATE));
  std::copy(grid.begin(), grid.end(), x);
  fftw_execute(plan.plan);  // Eq. 7.11 (FFTW's forward transform has the same sign and no normalisation)

  FourierSeries s;
  s.n = n;
  double largest = 0.0;
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < nq; ++q) {
      const double m = std::hypot(c[p * nq + q][0], c[p * nq + q][1]);
      largest = std::max(largest, m);
      if (p != 0 || q != 0) s.x_max = std::max(s.x_max, m);
    }
  const double threshold = std::max(lambda * s.x_max, 1e-12 * largest);
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < nq; ++q) {
      const double re = c[p * nq + q][0], im = c[p * nq + q][1];
      if (std::hypot(re, im) > threshold) s.terms.push_back({p, q, re, im});  // delta_pq = 1 (Eq. 7.13)
    }
  return s;
}

std::vector<double> inverse_series(const FourierSeries& s) {
  const int n = s.n, nq = n / 2 + 1;
  FftwBuffer in(sizeof(fftw_complex) * n * nq), out(sizeof(double) * n * n);
  auto* c = static_cast<fftw_complex*>(in.ptr);
  auto* x = static_cast<double*>(out.ptr);
  FftwPlan plan(fftw_plan_dft_c2r_2d(n, n, c, x, FFTW_ESTIMATE));  // plan before filling: planning may clobber
  for (std::size_t k = 0; k < static_cast<std::size_t>(n) * nq; ++k) c[k][0] = c[k][1] = 0.0;
  for (const FourierTerm& t : s.terms) {
    if (t.p < 0 || t.p >= n || t.q < 0 || t.q >= nq)
      throw std::invalid_argument("inverse_series: term (" + std::to_string(t.p) + ", " + std::to_string(t.q) +
                                  ") outside the " + std::to_string(n) + "-point spectrum");
    c[t.p * nq + t.q][0] = t.re;
    c[t.p * nq + t.q][1] = t.im;
  }
  fftw_execute(plan.plan);
  const double scale = 1.0 / (static_cast<double>(n) * n);  // Eq. 7.12's 1/(nm)
  std::vector<double> grid(x, x + static_cast<std::size_t>(n) * n);
  for (double& v : grid) v *= scale;
  return grid;
}

}  // namespace sievelab::superellipse
