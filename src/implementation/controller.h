// The discrete-time RGESO controller (docs/implementation.md): the observer of Theorem 1
// with its f_hat filter, the state feedback (19) and the reference path, at a sample time
// T, as an interconnection of blocks that keeps every resonance in a section of its own.
//
// From the structure of docs/model.md (Bd, Pa of the GESO part, D_L = (s + w_o)^(n_o+m)),
// with the observer driven by the applied input u_a (u delayed by K samples) and the
// resonant term R = prod R_i in a loop of its own:
//   u   = [K r - Bd y / D_L - s^m Pa rho / D_L] / b0 + (D_L - s^m Pa) u_a / D_L
//   eta = (s^n y - b0 u_a - rho) / D_L,     rho = R eta
// which gives u_a = u: b0 s^m Pa u = K (D_L + R) r - (Bd + R Bn) y, i.e. C_F of (50) and
// C_R = K / (b0 (1 - W)). The y-paths are split over the measured derivatives
// y, ..., y^(q-1) (s^k y = y^(k)); every block is proper.
//
// Discrete blocks:
//   core: the D_L part, inputs (y, y', ..., y^(q-1), u_a, rho), outputs (u_core, eta),
//         Tustin with c = 2 / T or zero-order hold of its state space (built in the time
//         unit T, where its coefficients are O(w_o T));
//   sections: R_i,d(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2), Tustin
//         prewarped at w_i (so R_i,d(e^{j w_i T}) = R_i(j w_i) exactly: the notch of
//         G_d^y and the peak of R stay at w_i) or the step-invariant (ZOH) map, in closed
//         form (resonant_section);
//   reference: k_1 r, or sum_i k_i nabla^(i-1) r with the backward difference
//         nabla = (1 - z^-1) / T for `derivatives` (r is sampled; its derivatives are not
//         inputs);
//   delay: u_a[k] = u[k - K] (with a fraction f of a sample more: u_a[k] = (1 - f) u[k - K]
//         + f u[k - K - 1], the mean of what the plant receives over the sample);
//   predictor (compensation predictor): the control law's row of the core takes the
//         controller's own u and rho_p = eta + P(z) (rho - eta), the observer's row u_a
//         and rho; P is the FIR of 2N taps with P(e^{j w_i T}) = 1 / D(e^{j w_i T}) at
//         every resonance, D(z) the delay line's transfer (predictor_taps), so the
//         estimate's resonant part reaches the plant in phase (docs/implementation.md);
//   the loops u -> u_a, u -> u (predictor) and eta -> rho are solved per sample (a 2 x 2
//         linear system).
#pragma once

#include <vector>

#include "implementation/options.h"
#include "lti/discrete.h"
#include "observer/loop.h"

