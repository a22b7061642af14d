#include "dob/controllers.h"

#include <cmath>
#include <limits>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso::dob {
namespace {

// q(M) for a polynomial q (ascending), by Horner.
Matrix polynomial_of(const Polynomial& q, const Matrix& M) {
  const int deg = q.degree();
  Matrix P = Matrix::Identity(M.rows(), M.cols()) * q[deg];
  for (int k = deg - 1; k >= 0; --k) P = P * M + q[k] * Matrix::Identity(M.rows(), M.cols());
  return P;
}

double condition_number(const Matrix& M) {
  const Eigen::JacobiSVD<Matrix> svd(M);
  const Vector& s = svd.singularValues();
  return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
}

// The similarity x = D x_b of the balanced A / c (powers of two).
Vector balancing_scale(const Matrix& A) {
  Vector scale;
  (void)balance(A, &scale);
  return scale;
}

// Ackermann for the single-output pair (A, c): L with eig(A - L c) = roots of q (monic,
// degree n), A already frequency-scaled and balanced.
Vector ackermann_observer(const Matrix& A, const RowVector& c, const Polynomial& q) {
  const Eigen::Index n = A.rows();
  Matrix O(n, n);
  RowVector r = c;
  for (Eigen::Index i = 0; i < n; ++i) {
    O.row(i) = r;
    r = r * A;
  }
  const Vector en = Vector::Unit(n, n - 1);
  return polynomial_of(q, A) * O.fullPivLu().solve(en);
}

}  // namespace

Matrix measurement_injection(const Matrix& C) {
  const Eigen::Index n = C.cols(), l = C.rows();
  Matrix S = Matrix::Zero(n, l);
  for (Eigen::Index i = 0; i < l; ++i) {
    Eigen::Index last = 0;
    for (Eigen::Index j = 0; j < n; ++j)
      if (C(i, j) != 0.0) last = j;
    S(last, i) = 1.0;
  }
  const Matrix CS = C * S;
  const Eigen::FullPivLU<Matrix> lu(CS);
  if (lu.rank() == l && condition_number(CS) < 1e12) return S * lu.inverse();
  return pseudo_inverse(C, 1e-12);
}

namespace {

ObserverController from_augmented(Method method, const Plant& plant, const Matrix& Aa, const Matrix& Ba,
                                  const Matrix& Ca, const RowVector& Cd, double pole, const std::string& field) {
  const int n = plant.n();
  const Matrix L = place_observer(Aa, Ca, pole, field);
  ObserverController o;
  o.method = method;
  o.A = Aa - L * Ca;
  o.Bu = Ba;
  o.By = L;
  const Matrix W = measurement_injection(plant.C);
  o.Cx = Matrix::Zero(n, Aa.rows());
  o.Cx.leftCols(n) = Matrix::Identity(n, n) - W * plant.C;
  o.Dx = W;
  o.Cd = Cd;
  o.Dd = RowVector::Zero(plant.l());
  return o;
}

}  // namespace

std::string to_string(Method m) {
  switch (m) {
    case Method::prop: return "prop";
    case Method::pio: return "pio";
    case Method::fm_obs: return "fm_obs";
  }
  return "?";
}

void harmonic_generator(const std::vector<double>& omega, Matrix& A, RowVector& C) {
  const int p = 2 * static_cast<int>(omega.size()) + 1;
  A = Matrix::Zero(p, p);
  C = RowVector::Zero(p);
  C(0) = 1.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const int i = 1 + 2 * static_cast<int>(k);
    A(i, i + 1) = omega[k];   // s' = w c
    A(i + 1, i) = -omega[k];  // c' = -w s
    C(i) = 1.0;
  }
}

