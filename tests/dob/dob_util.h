// Helpers of the dob tests: plants built from rows, the d -> d_hat transfer of a plant
// closed with its observer (computed from the state-space matrices, independently of
// the model's transfer-function formula (5)) and seeded random plants.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <random>

#include "dob/design.h"

namespace rgeso::test {

using dob::Matrix;
using dob::Vector;
using cplx = std::complex<double>;

inline dob::StateSpaceForm form_of(const Matrix& A, const Matrix& B, const Matrix& C, const Vector& F) {
  dob::Plant p{A, B, C, F};
  return dob::plant_form(p);
}

// The plant x' = A x + B u + F d, y = C x with the observer (15) on [u; y]: the transfer
// from d (u = 0) or from input j of u (d = 0) to d_hat, at s.
inline cplx to_d_hat(const dob::DobDesign& d, cplx s, int u_input = -1) {
  const dob::Plant& p = d.plant;
  const int n = p.n(), no = static_cast<int>(d.observer.A.rows());
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n + no, n + no);
  A.topLeftCorner(n, n) = p.A.cast<cplx>();
  A.bottomLeftCorner(no, n) = (d.observer.B.rightCols(p.l()) * p.C).cast<cplx>();
  A.bottomRightCorner(no, no) = d.observer.A.cast<cplx>();
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n + no);
  if (u_input < 0) {
    b.head(n) = p.F.cast<cplx>();
  } else {
    b.head(n) = p.B.col(u_input).cast<cplx>();
    b.tail(no) = d.observer.B.col(u_input).cast<cplx>();
  }
  Eigen::RowVectorXcd c(n + no);
  c.head(n) = (d.observer.D.row(0).tail(p.l()) * p.C).cast<cplx>();
  c.tail(no) = d.observer.C.row(0).cast<cplx>();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n + no, n + no) - A;
  cplx direct = 0.0;
  if (u_input >= 0) direct = d.observer.D(0, u_input);
  return (c * M.partialPivLu().solve(b))(0) + direct;
}

// A random plant with entries N(0, 1) (A shifted by -shift I).
inline dob::Plant random_plant(std::mt19937& gen, int n, int m, int l, double shift = 0.0) {
  std::normal_distribution<double> N(0.0, 1.0);
  auto random = [&](int r, int c) {
    Matrix M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = N(gen);
    return M;
  };
  dob::Plant p;
  p.A = random(n, n) - shift * Matrix::Identity(n, n);
  p.B = random(n, m);
  p.C = random(l, n);
  p.F = random(n, 1).col(0);
  return p;
}

}  // namespace rgeso::test
