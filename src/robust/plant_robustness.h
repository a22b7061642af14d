// Robustness to the plant (Section 6.3 of the RGESO paper): Monte Carlo perturbation of
// the true plant's coefficients with the controller fixed, and the largest input delay
// the loop tolerates compared with the delay margin t_m = PM / W_c (Tables 5, 6).
//
// Conventions: the true plant Gp = num/den (ascending coefficients); a perturbation
// multiplies every coefficient of num and every coefficient of den except its leading
// one by (1 + d), d uniform in [-F, F] (for the VCM: b0, p1, p2 of (58)). The controller
// (b0 of (1), gains, observer) stays as designed. Delays in seconds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algebra/fields.h"
#include "observer/analysis.h"

namespace rgeso::robust {

struct PlantPerturbationOptions {
  double fraction = 0.5;       // F: each coefficient within (1 -+ F) of its value
  int samples = 1000;          // uniformly random perturbations
  std::uint64_t seed = 1;      // seed of the samples
  bool corners = true;         // also every extreme combination (each coefficient at +-F), up to 2^12 of them
  PoleOptions poles;           // stability tolerance of the closed-loop pole computation

  // The config keys (section `robust.plant_perturbation`; poles is not a key).
  template <class Archive>
  void visit(Archive& a) {
    a("fraction", fraction, "F: each coefficient within (1 -+ F) of its value", "1", in_right_open(0, 1));
    a("samples", samples, "uniformly random perturbations", "", in(0, 1e7));
    a("seed", seed, "seed of the samples", "", at_least(0));
    a("corners", corners, "also every extreme combination (each coefficient at +-F), up to 2^12 of them");
  }
  // Throws InvalidArgument("robust.plant_perturbation.<key>", rule with the value).
  void validate() const;
};

// The result structs below declare their report keys in visit() (io/result_fields.h;
// the keys "plant_monte_carlo" and "delay" of "robust", docs/robust.md). A key computed
// from the members (all_stable, order, ratio) is written and documented; a reader of a
// report ignores it.
struct PerturbedPlant {
  std::vector<double> num, den;  // ascending coefficients of the perturbed plant
  double spectral_abscissa = 0.0;
  template <class A>
  void visit(A& a) {
    std::string order = "ascending";
    a("num", num, "the perturbed plant's numerator coefficients");
    a("den", den, "its denominator coefficients");
    a("spectral_abscissa", spectral_abscissa, "max Re of the closed loop's poles", "rad/s");
    a("order", order, "the coefficients' order: ascending powers of s");
  }
};

struct PlantPerturbationResult {
  double fraction = 0.0;
  int samples = 0;               // random samples evaluated
  int corners = 0;               // extreme combinations evaluated
  int stable = 0;                // stable closed loops among samples + corners
  int unstable = 0;
  double worst_spectral_abscissa = -INFINITY;  // largest max Re p over every evaluated plant
  std::optional<PerturbedPlant> first_unstable;
  std::uint64_t seed = 0;
  bool all_stable() const { return unstable == 0; }
  template <class A>
  void visit(A& a) {
    bool all = all_stable();
    a("fraction", fraction, "each coefficient perturbed within +-fraction of its value");
    a("samples", samples, "random plants evaluated");
    a("corners", corners, "extreme coefficient combinations evaluated");
    a("seed", seed, "seed of the random plants");
    a("stable", stable, "stable closed loops among samples + corners");
    a("unstable", unstable, "unstable ones");
    a("all_stable", all, "no unstable closed loop");
    a("worst_spectral_abscissa", worst_spectral_abscissa, "largest max Re p over every evaluated plant", "rad/s");
    a("first_unstable", first_unstable, "the first unstable plant met (null: none)");
  }
};

// Throws InvalidArgument for bad options, NumericalError when a pole computation
// cannot be trusted.
PlantPerturbationResult plant_monte_carlo(const ClosedLoop& loop, const PlantPerturbationOptions& opt = {});

struct DelayOptions {
  int pade_order = 8;            // (n, n) Pade approximant of exp(-s tau) in the delayed loop
  double relative_tolerance = 1e-4;  // bisection on tau stops at this relative bracket width
  double check_fraction = 0.02;  // stability is also reported at tau = t_m (1 -+ this)

  // The config key (in section `robust`; the tolerances are not keys).
  template <class Archive>
  void visit(Archive& a) {
    a("delay_pade_order", pade_order, "(n, n) Pade order of the delay", "", in(1, 20));
  }
  // Throws InvalidArgument("robust.<key>", ...); the tolerances by their member names.
  void validate() const;
};

struct DelayResult {
  std::optional<double> delay_margin_s;   // t_m = min_k PM_k / W_k of L (analysis margins)
  std::optional<double> delay_tolerance_s;  // largest tau with a stable delayed loop (Pade + bisection)
  bool stable_below = false;     // delayed loop stable at tau = t_m (1 - check_fraction)
  bool unstable_above = false;   // delayed loop unstable at tau = t_m (1 + check_fraction)
  int pade_order = 0;
  // t_tol / t_m: empty unless both and t_m > 0.
  std::optional<double> ratio() const {
    if (!delay_margin_s || !delay_tolerance_s || !(*delay_margin_s > 0)) return std::nullopt;
    return *delay_tolerance_s / *delay_margin_s;
  }
  template <class A>
  void visit(A& a) {
    std::optional<double> r = ratio();
    a("delay_margin_s", delay_margin_s, "t_m = min_k PM_k / W_k of L (null: none)", "s");
    a("delay_tolerance_s", delay_tolerance_s, "largest tau with a stable delayed loop (Pade + bisection)", "s");
    a("ratio", r, "delay_tolerance_s / delay_margin_s (null unless both and t_m > 0)");
    a("stable_below_margin", stable_below, "the delayed loop is stable at tau = 0.98 t_m");
    a("unstable_above_margin", unstable_above, "the delayed loop is unstable at tau = 1.02 t_m");
    a("pade_order", pade_order, "order of the Pade approximation of e^{-s tau}");
  }
};

// Is the loop with L(s) e^{-s tau} stable? Characteristic polynomial
// Den(s) P(s tau) + Num(s) P(-s tau), with L = Num/Den (Den + Num = Gc, (54)) and
// P the Pade polynomial of order n.
bool delayed_loop_stable(const ClosedLoop& loop, double tau, int pade_order = 8, double stability_tolerance = 1e-9);

DelayResult delay_tolerance(const ClosedLoop& loop, const DelayOptions& opt = {});

}  // namespace rgeso::robust