Matrix place_observer(const Matrix& A, const Matrix& C, double pole, const std::string& field) {
  const Eigen::Index n = A.rows(), l = C.rows();
  const double c = std::abs(pole);
  const Matrix As = A / c;
  const Vector D = balancing_scale(As);
  const Matrix Ab = D.cwiseInverse().asDiagonal() * As * D.asDiagonal();
  const Polynomial q = Polynomial::from_roots(std::vector<cplx>(static_cast<std::size_t>(n), cplx(-1.0, 0.0)));
  std::vector<RowVector> choices;
  for (Eigen::Index i = 0; i < l; ++i) choices.push_back(RowVector::Unit(l, i));
  if (l > 1) choices.push_back(RowVector::Ones(l));
  double best = std::numeric_limits<double>::infinity();
  RowVector h;
  for (const RowVector& cand : choices) {
    const RowVector cb = cand * C * D.asDiagonal();
    Matrix O(n, n);
    RowVector r = cb / cb.norm();
    for (Eigen::Index i = 0; i < n; ++i) {
      O.row(i) = r;
      r = r * Ab;
    }
    const double k = condition_number(O);
    if (k < best) {
      best = k;
      h = cand;
    }
  }
  if (!(best < 1e12))
    throw InvalidArgument(field,
                          "the observer's pair (A, C) is not observable through any single output "
                          "combination (condition number of the observability matrix " +
                              format_value(best) + ")");
  const RowVector cb = h * C * D.asDiagonal();
  const Vector Lb = ackermann_observer(Ab, cb, q);  // eig(Ab - Lb cb) = -1
  // A - L C = c D (Ab - D^-1 L h C D / c) D^-1: L h = c D Lb h.
  return c * (D.asDiagonal() * Lb) * h;
}

RowVector place_state_feedback(const Matrix& A, const Vector& B, const Polynomial& gamma, const std::string& field) {
  const Eigen::Index n = A.rows();
  // Frequency scale: the geometric mean of the root magnitudes, |gamma(0)|^(1/n).
  const double c = std::pow(std::abs(gamma[0]) > 0.0 ? std::abs(gamma[0]) : 1.0, 1.0 / static_cast<double>(n));
  const Matrix As = A / c;
  const Vector D = balancing_scale(As);
  const Matrix Ab = D.cwiseInverse().asDiagonal() * As * D.asDiagonal();
  const Vector Bb = D.cwiseInverse().asDiagonal() * B;
  Matrix Ctrb(n, n);
  Vector v = Bb;
  for (Eigen::Index i = 0; i < n; ++i) {
    Ctrb.col(i) = v;
    v = Ab * v;
  }
  if (!(condition_number(Ctrb) < 1e12))
    throw InvalidArgument(field, "the nominal plant with the integrator is not controllable from the input");
  const Polynomial gs = gamma.scaled(c) * (1.0 / std::pow(c, static_cast<double>(n)));  // gamma(c t) / c^n, monic
  const RowVector en = RowVector::Unit(n, n - 1);
  const RowVector Kb = en * Ctrb.inverse() * polynomial_of(gs, Ab);
  // A - B K = c D (Ab - Bb Kb) D^-1 with K = c Kb D^-1.
  return c * Kb * D.cwiseInverse().asDiagonal();
}

