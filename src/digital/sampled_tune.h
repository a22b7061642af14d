// Tuning on the sampled-data loop (docs/digital.md): problem (52) and the margin goals
// imposed on the loop the processor runs (the design discretised with the
// implementation options, the plant by ZOH with the computation delay), solved by Ipopt
// from the continuous optimum with an exchange method, each solve re-checked by the
// export's sampled analysis (implementation::analyse_sampled); and the lowest sampling
// frequency at which such a design exists (tune --fs auto).
//
// Units: rad/s, dB, s; sampling frequencies in Hz.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "implementation/controller.h"
#include "implementation/options.h"
#include "implementation/sampled_data.h"
#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "tuning/options.h"
#include "tuning/tradeoff.h"
#include "tuning/tune.h"

namespace rgeso::digital {

// One local solve (with its exchange rounds) on the sampled loop.
struct SampledAttempt : tuning::LocalSolve {
  std::string origin;          // "continuous" (the continuous optimum), "attempt" (another continuous
                               // attempt's design), "scaled" (the optimum with w_o scaled), "previous"
                               // (a design passing at another rate)
  int rows = 0;                // rows of the last finite problem
  std::vector<double> controller_gains;  // k_1..k_n when the attempt tuned them (empty: the config's)
  bool verified = false;       // the sampled re-check holds every constraint and stability
  double violation = 0.0;      // sum of the re-check's relative violations (0 when verified)

  // Its report keys beside LocalSolve's (the tuned gains, absent when empty, are io's).
  template <class A>
  void visit(A& a) {
    a("origin", origin, "continuous, attempt, scaled or previous (docs/digital.md)");
    a("ipopt_status", ipopt_status, "the solver's status");
    LocalSolve::visit(a);
    a("rows", rows, "rows of the last finite problem");
    a("verified", verified, "the sampled re-check holds every constraint and stability");
    a("violation", violation, "the re-check's sum of relative violations (0 when verified)");
  }
};

struct SampledResult {
  tuning::Status status = tuning::Status::failed;
  std::string message;
  double sampling_frequency_hz = 0.0;
  bool has_design = false;
  ObserverDesign design;
  // The control law's gains k_1..k_n of the design: the config's, or tuned with it
  // (tuning.sampled_gains; gains_tuned true).
  std::vector<double> controller_gains;
  bool gains_tuned = false;
  implementation::DiscreteController controller;   // of `design`
  implementation::SampledAnalysis sampled;         // the re-check: the export's sampled analysis
  LoopAnalysis continuous;                         // the same design's continuous loop
  std::vector<ConstraintValue> continuous_constraints;
  std::vector<SampledAttempt> attempts;
  int best_attempt = -1;
  int iterations = 0;
  double seconds = 0.0;
  // Not met: the requirement the design misses most (largest violation relative to its limit).
  std::optional<ConstraintValue> binding;
  bool verified() const { return has_design && sampled.stable && all_satisfied(sampled.constraints); }

