// Helpers of the dob tests: plants built from rows, the d -> d_hat transfer of a plant
// closed with its observer (computed from the state-space matrices, independently of
// the model's transfer-function formula (5)) and seeded random plants.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <random>

#include "dob/design.h"
#include "test_util.h"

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

// (s + 3) / ((s + 1)(s + 2)(s + 4)) in controllable form with y = 3 x_1 + x_2 and
// y' = 3 x_2 + x_3 measured and d at the input (F = B = e_3): (17) fixes R at the plant's
// zero -3 (issue 27, docs/dob.md).
inline dob::Plant zero_at_three_plant() {
  Matrix A(3, 3), B(3, 1), C(2, 3);
  A << 0, 1, 0, 0, 0, 1, -8, -14, -7;
  B << 0, 0, 1;
  C << 3, 1, 0, 0, 3, 1;
  return dob::Plant{A, B, C, B.col(0)};
}

// prod (s - p) of computed poles against an expected polynomial, coefficient by
// coefficient (relative, tol).
inline void expect_same_polynomial(const std::vector<cplx>& poles, const Polynomial& expected, double tol) {
  const Polynomial got = Polynomial::from_roots(poles);
  ASSERT_EQ(got.degree(), expected.degree());
  for (int k = 0; k <= expected.degree(); ++k)
    EXPECT_TRUE(Close(got[k], expected[k], tol, 1e-300)) << "s^" << k;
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
