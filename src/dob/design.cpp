#include "dob/design.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso::dob {
namespace {

// A stable root: Re < -1e-9 max(1, |r|) (the pole test of docs/numerics.md).
bool hurwitz_roots(const std::vector<cplx>& roots) {
  for (const cplx& r : roots)
    if (!(r.real() < -1e-9 * std::max(1.0, std::abs(r)))) return false;
  return true;
}

std::string roots_text(const std::vector<cplx>& roots) {
  std::string s;
  for (const cplx& r : roots)
    s += (s.empty() ? "" : ", ") + format_value(r.real()) + (r.imag() >= 0 ? " + " : " - ") +
         format_value(std::abs(r.imag())) + "j";
  return s;
}

// Frobenius norm with an empty matrix as 0.
double norm(const Matrix& M) { return M.size() == 0 ? 0.0 : M.norm(); }

// The solutions X of X M = RHS: a particular one (least squares, rows of M equilibrated),
// the basis K of the left null space of M (rows; X + Z K solves as well) and the relative
// residual of the particular solution.
struct LinearFamily {
  Matrix X, K;
  double residual = 0.0;
};

LinearFamily solve_left(const Matrix& M, const Matrix& RHS, double tol) {
  LinearFamily f;
  const Eigen::Index r = M.rows();
  Vector scale = Vector::Ones(r);
  for (Eigen::Index i = 0; i < r; ++i) {
    const double n = M.row(i).norm();
    if (n > 0.0) scale(i) = 1.0 / n;
  }
  const Matrix Ms = scale.asDiagonal() * M;
  const Eigen::JacobiSVD<Matrix> svd(Ms, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector& s = svd.singularValues();
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(0) > 0.0 && s(i) > tol * s(0)) ++rank;
  Matrix pinv = Matrix::Zero(Ms.cols(), Ms.rows());
  for (Eigen::Index i = 0; i < rank; ++i) pinv += svd.matrixV().col(i) * (svd.matrixU().col(i).transpose() / s(i));
  f.X = RHS * pinv * scale.asDiagonal();
  f.K = svd.matrixU().rightCols(r - rank).transpose() * scale.asDiagonal();
  const double size = norm(RHS) + norm(f.X) * norm(M);
  f.residual = size > 0.0 ? norm(f.X * M - RHS) / size : 0.0;
  return f;
}

}  // namespace

std::vector<double> binomial_alpha(int p) {
  std::vector<double> a(static_cast<std::size_t>(p) + 1, 0.0);
  a[0] = 1.0;
  for (int k = 1; k <= p; ++k)
    for (int j = k; j >= 1; --j) a[static_cast<std::size_t>(j)] += a[static_cast<std::size_t>(j) - 1];
  a.pop_back();  // the leading 1
  return a;
}

cplx HarmonicModel::estimate_transfer(cplx s) const {
  const cplx den = denominator(s);
  return (den - generator(s)) / den;
}

cplx HarmonicModel::error_transfer(cplx s) const { return generator(s) / denominator(s); }

HarmonicModel harmonic_model(const DobOptions& o) {
  o.validate();
  HarmonicModel h;
  h.omega = o.omega;
  h.tau = o.tau;
  h.order = 2 * static_cast<int>(o.omega.size()) + 1;
  const int p = h.order;
  h.alpha = o.alpha.empty() ? binomial_alpha(p) : o.alpha;
  if (static_cast<int>(h.alpha.size()) != p)
    throw InvalidArgument("dob.alpha", "must have p = 2 N + 1 = " + std::to_string(p) + " entries (one bias and " +
                                           std::to_string(o.omega.size()) + " harmonics), got " +
                                           std::to_string(h.alpha.size()));
  std::vector<double> delta = h.alpha;
  delta.push_back(1.0);
  const std::vector<cplx> roots = Polynomial(delta).roots();
  if (!hurwitz_roots(roots))
    throw InvalidArgument("dob.alpha", "lambda^p + alpha_{p-1} lambda^{p-1} + ... + alpha_0 must be Hurwitz, roots " +
                                           roots_text(roots));
  h.generator = Polynomial::monomial(1);
  for (double w : o.omega) h.generator = h.generator * Polynomial({w * w, 0.0, 1.0});
  std::vector<double> den(static_cast<std::size_t>(p) + 1);
  for (int k = 0; k < p; ++k) den[static_cast<std::size_t>(k)] = h.alpha[static_cast<std::size_t>(k)] / std::pow(h.tau, p - k);
  den[static_cast<std::size_t>(p)] = 1.0;
  h.denominator = Polynomial(den);
  h.A_delta = Matrix::Zero(p, p);
  h.B_delta = Vector(p);
  for (int i = 0; i < p; ++i) {
    const int k = p - 1 - i;  // the power of s of row i
    h.A_delta(i, 0) = -h.denominator[k];
    if (i + 1 < p) h.A_delta(i, i + 1) = 1.0;
    h.B_delta(i) = h.denominator[k] - h.generator[k];
  }
  h.C_delta = RowVector::Unit(p, 0);
  return h;
}

