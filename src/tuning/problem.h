// Problem (52) of Piao et al. 2024 in logarithmic variables, with exact first
// derivatives: the constraint functions the global phase, Ipopt and the exchange
// method share.
//
// Conventions: x = (ln w_o, ln zeta_n[0..N), ln zeta_d[0..N)) (natural logs; w_o and
// the zetas in rad/s); gains in dB (20 log10|G_d^y(jw)|); gradients are d/dx.
// Every gain constraint is written g = gain_db - limit_db <= 0.
#pragma once

#include <vector>

#include "observer/loop.h"
#include "observer/spec.h"

namespace rgeso::tuning {

// One point constraint 20 log10|H(j w)| <= limit_db: H = G_d^y for (52)'s attenuation
// (S_i), band_low / band_high (P_i) and hinf (M at one w); H = S = 1/(1 + L) for
// modulus_margin (limit -20 log10 m); H = S - 1/2 for disk_margin (limit 20 log10 alpha).
struct GainPoint {
  ConstraintKind kind = ConstraintKind::hinf;
  int index = -1;          // disturbance index, -1 for hinf
  double frequency = 0.0;  // rad/s
  double limit_db = 0.0;
  // > 0: a tracked peak: the gain is max over w in [frequency e^-track, frequency e^track]
  // (Brent), its gradient that at the maximiser (envelope theorem), so the constraint
  // follows the peak smoothly as x moves.
  double track = 0.0;
  // With `follow` (|S| and |S - 1/2| goal points, docs/tuning.md "Goals") the bracket also
  // follows a maximiser that sits on its edge, up to 4 in ln w: crossover peaks move with w_o.
  bool follow = false;
};

// A margin goal at one crossing of L (docs/tuning.md, "Goals"): phase_margin and
// delay_margin at a gain crossing |L| = 1, gain_margin at a phase crossing (L < 0 real).
// The crossing followed is the root of ln|L| (or of Im L/|L|) nearest to `frequency`
// within ln-distance `track` (brackets doubling from 0.01, refined by Brent); its value's
// gradient includes the crossing's move (implicit function theorem). A crossing that
// leaves that range makes the constraint vacuous until the next exchange round finds the
// crossings again (the re-check is on the real margins, never on this surrogate).
struct CrossingGoal {
  ConstraintKind kind = ConstraintKind::phase_margin;
  double frequency = 0.0;  // rad/s, where the crossing was found
  double track = 1.0;      // ln-frequency reach of the search for the crossing
  double limit = 0.0;      // deg, dB or s
  int side = -1;           // gain_margin: -1 at |L| < 1 (GM > 0), +1 at |L| > 1 (GM < 0)
};

// Value g <= 0 of a crossing goal (scaled: deg for PM, dB for GM, g = 1 - DM/limit for
// DM) and its gradient; `at` the crossing used; false (g = -1, zero gradient) when the
// crossing has left its bracket.
struct CrossingValue {
  bool found = false;
  double g = -1.0;
  double frequency = 0.0;
  double margin = 0.0;  // PM (deg), GM (dB) or DM (s) at the crossing
};

// Rightmost closed-loop pole and the gradient of its real part.
struct Abscissa {
  double value = 0.0;        // max Re p (rad/s)
  cplx pole;                 // the pole attaining it (Im >= 0 of a pair)
  std::vector<double> grad;  // d value / dx; empty when not requested
};

class Problem {
 public:
  // `omegas`: the resonance frequencies = design frequencies of S_i, P_i (spec.design_frequencies).
  Problem(LoopStructure structure, std::vector<double> omegas, Spec spec);

  std::size_t dimension() const { return 1 + 2 * resonances(); }
  std::size_t resonances() const { return structure_.observer == ObserverType::rgeso ? omegas_.size() : 0; }
  const LoopStructure& structure() const { return structure_; }
  const Spec& spec() const { return spec_; }
  const std::vector<double>& omegas() const { return omegas_; }

  ObserverDesign design(const std::vector<double>& x) const;
  std::vector<double> variables(const ObserverDesign& d) const;
  ClosedLoop loop(const std::vector<double>& x) const { return ClosedLoop(structure_, design(x)); }

  // Box of (52): ln omega_min <= x_0 <= ln omega_o_max, ln zeta_min <= x_k <= ln zeta_max.
  std::vector<double> lower() const;
  std::vector<double> upper(double omega_o_max) const;

  // S_i at w_i and P_i at w_i (1 -+ gamma_i), as the spec imposes them.
  const std::vector<GainPoint>& point_constraints() const { return points_; }
  bool has_hinf() const { return spec_.hinf_db.has_value(); }
  double hinf_db() const { return spec_.hinf_db.value_or(0.0); }

  // 20 log10|G_d^y(jw)| and, when grad != nullptr, its gradient w.r.t. x (dimension()).
  static double gain_db(const ClosedLoop& loop, double w, double* grad);
  // 20 log10|H(jw)| of a point constraint's response H (G_d^y, S or S - 1/2, by kind) and its gradient.
  static double response_db(const ClosedLoop& loop, ConstraintKind kind, double w, double* grad);
  // A crossing goal at x's loop (gradient into grad when given).
  static CrossingValue crossing_goal(const ClosedLoop& loop, const CrossingGoal& c, double* grad);
  // The crossing goals of spec's PM, GM and DM limits at every crossing of the loop's
  // margins; each one's reach is at most 1 and 0.45 of the ln distance to its neighbouring
  // crossings of the same type.
  std::vector<CrossingGoal> crossing_goals(const Margins& m) const;
  // The gain of one point constraint (tracked or fixed); `at` receives the frequency used.
  static double point_gain_db(const ClosedLoop& loop, const GainPoint& p, double* grad, double* at = nullptr);
  // Rightmost pole of Gc = Rd Cd + Rn Cn (54) and d Re p / dx from the implicit function
  // theorem, dp/dv = -(dGc/dv)(p) / Gc'(p) (simple pole). `with_grad` false skips it.
  Abscissa abscissa(const ClosedLoop& loop, bool with_grad) const;
  // The same from the roots of Gc already computed (closed_loop_roots).
  Abscissa abscissa(const ClosedLoop& loop, const std::vector<cplx>& roots, bool with_grad) const;
  static std::vector<cplx> closed_loop_roots(const ClosedLoop& loop) { return loop.characteristic_polynomial().roots(); }
  // Largest gain near the lightly damped closed-loop poles p (|Re p| < 0.2 |Im p|): the
  // maximum of the gain over w in Im p -+ max(5 |Re p|, 0.002 Im p) (Brent) for each, which no fixed
  // frequency set resolves; gradient at the maximiser. -inf (no grad) without such poles.
  double pole_peak_db(const ClosedLoop& loop, double* grad, double* at = nullptr) const;
  // `xtol` is Brent's relative tolerance on the peak's frequency: the peak's value errs by
  // O(xtol^2) only (a maximum), so a value-only caller (the global phase's merit) may pass
  // a loose one; the gradient, taken at the maximiser, needs the tight default.
  double pole_peak_db(const ClosedLoop& loop, const std::vector<cplx>& roots, double* grad, double* at = nullptr,
                      double xtol = 1e-13) const;

 private:
  LoopStructure structure_;
  std::vector<double> omegas_;
  Spec spec_;
  std::vector<GainPoint> points_;
};

}  // namespace rgeso::tuning
