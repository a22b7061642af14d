#include "dob/plant.h"

#include <cmath>

#include "algebra/errors.h"

namespace rgeso::dob {
namespace {

// Rows of `rows` as a rows.size() x cols matrix; each row must have `cols` entries
// (cols < 0: the first row's length, which must be >= 1).
Matrix matrix_of(const std::vector<std::vector<double>>& rows, int cols, const std::string& field,
                 const std::string& what) {
  if (rows.empty()) throw InvalidArgument(field, "must not be empty");
  if (cols < 0) cols = static_cast<int>(rows.front().size());
  if (cols < 1) throw InvalidArgument(field_path(field, 0), "must not be empty");
  Matrix M(static_cast<Eigen::Index>(rows.size()), cols);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row = field_path(field, i);
    if (static_cast<int>(rows[i].size()) != cols)
      throw InvalidArgument(row, "must have " + std::to_string(cols) + " entries (" + what + "), got " +
                                     std::to_string(rows[i].size()));
    for (int j = 0; j < cols; ++j) {
      const double v = rows[i][static_cast<std::size_t>(j)];
      if (!std::isfinite(v)) throw InvalidArgument(field_path(row, static_cast<std::size_t>(j)), "must be finite");
      M(static_cast<Eigen::Index>(i), j) = v;
    }
  }
  return M;
}

}  // namespace

int numerical_rank(const Matrix& M, double tol) {
  if (M.size() == 0) return 0;
  const Eigen::JacobiSVD<Matrix> svd(M);
  const Vector& s = svd.singularValues();
  if (s.size() == 0 || !(s(0) > 0.0)) return 0;
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > tol * s(0)) ++r;
  return r;
}

Matrix pseudo_inverse(const Matrix& M, double tol, double size) {
  Matrix P = Matrix::Zero(M.cols(), M.rows());
  if (M.size() == 0) return P;
  const Eigen::JacobiSVD<Matrix> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vector& s = svd.singularValues();
  if (s.size() == 0 || !(s(0) > 0.0)) return P;
  const double floor = tol * (size > 0.0 ? size : s(0));
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > floor) P += svd.matrixV().col(i) * (svd.matrixU().col(i).transpose() / s(i));
  return P;
}

Plant make_plant(const StateSpaceForm& f, const std::string& field, double rank_tolerance) {
  Plant p;
  p.A = matrix_of(f.A, -1, field_path(field, "A"), "A is n x n");
  const int n = static_cast<int>(p.A.cols());
  if (p.A.rows() != p.A.cols())
    throw InvalidArgument(field_path(field, "A"), "must be square: " + std::to_string(f.A.size()) + " rows of " +
                                                      std::to_string(n) + " entries");
  if (static_cast<int>(f.B.size()) != n)
    throw InvalidArgument(field_path(field, "B"), "must have n = " + std::to_string(n) + " rows (as A), got " +
                                                      std::to_string(f.B.size()));
  p.B = matrix_of(f.B, -1, field_path(field, "B"), "B is n x m, every row as long as the first");
  p.C = matrix_of(f.C, n, field_path(field, "C"), "C is l x n with n = " + std::to_string(n));
  if (static_cast<int>(f.F.size()) != n)
    throw InvalidArgument(field_path(field, "F"), "must have n = " + std::to_string(n) + " entries (as A), got " +
                                                      std::to_string(f.F.size()));
  p.F = Vector(n);
  for (int i = 0; i < n; ++i) {
    const double v = f.F[static_cast<std::size_t>(i)];
    if (!std::isfinite(v)) throw InvalidArgument(field_path(field_path(field, "F"), static_cast<std::size_t>(i)), "must be finite");
    p.F(i) = v;
  }
  if (p.F.cwiseAbs().maxCoeff() == 0.0) throw InvalidArgument(field_path(field, "F"), "must not be zero (F^+ of (8) needs F != 0)");
  if (p.l() > n)
    throw InvalidArgument(field_path(field, "C"), "must have at most n = " + std::to_string(n) + " rows, got " +
                                                      std::to_string(p.l()));
  const int r = numerical_rank(p.C, rank_tolerance);
  if (r < p.l())
    throw InvalidArgument(field_path(field, "C"), "must have full row rank " + std::to_string(p.l()) +
                                                      " (independent measurements), got rank " + std::to_string(r));
  return p;
}

Plant controllable_form(const Polynomial& num, const Polynomial& den, int q, const std::string& field) {
  const int N = den.degree(), r = den.degree() - num.degree();
  if (N < 1 || r < 1) throw InvalidArgument(field, "the plant must be strictly proper (deg num < deg den)");
  if (q < 1 || q > r)
    throw InvalidArgument(field, "must satisfy 1 <= q <= " + std::to_string(r) +
                                     " (the relative degree of num/den): y^(q-1) = c A^(q-1) x holds only below it, got " +
                                     std::to_string(q));
  const double lead = den.coefficients().back();
  Plant p;
  p.A = Matrix::Zero(N, N);
  for (int i = 0; i + 1 < N; ++i) p.A(i, i + 1) = 1.0;
  for (int j = 0; j < N; ++j) p.A(N - 1, j) = -den.coefficients()[static_cast<std::size_t>(j)] / lead;
  p.B = Matrix::Zero(N, 1);
  p.B(N - 1, 0) = 1.0;
  p.F = p.B.col(0);
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(N);
  for (int j = 0; j <= num.degree(); ++j) c(j) = num.coefficients()[static_cast<std::size_t>(j)] / lead;
  p.C = Matrix(q, N);
  for (int i = 0; i < q; ++i) {
    p.C.row(i) = c;
    c = c * p.A;
  }
  return p;
}

StateSpaceForm plant_form(const Plant& p) {
  auto rows = [](const Matrix& M) {
    std::vector<std::vector<double>> r(static_cast<std::size_t>(M.rows()));
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      for (Eigen::Index j = 0; j < M.cols(); ++j) r[static_cast<std::size_t>(i)].push_back(M(i, j));
    return r;
  };
  StateSpaceForm f;
  f.A = rows(p.A);
  f.B = rows(p.B);
  f.C = rows(p.C);
  f.F.assign(p.F.data(), p.F.data() + p.F.size());
  return f;
}

}  // namespace rgeso::dob