DobDesign design_dob(const Plant& plant, const DobOptions& o) {
  DobDesign d;
  d.plant = plant;
  d.model = harmonic_model(o);
  d.rank_tolerance = o.rank_tolerance;
  const double tol = o.rank_tolerance;
  const int n = plant.n(), m = plant.m(), l = plant.l(), p = d.model.order;
  const Matrix& A = plant.A;
  const Matrix& B = plant.B;
  const Matrix& C = plant.C;
  const Vector& F = plant.F;
  const Matrix I = Matrix::Identity(n, n);

  d.F_pinv = F.transpose() / F.squaredNorm();
  d.C_pinv = pseudo_inverse(C, tol);
  d.N_c = I - d.C_pinv * C;
  d.factorised = Matrix(2, n);
  d.factorised.row(0) = d.F_pinv * d.N_c;
  d.factorised.row(1) = -d.F_pinv * A * d.N_c;

  // (13): singular values at or below tol |F^+| (1 + |A|) (the size of the matrix with
  // N_c = I) are rounding of an exact zero.
  const Eigen::JacobiSVD<Matrix> svd(d.factorised, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double floor = tol * d.F_pinv.norm() * (1.0 + A.norm());
  d.w = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
    if (svd.singularValues()(i) > floor) ++d.w;
  const int w = d.w;
  d.U = svd.matrixU().leftCols(w) * svd.singularValues().head(w).asDiagonal();
  d.V = svd.matrixV().leftCols(w);
  for (int k = 0; k < w; ++k) {
    Eigen::Index i = 0;
    d.U.col(k).cwiseAbs().maxCoeff(&i);
    if (d.U(i, k) < 0.0) {
      d.U.col(k) *= -1.0;
      d.V.col(k) *= -1.0;
    }
  }
  const Matrix Vt = d.V.transpose();

  d.R_target = o.R.value_or(-1.0 / o.tau);
  d.Q = Matrix::Zero(w, l);
  d.S = Matrix::Zero(w, l);
  d.R = Matrix::Zero(w, w);
  if (w > 0) {
    // X = [R S Q] solves X [V^T 0; C 0; C A C F] = [V^T A, V^T F]: (17a) and (17b).
    Matrix M(w + 2 * l, n + 1);
    M << Vt, Matrix::Zero(w, 1), C, Matrix::Zero(l, 1), C * A, C * F;
    Matrix RHS(w, n + 1);
    RHS << Vt * A, Vt * F;
    const LinearFamily only_17a = solve_left(M.leftCols(n), RHS.leftCols(n), tol);
    d.condition_19 = only_17a.residual <= tol;
    const LinearFamily family = solve_left(M, RHS, tol);
    d.condition_17 = family.residual <= tol;
    if (!d.condition_19)
      throw InvalidArgument("dob",
                            "condition (19) fails: the rows of V^T A are not in the row space of [V^T; C; C A] "
                            "(relative residual " +
                                format_value(only_17a.residual) +
                                "), so (17a) has no solution: no low-order DOB of this form exists for this plant");
    if (!d.condition_17)
      throw InvalidArgument("dob", "(17a) and (17b) have no common solution (relative residual " +
                                       format_value(family.residual) +
                                       "): no low-order DOB of this form exists for this plant");
    Matrix X = family.X;
    const Matrix target = d.R_target * Matrix::Identity(w, w);
    if (family.K.rows() > 0) {
      // R moves with Z only along the R columns of K, and only where they are large
      // against K as a whole: R fixed by (17) (an unmeasured zero, e.g. R = -3 for
      // (s + 3)/((s + 1)(s + 2)(s + 4)) with y, y' measured) leaves those columns at
      // rounding level, and inverting them on their own scale gave Z (hence Q and S)
      // of 1e17 and an unstable loop of rounding noise.
      const Matrix KR = family.K.leftCols(w);
      const Matrix Z = (target - X.leftCols(w)) * pseudo_inverse(KR, tol, norm(family.K));
      X += Z * family.K;
    }
    d.R = X.leftCols(w);
    d.S = X.middleCols(w, l);
    d.Q = X.rightCols(l);
    d.R_target_reached = norm(d.R - target) <= 1e-8 * norm(target);
    d.R_eigenvalues = eigenvalues_balanced(d.R);
    const Matrix G = Vt - d.Q * C;
    const Matrix r17a = G * A - d.R * Vt - d.S * C;
    const double size_a = norm(Vt * A) + norm(d.Q) * norm(C * A) + norm(d.R) + norm(d.S) * norm(C);
    d.residual_17a = size_a > 0.0 ? norm(r17a) / size_a : 0.0;
    const double size_b = norm(Vt * F) + norm(d.Q) * norm(C * F);
    d.residual_17b = size_b > 0.0 ? norm(G * F) / size_b : 0.0;
    // The solution taken must satisfy (17) itself: the family's residual is measured on
    // equilibrated rows, where a (17b) that fails by O(|V^T F|) can hide below the
    // rounding of the much larger V^T A columns (relative degree above the measured
    // derivatives: C F = 0 and V^T F != 0).
    constexpr double kResidualLimit = 1e-6;
    if (d.residual_17a > kResidualLimit || d.residual_17b > kResidualLimit)
      throw InvalidArgument("dob", "(17a) and (17b) have no common solution (relative residuals " +
                                       format_value(d.residual_17a) + ", " + format_value(d.residual_17b) +
                                       "): no low-order DOB of this form exists for this plant");
    if (!hurwitz_roots(d.R_eigenvalues))
      throw InvalidArgument("dob.R", "the R of (17) nearest to " + format_value(d.R_target) +
                                         " I is not Hurwitz (eigenvalues " + roots_text(d.R_eigenvalues) +
                                         "): the estimate of eta of (15) would not converge");
  }

  d.order = p + w;
  d.full_order = n + p;
  d.reduced_order = n - l + p;
  d.lower_than_reduced = w < n - l;

  // (15) in state space, x_o = [xi; z], inputs [u; y].
  const HarmonicModel& h = d.model;
  // U is 2 x w; without data (w = 0) an Eigen block of it would offset a null pointer
  // (undefined behaviour clang's UBSan reports), so its rows are taken only for w > 0.
  const Matrix U1 = w > 0 ? Matrix(d.U.topRows(1)) : Matrix(0, 0);
  const Matrix U2 = w > 0 ? Matrix(d.U.bottomRows(1)) : Matrix(0, 0);
  const Matrix Ez = w > 0 ? Matrix(h.B_delta * U1) : Matrix::Zero(p, 0);
  const Matrix Ey = h.B_delta * ((w > 0 ? Matrix(U1 * d.Q) : Matrix::Zero(1, l)) + d.F_pinv * d.C_pinv);
  const Matrix Gm = Vt - d.Q * C;
  const Matrix GB = Gm * B, GF = Gm * F;
  Matrix Ao(p + w, p + w), Bo(p + w, m + l), Co(1 + w + p, p + w), Do(1 + w + p, m + l);
  Ao.topLeftCorner(p, p) = h.A_delta;
  Ao.topRightCorner(p, w) = h.A_delta * Ez + (w > 0 ? Matrix(h.B_delta * U2) : Matrix::Zero(p, 0));
  Ao.bottomLeftCorner(w, p) = GF * h.C_delta;
  Ao.bottomRightCorner(w, w) = d.R + GF * h.C_delta * Ez;
  Bo.topLeftCorner(p, m) = -h.B_delta * (d.F_pinv * B);
  Bo.topRightCorner(p, l) = h.A_delta * Ey - h.B_delta * (d.F_pinv * A * d.C_pinv) +
                            (w > 0 ? Matrix(h.B_delta * U2 * d.Q) : Matrix::Zero(p, l));
  Bo.bottomLeftCorner(w, m) = GB;
  Bo.bottomRightCorner(w, l) = d.R * d.Q + d.S + GF * h.C_delta * Ey;
  Matrix Cdelta(p, p + w), Ddelta(p, m + l);
  Cdelta << Matrix::Identity(p, p), Ez;
  Ddelta << Matrix::Zero(p, m), Ey;
  Co.topRows(1) = h.C_delta * Cdelta;
  Do.topRows(1) = h.C_delta * Ddelta;
  Co.middleRows(1, w) << Matrix::Zero(w, p), Matrix::Identity(w, w);
  Do.middleRows(1, w) << Matrix::Zero(w, m), d.Q;
  Co.bottomRows(p) = Cdelta;
  Do.bottomRows(p) = Ddelta;
  d.observer = StateSpace{Ao, Bo, Co, Do};

  Matrix CV(l + w, n);
  CV << C, Vt;
  if (numerical_rank(CV, tol) == n) d.state_estimate = pseudo_inverse(CV, tol);
  return d;
}

}  // namespace rgeso::dob