  // Its report keys, `tuning.sampled` (the attempts, the gains, null without a design,
  // and the binding requirement are io's).
  template <class A>
  void visit(A& a) {
    a("status", status, "optimal, feasible, infeasible, budget_ended or failed");
    a("message", message, "one line: what the sampled solve found");
    a("sampling_frequency_hz", sampling_frequency_hz, "the rate tuned at", "Hz");
    a("iterations", iterations, "row evaluations of the solves, all attempts");
    a("seconds", seconds, "wall time of the sampled solve", "s");
    a("best_attempt", best_attempt, "index of the reported attempt (-1: none)");
    a("controller_gains_tuned", gains_tuned, "the gains were tuned with it (tuning.sampled_gains)");
  }
};

// The one rule a spec must meet beyond its own to be tuned on the sampled loop: no robust
// goal (value sets are continuous). Throws InvalidArgument at spec.robust_variation.
void check_sampled_spec(const Spec& spec);

// Tunes on the sampled loop at options.sampling_frequency_hz (required). `continuous` is
// the continuous tune of the same problem (its design and attempts are the starts);
// `extra` designs are tried first (a design passing at another rate). With
// tuning_options.sampled_gains tuned (or auto, after no start met the spec with the
// structure's gains) the control law's gains are variables too (ln k_j, within a factor
// e^6 of the structure's, which must all be > 0): starts from the least-violating design
// found with the structure's gains, with those gains and with the gains of (s + w_c)^n
// (damping 0.7 for n = 2) at w_c = 1, 2, 4, 8 times the structure's |k_1|^(1/n). The robust
// goal is not supported here (value sets are continuous): InvalidArgument at
// spec.robust_variation.
SampledResult tune_sampled(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                           const Spec& spec, const implementation::ImplementationOptions& options,
                           const tuning::Result& continuous, const tuning::TuningOptions& tuning_options,
                           const std::vector<ObserverDesign>& extra = {});

// A sampled result in the form the continuous tuner's callers read (tradeoff, table):
// status, message, design, the sampled analysis and constraints, effort.
tuning::Result as_result(const SampledResult& r);

// The continuous tune of a spec (from the optional start; its global phase skipped when
// options.global_evaluations is 0) followed by tune_sampled, as a tuning::Result; the
// robust goal is refused as in tune_sampled.
tuning::Result tune_on_sampled_loop(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                                    const Spec& spec, const implementation::ImplementationOptions& options,
                                    const std::optional<ObserverDesign>& start,
                                    const tuning::TuningOptions& tuning_options);

// The export's sampled analysis of a loop at options.sampling_frequency_hz (required): the
// loop discretised with the options, closed with the ZOH plant and the delay; constraints
// of spec (when given) at the design frequencies.
implementation::SampledAnalysis analyse_on_sampled_loop(const ClosedLoop& loop, const Spec* spec,
                                                        const std::vector<double>& design_frequencies,
                                                        const implementation::ImplementationOptions& options);

// Whether design d meets every requirement of spec on the sampled loop (the export's
// sampled analysis, stability included).
bool meets_on_sampled_loop(const LoopStructure& structure, const ObserverDesign& d, const Spec& spec,
                           const std::vector<double>& design_frequencies,
                           const implementation::ImplementationOptions& options);

// The tradeoff's domain of the sampled loop at options.sampling_frequency_hz (required;
// the domain holds copies of its arguments).
tuning::Domain sampled_domain(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                              const implementation::ImplementationOptions& options);

// One rate tried by the search.
struct RateTrial {
  double sampling_frequency_hz = 0.0;
  tuning::Status status = tuning::Status::failed;
  bool passed = false;          // a verified design exists at this rate
  double omega_o = 0.0;         // of its design (0 without one)
  std::string binding;          // not passed: the requirement missed most ("" when none)

  // Its report keys, `tuning.sampling_frequency_search[]` (w_o and the binding, null
  // without them, are io's).
  template <class A>
  void visit(A& a) {
    a("sampling_frequency_hz", sampling_frequency_hz, "the rate tried", "Hz");
    a("status", status, "the sampled solve's status there");
    a("passed", passed, "a verified design exists at this rate");
  }
};

struct RateSearch {
  bool found = false;
  double minimum_sampling_frequency_hz = 0.0;  // lowest passing rate (0 when not found)
  double lower_bound_hz = 0.0;                 // the Nyquist bound: f_s > highest required frequency / pi
  std::vector<RateTrial> trials;               // in the order tried
  SampledResult best;                          // the tune at the lowest passing rate (else the last tried)
};

// The lowest f_s (Hz) at which tune_sampled returns a verified design: a geometric scan
// upward from 1.05 x the Nyquist bound (or from first_hz when that is higher; ratio 1.5,
// at most `max_scan` rates) to the first
// passing rate, then bisection in log f between it and the last failing one until their
// ratio is below 1 + rel_tol. Assumes that a rate passing implies every higher one does
// (docs/digital.md); every rate tried is reported.
RateSearch minimum_tuned_sampling_frequency(const LoopStructure& structure,
                                            const std::vector<Disturbance>& disturbances, const Spec& spec,
                                            implementation::ImplementationOptions options,
                                            const tuning::Result& continuous,
                                            const tuning::TuningOptions& tuning_options, int max_scan = 14,
                                            double rel_tol = 0.02, double first_hz = 0.0);

}  // namespace rgeso::digital
