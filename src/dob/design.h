// Kim and Son's low-order harmonic disturbance observer (docs/dob.md), generalised from
// one harmonic to a bias and N harmonics (model order p = 2 N + 1):
//   (5)  d_hat = [Delta(tau s) - tau^p D(s)] / Delta(tau s) d,
//        Delta(lambda) = lambda^p + alpha_{p-1} lambda^{p-1} + ... + alpha_0 (Hurwitz),
//        D(s) = s prod_k (s^2 + omega_k^2), the generator of d = d_0 + sum_k (a_k sin +
//        b_k cos)(omega_k t); p = 3, N = 1 is the paper's (5).
//   (7)  its observable-canonical realisation (A_delta, B_delta, C_delta = e_1^T);
//   (8)  F^+, (11) C^+ and N_c = I - C^+ C, (13) the rank factorisation
//        [F^+ N_c; -F^+ A N_c] = U V^T by the SVD (V orthonormal columns, U = U_svd
//        Sigma, each column of U with its entry of largest magnitude positive);
//   (17) Q, R, S with (V^T - Q C) A - R V^T - S C = 0 and (V^T - Q C) F = 0, R Hurwitz;
//   (15) the observer, a state-space system with inputs [u; y] and outputs
//        [d_hat; eta_hat; delta].
// Frequencies in rad/s, times in s.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "algebra/polynomial.h"
#include "dob/options.h"
#include "dob/plant.h"
#include "lti/state_space.h"

namespace rgeso::dob {

using RowVector = Eigen::RowVectorXd;

// The harmonic disturbance model and the target filter (5)-(7).
struct HarmonicModel {
  std::vector<double> omega;  // rad/s
  double tau = 0.0;
  std::vector<double> alpha;  // alpha_0 .. alpha_{p-1}
  int order = 0;              // p = 2 N + 1
  Polynomial generator;       // D(s), monic, degree p
  Polynomial denominator;     // Delta(tau s) / tau^p, monic in s
  Matrix A_delta;             // (7a), p x p
  Vector B_delta;             // (7a), p
  RowVector C_delta;          // (7b), e_1^T
  // Its report keys (io/result_fields.h) but the polynomials and the matrices, which the
  // report writes as rows beside them.
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the harmonics of the disturbance model", "rad/s");
    a("tau", tau, "tau of the generator's denominator Delta(tau s)", "s");
    a("alpha", alpha, "alpha_0 .. alpha_{p-1}");
    a("order", order, "p = 2 N + 1");
  }

  // (5): d -> d_hat and (6): d -> d - d_hat, at a point s.
  cplx estimate_transfer(cplx s) const;
  cplx error_transfer(cplx s) const;
};

// The model of `o` (omega, tau, alpha): InvalidArgument at dob.tau, dob.omega.k or
// dob.alpha when a value breaks its rule or Delta is not Hurwitz.
HarmonicModel harmonic_model(const DobOptions& o);

// Binomial coefficients of (lambda + 1)^p, ascending: the default alpha.
std::vector<double> binomial_alpha(int p);

struct DobDesign {
  Plant plant;
  HarmonicModel model;
  double rank_tolerance = 1e-9;
  RowVector F_pinv;    // (8)
  Matrix C_pinv, N_c;  // (11)
  Matrix factorised;   // [F^+ N_c; -F^+ A N_c], 2 x n
  Matrix U;            // 2 x w, rows U_1, U_2
  Matrix V;            // n x w (eta = V^T x)
  int w = 0;           // rank of (13)
  // Remark 2 / (19), read as the solvability of (17a): the rows of V^T A lie in the row
  // space of [V^T; C; C A] (rank equality with V^T A appended).
  bool condition_19 = true;
  // (17a) and (17b) solvable together (a solution of (15) exists).
  bool condition_17 = true;
  Matrix Q, R, S;         // w x l, w x w, w x l
  double R_target = 0.0;  // the requested R = R_target I_w
  bool R_target_reached = true;
  std::vector<cplx> R_eigenvalues;
  double residual_17a = 0.0, residual_17b = 0.0;  // relative to the data's size
  // Remark 3: the observer's order p + w against the full-order (n + p) and reduced-order
  // (n - l + p) extended observers; Proposition 1: w < n - l.
  int order = 0, full_order = 0, reduced_order = 0;
  bool lower_than_reduced = false;
  // (15) as x_o' = A x_o + B [u; y], [d_hat; eta_hat; delta] = C x_o + D [u; y], with
  // x_o = [xi; z] (p + w states).
  StateSpace observer;
  // x_hat = state_estimate [y; eta_hat] when [C; V^T] has full column rank n (every state
  // from the measurements and eta); empty otherwise.
  std::optional<Matrix> state_estimate;
  // The report keys of its numbers and flags (io/result_fields.h); the matrices, the
  // model and the observer are written beside them as rows.
  template <class A>
  void visit(A& a) {
    a("rank", w, "w, the rank of (13)");
    a("order", order, "the observer's order p + w");
    a("full_order", full_order, "n + p, the full-order extended observer's (Remark 3)");
    a("reduced_order", reduced_order, "n - l + p, the reduced-order one's");
    a("lower_than_reduced", lower_than_reduced, "w < n - l (Proposition 1)");
    a("condition_19", condition_19, "Remark 2 / (19): (17a) is solvable");
    a("condition_17", condition_17, "(17a) and (17b) solvable together");
    a("residual_17a", residual_17a, "residual of (17a), relative to the data's size");
    a("residual_17b", residual_17b, "residual of (17b), relative");
    a("R_target", R_target, "the requested R = R_target I_w");
    a("R_target_reached", R_target_reached, "R reached the target");
    a("R_eigenvalues", R_eigenvalues, "eigenvalues of R");
  }
};

// The design of (5)-(17) for `plant`. Q, R, S: among the solutions of (17), the one whose
// R is nearest (Frobenius) to R_target I_w (default -1/tau), then of least norm. Throws
// InvalidArgument at dob (with the rule) when (17) has no solution ("no low-order DOB of
// this form exists") and at dob.R when the R reached is not Hurwitz.
DobDesign design_dob(const Plant& plant, const DobOptions& o);

// The observer's output rows: d_hat is row 0, eta_hat rows 1..w, delta the next p.
inline int eta_row(int k) { return 1 + k; }
inline int delta_row(const DobDesign& d, int k) { return 1 + d.w + k; }

}  // namespace rgeso::dob