namespace rgeso::implementation {

// y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2 (x1 = x[k-1], y1 = y[k-1], ...).
struct Section {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// The delta-operator form of a section, delta = (z - 1) / T:
// R(z) = (g0 delta^2 + g1 delta + g2) / (delta^2 + d1 delta + d2), with d1 = (2 + a1) / T,
// d2 = (1 + a1 + a2) / T^2 (and the numerator alike) computed in closed form, not by
// subtracting numbers near 2 and 1: the coefficients keep their digits when w_i T is small.
// e1 = g1 - g0 d1 and e2 = g2 - g0 d2 (the strictly proper part (e1 delta + e2) /
// (delta^2 + d1 delta + d2) = R - g0), also in closed form: the generated C's delta form
// runs out = g0 x + s1, s1 += T (-d1 s1 + s2 + e1 x), s2 += T (-d2 s1 + e2 x).
struct DeltaSection {
  double g0 = 1, g1 = 0, g2 = 0, d1 = 0, d2 = 0;
  double e1 = 0, e2 = 0;
};

// R_i(s) = (s^2 + zeta_n s + w^2) / (s^2 + zeta_d s + w^2) discretised at T, in closed form.
//   tustin: c = w / tan(w T / 2), den0 = c^2 + zeta_d c + w^2,
//           b0 = (c^2 + zeta_n c + w^2) / den0, b1 = a1 = 2 (w^2 - c^2) / den0,
//           b2 = (c^2 - zeta_n c + w^2) / den0, a2 = (c^2 - zeta_d c + w^2) / den0;
//   zoh:    R_i = 1 + (zeta_n - zeta_d) s / (s^2 + zeta_d s + w^2); with sigma = zeta_d / 2,
//           e = exp(-sigma T), and cs, sn = cos(w_d T), sin(w_d T) / w_d (w_d^2 = w^2 - sigma^2;
//           cosh, sinh for an overdamped factor; 1, T when critical): a1 = -2 e cs, a2 = e^2,
//           g = e sn, b0 = 1, b1 = a1 + (zeta_n - zeta_d) g, b2 = a2 - (zeta_n - zeta_d) g.
// Requires 0 < w < pi / T for tustin.
Section resonant_section(DiscretisationMethod method, double sample_time, const Resonance& r);
DeltaSection resonant_delta_section(DiscretisationMethod method, double sample_time, const Resonance& r);

// The taps p_0..p_{2N-1} of P(z) = sum_k p_k z^-k with P(e^{j w_i T}) = 1 / D(e^{j w_i T})
// for the N frequencies w (and their conjugates), D(z) = z^-K (1 - f + f z^-1) the
// observer's delay line: the Newton form of the interpolant in x = z^-1 on the nodes
// e^{-j w_i T}, e^{+j w_i T} expanded into powers of x (closed form, O(N^2); the
// generated set_frequency runs the same steps). For one frequency and f = 0:
// P = [sin((K + 1) theta) - sin(K theta) z^-1] / sin(theta), theta = w T. Empty for N = 0.
// Requires distinct frequencies in (0, pi / T).
std::vector<double> predictor_taps(const std::vector<double>& omega, double sample_time, int delay_samples,
                                   double delay_fraction);

struct DiscreteController {
  DiscretisationMethod method = DiscretisationMethod::tustin;
  double sample_time = 0.0;
  int delay_samples = 1;        // K, the whole samples of the delay
  double delay_fraction = 0.0;  // f in [0, 1): the delay is (K + f) T
  Compensation compensation = Compensation::none;
  // Taps of u_a: u_a[k] = sum_j ua_taps[j] u[k - j] (size K + 1, or K + 2 with a fraction).
  std::vector<double> ua_taps;
  // The predictor's taps p_0..p_{2N-1} (compensation predictor; empty otherwise).
  std::vector<double> predictor;
  // The core's first core_u_states states belong to the control law's row (u_core), the
  // rest to the observer's (eta, f_hat); with the predictor the two take different u and
  // rho inputs.
  Eigen::Index core_u_states = 0;
  int q = 1;  // measured inputs y, ..., y^(q-1)
  double b0 = 1.0;
  std::vector<double> reference;  // u_r[k] = sum_j reference[j] r[k - j]
  // Inputs (y, ..., y^(q-1), u_a, rho), outputs (u_core, eta).
  DiscreteStateSpace core;
  std::vector<Resonance> resonances;
  std::vector<Section> sections;  // R_i,d, in the order of the resonances (rho = prod R_i,d eta)
  // The observer's disturbance estimate (13)-(14), what the ANF consumes:
  // f_hat = rho + N_L (s^n y - b0 u_a - rho) / D_L = Q (s^n y - b0 u_a). The second term is
  // a third output of the core, fn = core_f_hat_C x_core + core_f_hat_D w (w the core's
  // inputs), on the core's own states; f_hat[k] = rho[k] + fn[k].
  Eigen::RowVectorXd core_f_hat_C, core_f_hat_D;
  // The whole controller: inputs (r, y, ..., y^(q-1)), output u at sample k; states
  // (core, the sections' (s1, s2) in transposed direct form II, r[k-1..k-n+1] for the
  // derivative reference, u[k-1..k-K(-1)] for the observer's u_a, and with the predictor
  // v[k-1..k-2N+1] of v = rho - eta).
  DiscreteStateSpace assembled;
};

// Throws InvalidArgument for a sample time that is not finite and > 0, a resonance at or
// above the Nyquist frequency pi / T, a negative delay, or a structure whose y-paths are
// not realisable from the measured derivatives; NumericalError when the per-sample
// loops are singular.
DiscreteController discretise(const ClosedLoop& loop, double sample_time, DiscretisationMethod method,
                              int delay_samples, Compensation compensation = Compensation::none,
                              double delay_fraction = 0.0);
// With the options' delay and compensation at sample_time.
DiscreteController discretise(const ClosedLoop& loop, double sample_time, const ImplementationOptions& options);

// Moves resonance i of c to omega (zeta_n, zeta_d kept): the section and, with the
// predictor, its taps recomputed in closed form (what the generated set_frequency does),
// c.assembled rebuilt. Throws InvalidArgument for i or omega out of range.
void set_frequency(DiscreteController& c, std::size_t i, double omega);

// The assembled state space of c (c's sections may have been retuned).
DiscreteStateSpace assemble(const DiscreteController& c);
// The same states and inputs with the output f_hat[k] (docs/implementation.md): A, B as
// assemble(c), C, D the row of f_hat.
DiscreteStateSpace assemble_f_hat(const DiscreteController& c);

// Response of a discrete state space from zero state to inputs (one row per sample, one
// column per input): one row per sample, one column per output.
Eigen::MatrixXd simulate(const DiscreteStateSpace& ss, const Eigen::MatrixXd& inputs);

}  // namespace rgeso::implementation
