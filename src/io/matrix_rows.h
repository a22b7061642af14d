// Matrices in reports: a matrix as a list of rows, and a state space (A, B, C, D) as an
// object of four such matrices, declared once (io/result_fields.h) for every report that
// writes one (the DOB's observer, the exported controller).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace rgeso::io {

using MatrixRows = std::vector<std::vector<double>>;

// M as a list of its rows.
MatrixRows rows_of(const Eigen::MatrixXd& M);

// A state space with its matrices as rows; the section that holds it says what its state,
// inputs and outputs are.
struct StateSpaceRows {
  MatrixRows A, B, C, D;

  template <class A_>
  void visit(A_& a) {
    a("A", A, "the state matrix, row by row");
    a("B", B, "the input matrix");
    a("C", C, "the output matrix");
    a("D", D, "the direct feedthrough");
  }
};

// The rows of any state space with Eigen members A, B, C, D.
template <class S>
StateSpaceRows state_space_rows(const S& s) {
  return {rows_of(s.A), rows_of(s.B), rows_of(s.C), rows_of(s.D)};
}

}  // namespace rgeso::io
