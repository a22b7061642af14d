// The observer-based controllers of the DC-motor study (Section 4.2, Table 2), for any
// single-input plant in state space: the nominal control (37) u_r = -K x_hat + k_0
// int (r - y_t) placing gamma(s) of (38), and three observers that give x_hat and the
// disturbance estimate d_hat of u = u_r - d_hat:
//   prop:   the low-order DOB (15), x_hat from [y; eta_hat] (docs/dob.md);
//   pio:    the PI observer (42), d modelled as a constant;
//   fm_obs: the full-model observer (43), d = d_0 + harmonics, the internal model in
//           real block-diagonal form (bias, then [0 w; -w 0] per harmonic).
// The PIO and FM-Obs. observers have every pole at one given location; they estimate
// the whole state x_obs, and the control uses x_hat = x_obs + W (y - C x_obs)
// (measurement_injection: the measured coordinates from y, as the paper's x_hat_3 from
// i_a, the rest from the observer).
#pragma once

#include <string>
#include <vector>

#include "dob/design.h"

namespace rgeso::dob {

enum class Method { prop,
                    pio,
                    fm_obs };
std::string to_string(Method m);

// x_o' = A x_o + Bu u + By y; x_hat = Cx x_o + Dx y; d_hat = Cd x_o + Dd y.
struct ObserverController {
  Method method = Method::prop;
  Matrix A, Bu, By, Cx, Dx;
  RowVector Cd, Dd;
  int order() const { return static_cast<int>(A.rows()); }
};

// (37)-(38): the gains of u_r = -K x + k_0 int (r - y_t) dt.
struct NominalGains {
  RowVector K;
  double k0 = 0.0;
  int tracked_output = 0;
  Polynomial gamma;  // the placed characteristic polynomial, ascending
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h); K is written beside them as rows
    a("k0", k0, "the integrator gain");
    a("tracked_output", tracked_output, "the output that tracks the reference, 0-based");
  }
};

// The gains placing the roots of gamma (the product of o.characteristic, degree n + 1,
// Hurwitz) for the nominal plant with the integrator of y_t (Ackermann's formula in
// balanced, frequency-scaled coordinates). InvalidArgument at dob.controller.* for a
// bad degree, a non-Hurwitz gamma, several inputs or an uncontrollable pair.
NominalGains nominal_gains(const Plant& plant, const ControllerOptions& o, double rank_tolerance = 1e-9);

// The prop observer of a design; InvalidArgument at dob when [C; V^T] does not give
// every state (x_hat cannot be formed).
ObserverController prop_observer(const DobDesign& d);

// The PIO (42) and FM-Obs. (43) observers of the nominal plant with every pole at
// `pole` (< 0). The gain uses one combination of the outputs that keeps the pair
// observable (Ackermann's formula on it). InvalidArgument at `field` when none does.
ObserverController pio_observer(const Plant& plant, double pole, const std::string& field);
ObserverController fm_observer(const Plant& plant, const std::vector<double>& omega, double pole,
                               const std::string& field);

// A right inverse W of C (C W = I): W = S (C S)^-1 with S selecting, for each output,
// the last state coordinate it measures (in a canonical chain, the highest derivative:
// theta -> x_1 and i_a -> x_3 = omega' in (36)); C^+ when that C S is singular.
Matrix measurement_injection(const Matrix& C);

// The gain L with eig(A - L C) = {pole} (multiplicity n): the output combination h (a
// unit row, else all ones) with the best-conditioned observability matrix, L = L_1 h.
Matrix place_observer(const Matrix& A, const Matrix& C, double pole, const std::string& field);

// A row k (1 x n) with eig(A - B k) the roots of gamma (monic, degree n), single input.
RowVector place_state_feedback(const Matrix& A, const Vector& B, const Polynomial& gamma, const std::string& field);

// The internal model of d = d_0 + sum_k (a_k sin + b_k cos)(omega_k t): chi' = A chi,
// d = C chi with chi = [d_0; s_1; c_1; ...].
void harmonic_generator(const std::vector<double>& omega, Matrix& A, RowVector& C);

}  // namespace rgeso::dob
