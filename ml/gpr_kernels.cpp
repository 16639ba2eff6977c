#include "ml/gpr_kernels.hpp"

#include <cmath>

#include "ml/error.hpp"

namespace sievelab::ml {

std::string kernel_name(GprKernel k) {
  switch (k) {
    case GprKernel::squared_exponential: return "squared_exponential";
    case GprKernel::exponential: return "exponential";
    case GprKernel::matern52: return "matern52";
    case GprKernel::rational_quadratic: return "rational_quadratic";
  }
  return "";
}

GprKernel kernel_from_name(const std::string& name) {
  for (auto k : {GprKernel::squared_exponential, GprKernel::exponential, GprKernel::matern52, GprKernel::rational_quadratic})
    if (kernel_name(k) == name) return k;
  throw MlError("unknown GPR kernel '" + name + "' (expected squared_exponential, exponential, matern52 or rational_quadratic)");
}

int kernel_parameter_count(GprKernel k) { return k == GprKernel::rational_quadratic ? 3 : 2; }

void squared_distances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& D2) {
  const Eigen::VectorXd a2 = A.rowwise().squaredNorm();
  const Eigen::VectorXd b2 = B.rowwise().squaredNorm();
  // |a - b|^2 = |a|^2 + |b|^2 - 2 a.b with one GEMM, clamped at 0 against rounding
  D2.resize(A.rows(), B.rows());
  D2.noalias() = A * B.transpose();
  for (Eigen::Index j = 0; j < D2.cols(); ++j)
    D2.col(j) = (a2.array() + b2(j) - 2.0 * D2.col(j).array()).max(0.0).matrix();
}

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd D2;
  squared_distances(A, B, D2);
  return D2;
}

void kernel_matrix(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2, Eigen::MatrixXd& K) {
  const double inv_l2 = std::exp(-2.0 * theta(0));
  const double sf2 = std::exp(theta(1));
  const auto d2 = D2.array() * inv_l2;  // expression only: no temporary matrix
  K.resize(D2.rows(), D2.cols());
  switch (k) {
    case GprKernel::squared_exponential: K.array() = sf2 * (-0.5 * d2).exp(); return;
    case GprKernel::exponential: K.array() = sf2 * (-d2.sqrt()).exp(); return;
    case GprKernel::matern52: {
      const auto s = (5.0 * d2).sqrt();
      K.array() = sf2 * (1.0 + s + (5.0 / 3.0) * d2) * (-s).exp();
      return;
    }
    case GprKernel::rational_quadratic: {
      const double alpha = std::exp(theta(2));
      K.array() = sf2 * (1.0 + d2 / (2.0 * alpha)).pow(-alpha);
      return;
    }
  }
}

Eigen::MatrixXd kernel_matrix(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2) {
  Eigen::MatrixXd K;
  kernel_matrix(k, theta, D2, K);
  return K;
}

double kernel_gradient_dot(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2, const Eigen::MatrixXd& K,
                           const Eigen::MatrixXd& W, int p) {
  const auto w = W.array();
  if (p == 1) return (w * K.array()).sum();  // d k / d log sf2 = k
  const double inv_l2 = std::exp(-2.0 * theta(0));
  const double sf2 = std::exp(theta(1));
  const auto d2 = D2.array() * inv_l2;
  switch (k) {
    case GprKernel::squared_exponential: return (w * K.array() * d2).sum();          // k r^2 / l^2
    case GprKernel::exponential: return (w * K.array() * d2.sqrt()).sum();           // k r / l
    case GprKernel::matern52: {                                                       // sf2 e^-s s^2 (1 + s) / 3
      const auto s = (5.0 * d2).sqrt();
      return (w * (sf2 / 3.0) * (-s).exp() * (5.0 * d2) * (1.0 + s)).sum();
    }
    case GprKernel::rational_quadratic: {
      const double alpha = std::exp(theta(2));
      const auto b = 1.0 + d2 / (2.0 * alpha);
      if (p == 0) return (w * K.array() * d2 / b).sum();                              // k r^2 / (l^2 b)
      return (w * K.array() * (-alpha * b.log() + d2 / (2.0 * b))).sum();             // d k / d log alpha
    }
  }
  throw MlError("kernel_gradient_dot: parameter index out of range");
}
}  // namespace sievelab::ml
