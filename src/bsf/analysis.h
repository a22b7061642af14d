// Analysis of a BSF design (docs/bsf.md): the sensitivity functions on the unit circle,
// the attenuation at each w_i against M_i, the largest amplification outside the
// attenuation bands (waterbed), margins and closed-loop poles.
//
// Conventions as bsf/design.h; responses are functions of w in rad/s on [0, pi / T]
// (z = e^{j w T}); dB = 20 log10 |.|. Every response is evaluated from its factors
// (each BSF section, the extra poles, S', R' and the plant polynomials separately), so
// the notches keep their depth.
#pragma once

#include <vector>

#include "bsf/design.h"
#include "lti/frequency_response.h"

namespace rgeso::bsf {

// The responses of the closed loop with controller (R, S) = (H_R1 R', H_S1 S_BSF S').
struct Responses {
  const Design* design = nullptr;
  const RstController* controller = nullptr;
  cplx syp(double w) const;              // S_yp = A S / P: output disturbance p -> y (17)
  cplx sup(double w) const;              // S_up = -A R / P: output disturbance p -> u
  cplx input_to_output(double w) const;  // z^-d B S / P = G S_yp: disturbance at the plant input -> y
  cplx loop(double w) const;             // L = z^-d B R / (A S), loop broken at the plant input
  cplx central_syp(double w) const;      // A S_0 / P_0: the central controller's S_yp
};
Responses responses(const Design& d, const RstController& k);

// The attenuation at one w_i.
struct AttenuationPoint {
  double frequency = 0;   // w_i, rad/s
  double value_db = 0;    // 20 log10 |S_yp(e^{j w_i T})|
  double target_db = 0;   // -M_i
  double filter_db = 0;   // 20 log10 |S_BSF_i / P_BSF_i| at w_i (= -M_i by the prewarping)
  double central_db = 0;  // 20 log10 |S_yp| of the central controller at w_i
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("frequency", frequency, "w_i", "rad/s");
    a("value_db", value_db, "20 log10 |S_yp| at w_i", "dB");
    a("target_db", target_db, "-M_i", "dB");
    a("filter_db", filter_db, "the BSF alone, 20 log10 |S_BSF_i / P_BSF_i| at w_i", "dB");
    a("central_db", central_db, "20 log10 |S_yp| of the central controller at w_i", "dB");
  }
};

// An attenuation band [lo, hi] (rad/s): where the i-th BSF gives at least half its
// attenuation in dB, |F_i| <= 10^(-M_i/40): w_i (sqrt(1 + k^2) -+ k) with k = zeta_d
// 10^(-M_i/40) for the continuous (11), mapped to discrete frequency by the prewarped
// Tustin map w_d = (2/T) atan(w tan(w_i T/2) / w_i).
struct Band {
  double lo = 0, hi = 0;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("lo", lo, "lower end of the attenuation band around w_i", "rad/s");
    a("hi", hi, "upper end", "rad/s");
  }
};
std::vector<Band> attenuation_bands(const Design& d);

// max |G| over [lo, hi] from the samples of `grid` inside it, both ends, and every local
// maximum refined by Brent's maximiser; the value as a ratio and where it is.
struct IntervalPeak {
  double gain = 0, frequency = 0;
};
IntervalPeak interval_peak(const Response& g, double lo, double hi, const std::vector<double>& grid);

struct ClosedLoopPoles {
  std::vector<cplx> expected;     // roots in z of P_0 P_BSF, with the zeros at z = 0 that
                                  // pad it to the state-space order
  std::vector<cplx> eigenvalues;  // of the balanced state-space closed loop (plant and
                                  // controller realisations), matched to `expected`
  double discrepancy = 0;         // max over distinct expected roots of |mean of its
                                  // matched eigenvalues - root| / max(1, |root|)
  double spectral_radius = 0;     // max |expected root|
  bool stable = false;            // spectral radius < 1
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("stable", stable, "spectral radius < 1");
    a("spectral_radius", spectral_radius, "max |expected root|");
    a("poles", eigenvalues, "eigenvalues of the balanced state-space closed loop, in z");
    a("expected_poles", expected, "roots in z of P_0 P_BSF");
    a("pole_cross_check", discrepancy, "max relative distance of the eigenvalues from the expected roots");
  }
};

struct Analysis {
  double nyquist = 0;  // pi / T, rad/s
  std::vector<AttenuationPoint> attenuation;
  std::vector<Band> bands;
  IntervalPeak max_amplification;  // max |S_yp| outside the bands, over [0, pi / T]
  Peak syp_peak, sup_peak;         // ||S_yp||_inf, ||S_up||_inf
  double modulus_margin = 0;       // 1 / ||S_yp||_inf = min |1 + L|
  Margins margins;                 // of L (delay margin in seconds)
  ClosedLoopPoles poles;
  std::vector<double> grid;  // frequencies the responses were sampled at
};

// The discrete closed loop as a state-space model (input: output disturbance p; output
// 0: y, output 1: u), from realisations of z^-d B / A and of R / S (lti/discrete.h): an
// independent computation of S_yp and S_up and of the closed-loop poles.
DiscreteStateSpace closed_loop_state_space(const Design& d, const RstController& k);

// Throws NumericalError when the eigenvalues do not match the roots of P_0 P_BSF to
// 1e-6 (relative, cluster means).
Analysis analyse(const Design& d, const RstController& k);

}  // namespace rgeso::bsf
