// Problem (52) and its margin goals on the sampled-data loop (docs/digital.md): the
// design x (tuning's variables, x = (ln w_o, ln zeta_n, ln zeta_d)) is discretised with
// the implementation options (method, delay, compensation) at T, closed with the plant by
// ZOH and the computation delay (implementation/sampled_data), and every constraint row
// is evaluated on that loop: gains of G_d^y, S or S - 1/2 at e^{j w T} up to the Nyquist
// frequency, phase/gain/delay margins at the crossings of L(z), and the abscissa of the
// closed-loop poles ln|z| / T.
//
// Conventions: rad/s, dB, deg, s; rows g(x) <= 0 as in tuning/problem.h.
#pragma once

#include <memory>
#include <vector>

#include "implementation/controller.h"
#include "implementation/options.h"
#include "implementation/sampled_data.h"
#include "tuning/problem.h"

namespace rgeso::digital {

// One design on the sampled loop: its continuous loop, the discrete controller and the
// loop with the ZOH plant (the plant is the problem's, computed once).
struct SampledPoint {
  ClosedLoop loop;
  implementation::DiscreteController controller;
  implementation::SampledLoop sampled;  // sampled.controller points at `controller`

  SampledPoint(ClosedLoop l, implementation::DiscreteController c, const DiscreteStateSpace& plant);
  SampledPoint(const SampledPoint&) = delete;
  SampledPoint& operator=(const SampledPoint&) = delete;
};

// The limit (dB) of a peak row's response for the spec's goal of that kind: M for hinf,
// -20 log10 m for modulus_margin (|S| <= 1/m), -20 log10 alpha for disk_margin.
double goal_limit_db(ConstraintKind kind, const Spec& spec);

// 20 log10 |H(e^{j w T})| of a point constraint's response (G_d^y, S or S - 1/2 by kind).
double response_db(const implementation::SampledLoop& loop, ConstraintKind kind, double w);

// A point row's gain: at its frequency, or with track > 0 the maximum over
// [w e^-track, w e^track] clipped to (0, pi / T] (Brent in ln w); `at` the frequency used.
double point_gain_db(const implementation::SampledLoop& loop, const tuning::GainPoint& p, double* at = nullptr);

// A crossing row on L(e^{j w T}): the crossing of |L| = 1 (phase and delay margin) or of
// arg L = 180 deg (gain margin) nearest to c.frequency within ln-distance c.track (below
// the Nyquist frequency), refined by Brent; g as tuning::Problem::crossing_goal scales it
// (deg for PM, dB for GM with the row's side, 1 - DM / limit for DM); found false when
// no such crossing lies in the bracket.
tuning::CrossingValue crossing_value(const implementation::SampledLoop& loop, const tuning::CrossingGoal& c);

class SampledProblem {
 public:
  // `problem` gives the variables, the box and the spec's point rows (S_i, P_i).
  SampledProblem(const tuning::Problem& problem, const implementation::ImplementationOptions& options,
                 double sample_time);

  const tuning::Problem& problem() const { return *problem_; }
  double sample_time() const { return sample_time_; }
  double nyquist() const { return M_PI / sample_time_; }
  const implementation::ImplementationOptions& options() const { return options_; }

  // Throws as implementation::discretise does (a NumericalError for singular per-sample loops).
  // x is the tuning variables, optionally followed by ln k_1..ln k_n: the control law's
  // gains free with the design (tuning.sampled_gains); without them the problem's own gains.
  std::unique_ptr<SampledPoint> at(const std::vector<double>& x) const;
  std::unique_ptr<SampledPoint> at(const ObserverDesign& d, const std::vector<double>& gains = {}) const;
  // The number of design variables (x beyond them: ln of the gains).
  std::size_t design_variables() const { return design_variables_; }
  ObserverDesign design(const std::vector<double>& x) const;
  std::vector<double> controller_gains(const std::vector<double>& x) const;  // the problem's own without gain variables

  // The rows of one finite problem (the exchange's current set).
  std::vector<tuning::GainPoint> gains;       // limits in dB (backoff applied at evaluation)
  std::vector<tuning::CrossingGoal> crossings;
  bool stability = true;
  double stability_target = 0.0;  // rad/s: max ln|z| / T <= this
  double backoff_db = 0.0;

  std::size_t rows() const { return gains.size() + crossings.size() + (stability ? 1 : 0); }
  // Row values at x; `found[j]` false for a crossing row without its crossing (value -1).
  void values(const std::vector<double>& x, std::vector<double>& g, std::vector<char>* found = nullptr) const;
  // Values and, when jac != nullptr, the row-major Jacobian by central differences of
  // values() (step 1e-5 in ln units; one-sided for a crossing row whose crossing is found
  // on one side only, zero where it is found on neither).
  void evaluate(const std::vector<double>& x, std::vector<double>& g, std::vector<double>* jac) const;

  // The spec's own point rows: S_i at w_i, P_i at w_i (1 -+ gamma_i).
  void add_spec_points();
  // Fixed H-inf (and modulus / disk margin) rows on a log set of `per_decade` points from
  // `w_lo` to the Nyquist frequency, plus a tracked row at every local maximum of the
  // response at x above its limit minus `window_db`.
  void add_peak_rows(const std::vector<double>& x, double w_lo, int per_decade, double window_db);
  // The PM, GM and DM rows at every crossing of `margins` (replacing earlier ones).
  void set_crossings(const Margins& margins);

 private:
  const tuning::Problem* problem_;
  implementation::ImplementationOptions options_;
  double sample_time_;
  std::size_t design_variables_;
  DiscreteStateSpace plant_;
};

}  // namespace rgeso::digital
