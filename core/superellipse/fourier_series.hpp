#pragma once
// Truncated 2D discrete Fourier series of a periodic n x n grid (thesis Eq. 7.11-7.13), with FFTW3.
#include <vector>

namespace sievelab::superellipse {

// One kept coefficient x_pq of the half spectrum FFTW stores for real data (0 <= q <= n/2); the other half is
// its complex conjugate x_{-p,-q}.
struct FourierTerm {
  int p;
  int q;
  double re;
  double im;
};

struct FourierSeries {
  int n = 0;
  double x_max = 0.0;              // largest |x_pq| with (p, q) != (0, 0)
  std::vector<FourierTerm> terms;  // kept half-spectrum coefficients
  // Number of kept terms of the full spectrum (a coefficient and its conjugate count as two, as in Table 7-1).
  int full_spectrum_terms() const;
};

// Eq. 7.11 by FFTW, then Eq. 7.13's selection: keep x_pq when |x_pq| > lambda x_max. Coefficients below
// 1e-12 of the largest one are rounding noise and are dropped even if lambda x_max is smaller (a circle's
// h_max grid is constant and keeps only its mean).
FourierSeries truncated_dft(const std::vector<double>& grid, int n, double lambda);

// Eq. 7.13: the truncated inverse series at the n x n nodes (FFTW inverse, divided by n^2).
std::vector<double> inverse_series(const FourierSeries& series);

}  // namespace sievelab::superellipse