NominalGains nominal_gains(const Plant& plant, const ControllerOptions& o, double rank_tolerance) {
  (void)rank_tolerance;
  const int n = plant.n();
  if (plant.m() != 1)
    throw InvalidArgument("dob.controller", "the nominal control (37) is for a single-input plant, the plant has " +
                                                std::to_string(plant.m()) + " inputs");
  if (o.tracked_output >= plant.l())
    throw InvalidArgument("dob.controller.tracked_output", "must be below the number of outputs l = " +
                                                               std::to_string(plant.l()) + ", got " +
                                                               std::to_string(o.tracked_output));
  std::vector<Polynomial> factors;
  for (std::size_t i = 0; i < o.characteristic.size(); ++i) {
    const std::string f = field_path("dob.controller.characteristic", i);
    if (o.characteristic[i].empty()) throw InvalidArgument(f, "must not be empty");
    for (double x : o.characteristic[i])
      if (!std::isfinite(x)) throw InvalidArgument(f, "must be finite");
    factors.push_back(Polynomial::from_descending(o.characteristic[i]));
  }
  Polynomial gamma = product(factors);
  if (gamma.degree() != n + 1)
    throw InvalidArgument("dob.controller.characteristic", "the product must have degree n + 1 = " +
                                                               std::to_string(n + 1) + " (the plant and the integrator), got " +
                                                               std::to_string(gamma.degree()));
  gamma = gamma * (1.0 / gamma.leading());
  for (const cplx& r : gamma.roots())
    if (!(r.real() < -1e-9 * std::max(1.0, std::abs(r))))
      throw InvalidArgument("dob.controller.characteristic", "gamma(s) must be Hurwitz, it has the root " +
                                                                 format_value(r.real()) + " + " + format_value(r.imag()) + "j");
  Matrix Ai = Matrix::Zero(n + 1, n + 1);
  Ai.topLeftCorner(n, n) = plant.A;
  Ai.bottomLeftCorner(1, n) = -plant.C.row(o.tracked_output);
  Vector Bi = Vector::Zero(n + 1);
  Bi.head(n) = plant.B.col(0);
  const RowVector Ka = place_state_feedback(Ai, Bi, gamma, "dob.controller.characteristic");
  NominalGains g;
  g.K = Ka.head(n);
  g.k0 = -Ka(n);
  g.tracked_output = o.tracked_output;
  g.gamma = gamma;
  return g;
}

ObserverController prop_observer(const DobDesign& d) {
  if (!d.state_estimate)
    throw InvalidArgument("dob", "[C; V^T] has rank below n = " + std::to_string(d.plant.n()) +
                                     ": y and eta_hat do not give every state, so the nominal control (37) cannot use "
                                     "the proposed observer's estimate");
  const int m = d.plant.m(), l = d.plant.l(), w = d.w;
  const StateSpace& s = d.observer;
  ObserverController o;
  o.method = Method::prop;
  o.A = s.A;
  o.Bu = s.B.leftCols(m);
  o.By = s.B.rightCols(l);
  const Matrix& P = *d.state_estimate;  // x_hat = P_y y + P_eta eta_hat
  const Matrix Py = P.leftCols(l), Peta = P.rightCols(w);
  o.Cx = Peta * s.C.middleRows(1, w);
  o.Dx = Py + Peta * s.D.block(1, m, w, l);
  o.Cd = s.C.row(0);
  o.Dd = s.D.block(0, m, 1, l);
  return o;
}

ObserverController pio_observer(const Plant& plant, double pole, const std::string& field) {
  const int n = plant.n(), m = plant.m(), l = plant.l();
  Matrix Aa = Matrix::Zero(n + 1, n + 1), Ba = Matrix::Zero(n + 1, m), Ca = Matrix::Zero(l, n + 1);
  Aa.topLeftCorner(n, n) = plant.A;
  Aa.topRightCorner(n, 1) = plant.F;
  Ba.topRows(n) = plant.B;
  Ca.leftCols(n) = plant.C;
  RowVector Cd = RowVector::Zero(n + 1);
  Cd(n) = 1.0;
  return from_augmented(Method::pio, plant, Aa, Ba, Ca, Cd, pole, field);
}

ObserverController fm_observer(const Plant& plant, const std::vector<double>& omega, double pole,
                               const std::string& field) {
  const int n = plant.n(), m = plant.m(), l = plant.l();
  Matrix Ax;
  RowVector Cx;
  harmonic_generator(omega, Ax, Cx);
  const int p = static_cast<int>(Ax.rows());
  Matrix Aa = Matrix::Zero(n + p, n + p), Ba = Matrix::Zero(n + p, m), Ca = Matrix::Zero(l, n + p);
  Aa.topLeftCorner(n, n) = plant.A;
  Aa.topRightCorner(n, p) = plant.F * Cx;
  Aa.bottomRightCorner(p, p) = Ax;
  Ba.topRows(n) = plant.B;
  Ca.leftCols(n) = plant.C;
  RowVector Cd = RowVector::Zero(n + p);
  Cd.tail(p) = Cx;
  return from_augmented(Method::fm_obs, plant, Aa, Ba, Ca, Cd, pole, field);
}

}  // namespace rgeso::dob
