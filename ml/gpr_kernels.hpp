#pragma once
// Isotropic covariance functions of the GPR rows of Tables 3-4 / 4-4, parameterised in log space.
// r is the Euclidean distance between standardised feature vectors, l the length scale (sigma_l),
// sf2 = sigma_f^2 the signal variance:
//   squared exponential  k = sf2 exp(-r^2 / (2 l^2))
//   exponential          k = sf2 exp(-r / l)                                  (Eq. 3.10)
//   Matern 5/2           k = sf2 (1 + sqrt5 r/l + 5 r^2 / (3 l^2)) exp(-sqrt5 r/l)
//   rational quadratic   k = sf2 (1 + r^2 / (2 alpha l^2))^-alpha
// Parameters theta = [log l, log sf2] (+ [log alpha] for the rational quadratic).
#include <Eigen/Dense>
#include <string>

namespace sievelab::ml {

enum class GprKernel { squared_exponential, exponential, matern52, rational_quadratic };

std::string kernel_name(GprKernel k);
GprKernel kernel_from_name(const std::string& name);  // throws on an unknown name
int kernel_parameter_count(GprKernel k);

// Squared distances between the rows of A and the rows of B (clamped at 0), into `out` (resized as needed;
// reusing `out` avoids allocating a large matrix per call).
void squared_distances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& out);
Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

// Kernel matrix from squared distances, into K (resized as needed).
void kernel_matrix(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2, Eigen::MatrixXd& K);
Eigen::MatrixXd kernel_matrix(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2);
// sum_ij W_ij dK_ij / d theta(p), from squared distances and the kernel matrix K, without forming dK
// (the trace term of the log-marginal-likelihood gradient).
double kernel_gradient_dot(GprKernel k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& D2, const Eigen::MatrixXd& K,
                           const Eigen::MatrixXd& W, int p);
}  // namespace sievelab::ml
