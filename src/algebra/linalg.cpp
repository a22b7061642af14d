#include "algebra/linalg.h"

#include <cmath>
#include <limits>

#include "algebra/errors.h"

namespace rgeso {

Eigen::MatrixXd balance(const Eigen::MatrixXd& a_in, Eigen::VectorXd* scaling) {
  Eigen::MatrixXd a = a_in;
  const Eigen::Index n = a.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  constexpr double radix = 2.0;
  bool converged = false;
  for (int sweep = 0; sweep < 200 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(a(j, i));
        r += std::abs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double g = r / radix, f = 1.0;
      const double s = c + r;
      while (c < g) { f *= radix; c *= radix * radix; }
      g = r * radix;
      while (c > g) { f /= radix; c /= radix * radix; }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        d(i) *= f;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  if (scaling) *scaling = d;
  return a;
}

std::vector<std::complex<double>> eigenvalues_balanced(const Eigen::MatrixXd& a) {
  std::vector<std::complex<double>> out;
  if (a.rows() == 0) return out;
  if (!a.allFinite()) throw NumericalError("eigenvalues: matrix has non-finite entries");
  Eigen::EigenSolver<Eigen::MatrixXd> es(balance(a), /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) throw NumericalError("eigenvalues: QR iteration did not converge");
  const auto& ev = es.eigenvalues();
  out.reserve(static_cast<std::size_t>(ev.size()));
  for (Eigen::Index i = 0; i < ev.size(); ++i) out.push_back(ev(i));
  return out;
}

CheckedEigenvalues eigenvalues_with_bounds(const Eigen::MatrixXd& a) {
  CheckedEigenvalues out;
  const Eigen::Index n = a.rows();
  if (n == 0) return out;
  if (!a.allFinite()) throw NumericalError("eigenvalues: matrix has non-finite entries");
  const Eigen::MatrixXd b = balance(a);
  Eigen::EigenSolver<Eigen::MatrixXd> es(b, /*computeEigenvectors=*/true);
  if (es.info() != Eigen::Success) throw NumericalError("eigenvalues: QR iteration did not converge");
  const Eigen::MatrixXcd v = es.eigenvectors();
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd bc = b.cast<std::complex<double>>();
  const double floor = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * b.norm();
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
  const Eigen::MatrixXcd w = lu.inverse();  // rows: left eigenvectors y_i^H with y_i^H v_i = 1
  const bool invertible = w.allFinite() && (w * v - Eigen::MatrixXcd::Identity(n, n)).norm() < 1e-6;
  for (Eigen::Index i = 0; i < n; ++i) {
    out.values.push_back(lambda(i));
    const double vn = v.col(i).norm();
    const double beta = (bc * v.col(i) - lambda(i) * v.col(i)).norm() / vn;
    const double kappa = invertible ? w.row(i).norm() * vn : INFINITY;
    out.error_bound.push_back(std::isfinite(kappa) ? kappa * std::max(beta, floor) : INFINITY);
  }
  return out;
}

}  // namespace rgeso
