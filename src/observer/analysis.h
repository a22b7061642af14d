// Closed-loop analysis of a ClosedLoop: poles (balanced state space, each certified by
// its eigenvalue condition bound or by the polished roots of the characteristic
// polynomial), frequency grids that
// resolve every resonance, margins of L = C_F Gp and peaks of the closed-loop responses.
#pragma once

#include <vector>

#include "lti/frequency_response.h"
#include "lti/state_space.h"
#include "observer/loop.h"

namespace rgeso {

// Closed loop (r = 0) in the scaled time variable t = s / alpha:
// states = plant (controllable canonical) then controller C_F (observable canonical,
// one input per measured derivative y, ..., y^(q-1)). Eigenvalues times alpha are the
// closed-loop poles.
struct ScaledStateSpace {
  StateSpace ss;
  double alpha = 1.0;
};
ScaledStateSpace closed_loop_state_space(const ClosedLoop& loop);

struct PoleOptions {
  double stability_tolerance = 1e-9;  // stable if Re p < -tol * max(1, |p|)
  // Relative accuracy every pole must be certified to (and which robust coverage trusts):
  // min(condition bound, |p_ss - p_poly|) / max(1, |p|).
  double cross_check_tolerance = 1e-6;
};

struct ClosedLoopPoles {
  std::vector<cplx> poles;             // eigenvalues of the balanced state-space closed loop (a root of Gc where only its inclusion disk certifies it)
  std::vector<cplx> polynomial_roots;  // polished roots of Gc matched to `poles` where they agree; else the pole
  double spectral_abscissa = 0.0;      // max Re p
  double cross_check_discrepancy = 0.0;  // max over poles of the certified relative accuracy
  bool stable = false;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("stable", stable, "every closed-loop pole in Re p < 0");
    a("spectral_abscissa", spectral_abscissa, "max Re p", "rad/s");
    a("poles", poles, "the closed-loop poles", "rad/s");
    a("pole_cross_check", cross_check_discrepancy,
      "the relative accuracy every pole is certified to, at most 1e-6: per pole the smaller of its eigenvalue "
      "condition bound, kappa times the backward error of the balanced state-space eigenpair, and its "
      "disagreement with the polished root of the characteristic polynomial");
  }
};

// Throws NumericalError when the eigen solver fails or a pole is certified neither by its
// condition bound, nor by the polynomial roots, nor by an isolated inclusion disk of a
// simple root of Gc, to the cross-check tolerance (docs/margins.md).
ClosedLoopPoles closed_loop_poles(const ClosedLoop& loop, const PoleOptions& opt = {});

// Every feature of the loop's pieces plus the closed-loop poles (natural frequencies, and
// the damped frequency of lightly damped pairs: resonance peaks of the closed-loop
// responses).
std::vector<FrequencyFeature> analysis_features(const ClosedLoop& loop, const std::vector<cplx>& poles);

// L(s) ~ gain s^(-integrators) as s -> 0, from the lowest non-zero coefficients of the
// loop's numerator and denominator pieces (exact zeros only).
LowFrequencyAsymptote low_frequency_asymptote(const ClosedLoop& loop);

struct LoopAnalysis {
  ClosedLoopPoles poles;
  Margins margins;
  Peak gdy_peak;   // ||G_d^y||_inf
  Peak sensitivity_peak;  // ||S||_inf, S = 1/(1 + L); modulus margin = 1 / gain
  DiskMargin disk_margin;  // symmetric disk margin; alpha = 0 for an unstable closed loop
  std::vector<double> grid;  // base grid used (features included)
};

LoopAnalysis analyse(const ClosedLoop& loop, const GridOptions& grid_options = {}, const PoleOptions& pole_options = {});

// Margins only (benchmark path): grid from the loop's features, no pole computation.
Margins loop_margins(const ClosedLoop& loop, const GridOptions& grid_options = {});

}  // namespace rgeso
