// Plants in state space for the low-order DOB (docs/dob.md): x' = A x + B u + F d,
// y = C x, with x in R^n, u in R^m, a scalar disturbance d and y in R^l. The config form
// keeps the matrices as lists of rows (vectors of vectors) so that the declared-field
// machinery reads, writes and documents them; make_plant() checks the dimensions and
// turns them into Eigen matrices.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "algebra/fields.h"
#include "algebra/polynomial.h"

namespace rgeso::dob {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

// The matrices as written: A (n x n), B (n x m), C (l x n) as lists of rows, F as the n
// entries of the column.
struct StateSpaceForm {
  std::vector<std::vector<double>> A, B, C;
  std::vector<double> F;

  template <class Archive>
  void visit(Archive& a) {
    a("A", A, "state matrix (n x n), a list of n rows of n numbers", "", any_value().required().non_empty());
    a("B", B, "input matrix (n x m), a list of n rows of m numbers", "", any_value().required().non_empty());
    a("C", C, "measured outputs (l x n, full row rank), a list of l rows of n numbers", "",
      any_value().required().non_empty());
    a("F", F, "disturbance column (n numbers, not all zero; or n rows of one number): x' = A x + B u + F d", "",
      any_value().required().non_empty().column_form());
  }
};

struct Plant {
  Matrix A, B, C;
  Vector F;
  int n() const { return static_cast<int>(A.rows()); }
  int m() const { return static_cast<int>(B.cols()); }
  int l() const { return static_cast<int>(C.rows()); }
};

// The plant of `form`, checked: A square and non-empty, B with n rows of one common
// length m >= 1, C with rows of n entries, F with n entries, every entry finite, F not
// zero and C of full row rank l (singular values above rank_tolerance times the
// largest). Errors are InvalidArgument naming the matrix and the row below `field`
// (plant.state_space.A.2: the third row of A).
Plant make_plant(const StateSpaceForm& form, const std::string& field = "plant.state_space",
                 double rank_tolerance = 1e-9);

// The plant num/den (ascending coefficients, deg num < deg den) in controllable
// canonical form with the disturbance at the input and y, y', ..., y^(q-1) measured:
// den made monic, x = [z, z', ..., z^(N-1)] with den(s) z = u + d, so A is the companion
// matrix of den, B = F = e_N, and C has the rows c, c A, ..., c A^(q-1) with c the
// coefficients of num (y = c x). Row i is y^(i) exactly while c A^(i-1) B = 0, i.e. for
// i < r = deg den - deg num; InvalidArgument at `field` when q > r (a measured
// derivative would contain u) or q < 1.
Plant controllable_form(const Polynomial& num, const Polynomial& den, int q, const std::string& field);

// The form of a plant (make_plant's inverse).
StateSpaceForm plant_form(const Plant& p);

// Numerical rank: the number of singular values above tol * sigma_max (0 for a zero or
// empty matrix).
int numerical_rank(const Matrix& M, double tol);

// Moore-Penrose pseudoinverse through the SVD, singular values at or below tol * size
// taken as zero; size is sigma_max of M unless given (the size of the data M was cut
// from, when M alone cannot tell rounding from a small value).
Matrix pseudo_inverse(const Matrix& M, double tol, double size = 0.0);

}  // namespace rgeso::dob
