// The state-space realisation of the RGESO, Theorem 1 (11)-(12) of Piao et al. 2024,
// generalised to an observer chain of n_o < n plant states.
//
// Conventions: matrices in the paper's observable canonical form (A_z has ones on the
// subdiagonal and -beta_{nz}, ..., -beta_1 down its last column, C_z = [0 ... 0 1]);
// alpha_j and beta_k are coefficients in DESCENDING powers as in (16); s in rad/s.
//
// With Nq = N_L Rd + Rn = sum_{j=0}^{m+2N-1} alpha_j s^(m+2N-1-j) and
// Dq = D_L Rd + Rn = s^nz + sum_{k=1}^{nz} beta_k s^(nz-k), nz = n_o + m + 2N, (15) reads
//   f_hat = (s^n Nq / Dq) y - (b0 Nq / Dq) u.
// The observer's measured input is v = y^(d), d = max(0, n - n_o - 1) (n_o >= n - q makes
// it measured): f_hat = (s^(n-d) Nq / Dq) v + G_u u. For n_o = n (d = 0) this is (11)
// exactly, strictly proper; for n_o < n the v-path is biproper and (11) gains the
// direct term D_1z = alpha_0.
// (12): the chain observer of the n_o plant states it carries, on w = y^(n-n_o)
// (= y for n_o = n): X_M' = A_M X_M + B_1M u + B_2M f_hat + L_M (w - x_M1). For n_o < n,
// w = d/dt v is not measured; xi = X_M - L_M v gives the implementable form
//   xi' = (A_M - L_M C_M) xi + (A_M - L_M C_M) L_M v + B_1M u + B_2M f_hat,  X_M = xi + L_M v.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "lti/state_space.h"
#include "observer/loop.h"

namespace rgeso {

struct RgesoRealisation {
  int n = 0, n_o = 0, m = 0, N = 0;
  int input_derivative = 0;     // d: the observer reads v = y^(d)
  std::vector<double> alpha;    // alpha_0 .. alpha_{m+2N-1} of (16)
  std::vector<double> beta;     // beta_1 .. beta_{nz} of (16)
  // (11): Z' = A_z Z + B_1z v + B_2z u, f_hat = C_z Z + D_1z v.
  Eigen::MatrixXd A_z, B_1z, B_2z, C_z, D_1z;
  // (12) on the chain of n_o states (0 x 0 when n_o = 0): A_M shift, B_1M = b0 e_last,
  // B_2M = e_last, L_M = (l_1 .. l_{n_o}).
  Eigen::MatrixXd A_M, B_1M, B_2M, L_M;
  // The whole observer as one system: states [Z; xi] (xi = X_M when n_o = n), inputs
  // (v, u), outputs (f_hat, x_hat_{n-n_o+1}, ..., x_hat_n).
  StateSpace observer;

  // Its report keys beside the matrices (io writes those as lists of rows).
  template <class A>
  void visit(A& a) {
    a("n", n, "plant order n");
    a("plant_states", n_o, "n_o, the plant states the observer estimates");
    a("disturbance_states", m, "m");
    a("resonances", N, "N");
    a("input_derivative", input_derivative, "d: the observer reads v = y^(d)");
    a("alpha", alpha, "alpha_0 .. alpha_{m+2N-1} of (16)");
    a("beta", beta, "beta_1 .. beta_{nz} of (16)");
  }
};

// Throws InvalidArgument when the loop is not a GESO/RGESO of a valid structure.
RgesoRealisation rgeso_realisation(const ClosedLoop& loop);

// (15) and (48), evaluated from the structure: G_y^{n+1}, G_u^{n+1} (output 0) and
// G_y^i, G_u^i of the chain states i = n-n_o+1..n (output k = i - (n - n_o)).
cplx g_y(const ClosedLoop& loop, cplx s, int output = 0);
cplx g_u(const ClosedLoop& loop, cplx s, int output = 0);

}  // namespace rgeso
