// Dense eigenvalues with Parlett-Reinsch balancing.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace rgeso {

// Diagonal similarity D^-1 A D with powers of two (exact), making row and column norms
// comparable (Parlett & Reinsch 1969; the scheme LAPACK's xGEBAL uses).
// Returns the balanced matrix; `scaling` receives diag(D).
Eigen::MatrixXd balance(const Eigen::MatrixXd& a, Eigen::VectorXd* scaling = nullptr);

// Eigenvalues of the balanced matrix. Throws NumericalError if Eigen reports failure
// (Eigen's own checks are asserts that vanish in release builds).
std::vector<std::complex<double>> eigenvalues_balanced(const Eigen::MatrixXd& a);

// Eigenvalues of the balanced matrix with a first-order bound on the error of each:
// error_bound[i] = kappa_i * max(beta_i, n eps ||B||_F), with B the balanced matrix,
// beta_i = ||B v_i - lambda_i v_i|| / ||v_i|| the backward error of the computed pair and
// kappa_i = ||y_i|| ||v_i|| / |y_i^H v_i| its condition number (left vectors: the rows of
// V^-1). A defective or nearly defective eigenvalue has a huge (or infinite) bound.
struct CheckedEigenvalues {
  std::vector<std::complex<double>> values;
  std::vector<double> error_bound;  // absolute, in the units of the eigenvalues
};
CheckedEigenvalues eigenvalues_with_bounds(const Eigen::MatrixXd& a);

}  // namespace rgeso
