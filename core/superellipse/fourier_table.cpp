#include "core/superellipse/fourier_table.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace sievelab::superellipse {

int FourierTableModel::thesis_terms() const {
  return h_max.full_spectrum_terms() + n0x.full_spectrum_terms() + n0y.full_spectrum_terms() +
         n1x.full_spectrum_terms() + n1y.full_spectrum_terms();
}

int FourierTableModel::total_terms() const {
  return thesis_terms() + c0x.full_spectrum_terms() + c0y.full_spectrum_terms();
}

FourierTableModel make_fourier_table(const ShapePair& shapes, const OverlapGrids& db, double lambda) {
  FourierTableModel m;
  m.shapes = shapes;
  m.lambda = lambda;
  m.n = db.n;
  m.h_max = truncated_dft(db.h_max, db.n, lambda);
  m.n0x = truncated_dft(db.n0x, db.n, lambda);
  m.n0y = truncated_dft(db.n0y, db.n, lambda);
  m.n1x = truncated_dft(db.n1x, db.n, lambda);
  m.n1y = truncated_dft(db.n1y, db.n, lambda);
  m.c0x = truncated_dft(db.c0x, db.n, lambda);
  m.c0y = truncated_dft(db.c0y, db.n, lambda);
  return m;
}

FourierTableView FourierTableGrids::view(double length_scale) const {
  return {values.n, interleaved.data(), onset.data(), length_scale};
}

FourierTableGrids evaluate_fourier_table(const FourierTableModel& m) {
  FourierTableGrids t;
  t.values.n = m.n;
  t.values.h_max = inverse_series(m.h_max);
  t.values.n0x = inverse_series(m.n0x);
  t.values.n0y = inverse_series(m.n0y);
  t.values.n1x = inverse_series(m.n1x);
  t.values.n1y = inverse_series(m.n1y);
  t.values.c0x = inverse_series(m.c0x);
  t.values.c0y = inverse_series(m.c0y);
  // The rows theta in [0, pi/2] (and one beyond) and the columns phi in [0, pi) of the full grid: the symmetry
  // classes of fourier_table_lookup.hpp.
  const int n = m.n, rows = table_rows(n), cols = table_cols(n);
  if (n < 4 || n % 2 != 0 || rows > n)
    throw std::invalid_argument("evaluate_fourier_table: grid size must be even and at least 4, got " +
                                std::to_string(n));
  t.interleaved.resize(static_cast<std::size_t>(rows) * cols * kTableComponents);
  t.onset.resize(static_cast<std::size_t>(rows) * cols * 2);
  for (int r = 0; r < rows; ++r)
    for (int q = 0; q < cols; ++q) {
      const std::size_t full = static_cast<std::size_t>(r) * n + q, node = static_cast<std::size_t>(r) * cols + q;
      double* v = &t.interleaved[node * kTableComponents];
      v[0] = t.values.h_max[full];
      v[1] = t.values.n0x[full];
      v[2] = t.values.n0y[full];
      v[3] = t.values.n1x[full];
      v[4] = t.values.n1y[full];
      t.onset[node * 2] = t.values.c0x[full];
      t.onset[node * 2 + 1] = t.values.c0y[full];
    }
  return t;
}

double angle_between_deg(Vec2 p, Vec2 q) { return std::fabs(std::atan2(cross(p, q), dot(p, q))) * 180.0 / M_PI; }

namespace {
struct ErrorAccumulator {
  TableErrors e;
  double d = 1.0;
  void add(double h_ref, double h, Vec2 n0_ref, Vec2 n0, Vec2 n1_ref, Vec2 n1) {
    const double eh = std::fabs(h - h_ref) / d, e0 = angle_between_deg(n0_ref, n0), e1 = angle_between_deg(n1_ref, n1);
    e.mean_h_over_d += eh;
    e.mean_n0_deg += e0;
    e.mean_n1_deg += e1;
    e.max_h_over_d = std::max(e.max_h_over_d, eh);
    e.max_n0_deg = std::max(e.max_n0_deg, e0);
    e.max_n1_deg = std::max(e.max_n1_deg, e1);
    ++e.samples;
  }
  TableErrors finish() {
    if (e.samples > 0) {
      e.mean_h_over_d /= e.samples;
      e.mean_n0_deg /= e.samples;
      e.mean_n1_deg /= e.samples;
    }
    return e;
  }
};
}  // namespace

TableErrors node_errors(const OverlapGrids& db, const FourierTableGrids& table, const Shape& shape_i) {
  const OverlapGrids& t = table.values;
  if (t.n != db.n) throw std::invalid_argument("node_errors: table and database grids differ in size");
  ErrorAccumulator acc;
  acc.d = 2.0 * circumscribed_radius(shape_i);
  for (std::size_t k = 0; k < db.h_max.size(); ++k)
    acc.add(db.h_max[k], t.h_max[k], {db.n0x[k], db.n0y[k]}, {t.n0x[k], t.n0y[k]}, {db.n1x[k], db.n1y[k]},
            {t.n1x[k], t.n1y[k]});
  return acc.finish();
}

TableErrors random_point_errors(const FourierTableModel& model, const FourierTableGrids& table, int samples,
                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  const FourierTableView tv = table.view();
  ErrorAccumulator acc;
  acc.d = 2.0 * circumscribed_radius(model.shapes.i);
  for (int s = 0; s < samples; ++s) {
    const double theta = angle(rng), phi = angle(rng);
    const OverlapParameters ref = exact_overlap_parameters(model.shapes.i, model.shapes.j, theta, phi);
    if (!ref.ok()) throw std::runtime_error("random_point_errors: exact solve failed at a sample point");
    const OverlapParameters tab = table_overlap_parameters(tv, theta, phi);
    acc.add(ref.h_max, tab.h_max, ref.n0, tab.n0, ref.n1, tab.n1);
  }
  return acc.finish();
}

}  // namespace sievelab::superellipse
