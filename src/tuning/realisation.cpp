#include "tuning/realisation.h"

#include <cmath>

#include "algebra/errors.h"

namespace rgeso {

namespace {

// D_L = (s + w_o)^(n_o+m) and N_L = sum_{j>n_o} l_j s^(n_o+m-j) (docs/model.md).
Polynomial dl_poly(const ClosedLoop& loop) {
  const int M = loop.order_observer();
  const auto& l = loop.observer_gains();
  std::vector<double> c(static_cast<std::size_t>(M) + 1, 0.0);
  c[static_cast<std::size_t>(M)] = 1.0;
  for (int k = 1; k <= M; ++k) c[static_cast<std::size_t>(M - k)] = l[static_cast<std::size_t>(k)];
  return Polynomial(c);
}

Polynomial nl_poly(const ClosedLoop& loop) {
  const int M = loop.order_observer(), no = loop.structure().n_o;
  const auto& l = loop.observer_gains();
  std::vector<double> c(static_cast<std::size_t>(loop.structure().m), 0.0);
  for (int j = no + 1; j <= M; ++j) c[static_cast<std::size_t>(M - j)] = l[static_cast<std::size_t>(j)];
  return Polynomial(c);
}

// P_j = s^(j-1) + sum_{k<j} l_k s^(j-1-k) (5), (17).
Polynomial p_poly(const ClosedLoop& loop, int j) {
  const auto& l = loop.observer_gains();
  std::vector<double> c(static_cast<std::size_t>(j), 0.0);
  c[static_cast<std::size_t>(j - 1)] = 1.0;
  for (int k = 1; k < j; ++k) c[static_cast<std::size_t>(j - 1 - k)] = l[static_cast<std::size_t>(k)];
  return Polynomial(c);
}

int input_derivative(const LoopStructure& st) { return std::max(0, st.n - st.n_o - 1); }

}  // namespace

RgesoRealisation rgeso_realisation(const ClosedLoop& loop) {
  const LoopStructure& st = loop.structure();
  RgesoRealisation r;
  r.n = st.n;
  r.n_o = st.n_o;
  r.m = st.m;
  r.N = loop.has_resonance() ? static_cast<int>(loop.design().resonances.size()) : 0;
  r.input_derivative = input_derivative(st);
  const Polynomial Rd = loop.rd_polynomial();
  const Polynomial Rn = loop.has_resonance() ? loop.rn_polynomial() : Polynomial();
  const Polynomial Nq = nl_poly(loop) * Rd + Rn;   // numerator of (9) times Rd
  const Polynomial Dq = dl_poly(loop) * Rd + Rn;   // denominator of (9) times Rd
  const int nz = Dq.degree();
  const int na = st.m + 2 * r.N;                    // alpha_0 .. alpha_{na-1}
  for (int j = 0; j < na; ++j) r.alpha.push_back(Nq[na - 1 - j]);
  for (int k = 1; k <= nz; ++k) r.beta.push_back(Dq[nz - k]);

  // (11) with input v = y^(d): numerators s^(n-d) Nq and -b0 Nq over Dq.
  const StateSpace z = observable_canonical({Nq.shifted_up(st.n - r.input_derivative), Nq * (-st.b0)}, Dq);
  r.A_z = z.A;
  r.B_1z = z.B.col(0);
  r.B_2z = z.B.col(1);
  r.C_z = z.C;
  r.D_1z = z.D.col(0);

  // (12) on the chain of n_o states.
  const Eigen::Index c = st.n_o;
  r.A_M = Eigen::MatrixXd::Zero(c, c);
  for (Eigen::Index i = 0; i + 1 < c; ++i) r.A_M(i, i + 1) = 1.0;
  r.B_1M = Eigen::MatrixXd::Zero(c, 1);
  r.B_2M = Eigen::MatrixXd::Zero(c, 1);
  r.L_M = Eigen::MatrixXd::Zero(c, 1);
  if (c > 0) {
    r.B_1M(c - 1, 0) = st.b0;
    r.B_2M(c - 1, 0) = 1.0;
  }
  const auto& l = loop.observer_gains();
  for (Eigen::Index i = 0; i < c; ++i) r.L_M(i, 0) = l[static_cast<std::size_t>(i + 1)];
  Eigen::MatrixXd C_M = Eigen::MatrixXd::Zero(1, c);
  if (c > 0) C_M(0, 0) = 1.0;

  // Whole observer: [Z; xi], inputs (v, u), outputs (f_hat, X_M).
  const Eigen::Index nzz = r.A_z.rows();
  StateSpace& o = r.observer;
  o.A = Eigen::MatrixXd::Zero(nzz + c, nzz + c);
  o.B = Eigen::MatrixXd::Zero(nzz + c, 2);
  o.C = Eigen::MatrixXd::Zero(1 + c, nzz + c);
  o.D = Eigen::MatrixXd::Zero(1 + c, 2);
  o.A.topLeftCorner(nzz, nzz) = r.A_z;
  o.B.block(0, 0, nzz, 1) = r.B_1z;
  o.B.block(0, 1, nzz, 1) = r.B_2z;
  o.C.block(0, 0, 1, nzz) = r.C_z;
  o.D(0, 0) = r.D_1z(0, 0);
  if (c > 0) {
    const Eigen::MatrixXd F = r.A_M - r.L_M * C_M;
    // f_hat = C_z Z + D_1z v enters the chain through B_2M.
    o.A.block(nzz, 0, c, nzz) = r.B_2M * r.C_z;
    o.A.block(nzz, nzz, c, c) = F;
    const bool direct = st.n_o == st.n;  // w = y is measured: X_M' = F X_M + L_M y + ...
    o.B.block(nzz, 0, c, 1) = (direct ? r.L_M : Eigen::MatrixXd(F * r.L_M)) + r.B_2M * r.D_1z(0, 0);
    o.B.block(nzz, 1, c, 1) = r.B_1M;
    o.C.block(1, nzz, c, c) = Eigen::MatrixXd::Identity(c, c);
    if (!direct) o.D.block(1, 0, c, 1) = r.L_M;
  }
  return r;
}

cplx g_y(const ClosedLoop& loop, cplx s, int output) {
  const LoopStructure& st = loop.structure();
  const cplx R = loop.resonant(s);
  const Polynomial DL = dl_poly(loop), NL = nl_poly(loop);
  const cplx den = DL(s) + R;
  if (output == 0) return std::pow(s, st.n) * (NL(s) + R) / den;  // G_y^{n+1} (15)
  // (48): G_y^i = s^(i-1) - s^n s^m P_j / (D_L + R), i = n - n_o + j.
  const int j = output, i = st.n - st.n_o + j;
  return std::pow(s, i - 1) - std::pow(s, st.n + st.m) * p_poly(loop, j)(s) / den;
}

cplx g_u(const ClosedLoop& loop, cplx s, int output) {
  const LoopStructure& st = loop.structure();
  const cplx R = loop.resonant(s);
  const Polynomial DL = dl_poly(loop), NL = nl_poly(loop);
  const cplx den = DL(s) + R;
  if (output == 0) return -st.b0 * (NL(s) + R) / den;  // G_u^{n+1} (15)
  return st.b0 * std::pow(s, st.m) * p_poly(loop, output)(s) / den;  // G_u^i = b0 G_f^{x~_i} (48)
}

}  // namespace rgeso
