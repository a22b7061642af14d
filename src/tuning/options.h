// TuningOptions and outcome types of the tuner for problem (52) (Piao et al. 2024, Sec. 5.1).
//
// Conventions: frequencies and bandwidths in rad/s; gains and their limits in dB
// (20 log10|G|); optimisation variables are natural logarithms: x = (ln w_o,
// ln zeta_n[0..N), ln zeta_d[0..N)); times in seconds.
#pragma once

#include <functional>
#include <string>

#include "algebra/enum_names.h"
#include "algebra/fields.h"

namespace rgeso::tuning {

// NLopt algorithm of the global phase (all derivative-free, bound-constrained).
enum class GlobalAlgorithm {
  crs2_lm,   // GN_CRS2_LM: controlled random search with local mutation
  isres,     // GN_ISRES: improved stochastic ranking evolution strategy
  direct_l,  // GN_DIRECT_L: locally biased DIRECT (deterministic)
  esch,      // GN_ESCH: evolutionary strategy
  mlsl_lds,  // G_MLSL_LDS: multi-level single linkage on a Sobol sequence, LN_BOBYQA locally
};
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<GlobalAlgorithm> kGlobalAlgorithmNames[] = {{GlobalAlgorithm::crs2_lm, "crs2_lm"}, {GlobalAlgorithm::isres, "isres"}, {GlobalAlgorithm::direct_l, "direct_l"}, {GlobalAlgorithm::esch, "esch"}, {GlobalAlgorithm::mlsl_lds, "mlsl_lds"}};
constexpr const auto& enum_names(GlobalAlgorithm) { return kGlobalAlgorithmNames; }
inline std::string to_string(GlobalAlgorithm v) { return enum_name(kGlobalAlgorithmNames, v); }
// Throws InvalidArgument("tuning.global_algorithm", ...) for an unknown name.
GlobalAlgorithm global_algorithm_from_string(const std::string& name);

// The control law's gains k_1..k_n of (19) when tuning on the sampled-data loop
// (docs/digital.md, "Tuning the controller gains"): fixed (the config's), tuned (free
// with the observer's design, from the config's and from gains of faster and slower
// closed-loop bandwidths), automatic ("auto": fixed, then tuned when no design meets the
// spec with the config's gains).
enum class SampledGains { fixed, automatic, tuned };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<SampledGains> kSampledGainsNames[] = {{SampledGains::fixed, "fixed"}, {SampledGains::automatic, "auto"}, {SampledGains::tuned, "tuned"}};
constexpr const auto& enum_names(SampledGains) { return kSampledGainsNames; }
inline std::string to_string(SampledGains v) { return enum_name(kSampledGainsNames, v); }

// What one tuning run concluded (docs/tuning.md, "Statuses").
enum class Status {
  optimal,     // a local optimum of (52) that the independent re-check confirms
  infeasible,  // no start reached a design meeting (52): the least-violating one is reported
  failed,      // every local solve failed (Ipopt/NLopt codes in the attempts); no design
  budget_ended,  // tuning.max_seconds ended first: the best verified design so far (else the least-violating one, else none)
  feasible,    // the lowest re-checked design meeting every constraint, but no local solve converged there: not a proven local optimum
};
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Status> kStatusNames[] = {{Status::optimal, "optimal"}, {Status::infeasible, "infeasible"}, {Status::failed, "failed"}, {Status::budget_ended, "budget_ended"}, {Status::feasible, "feasible"}};
constexpr const auto& enum_names(Status) { return kStatusNames; }
inline std::string to_string(Status v) { return enum_name(kStatusNames, v); }

// Progress of the global phase, for a caller that wants to show it (the CLI does on a tty).
struct Progress {
  int evaluations = 0;        // merit evaluations so far
  int budget = 0;             // global_evaluations
  double best_omega_o = 0.0;  // w_o of the best merit so far (rad/s)
  double best_violation_db = 0.0;  // its summed constraint violation (dB)
};

struct TuningOptions {
  // Global phase (NLopt: derivative-free search on an exact-penalty merit, SLSQP polish).
  GlobalAlgorithm global_algorithm = GlobalAlgorithm::crs2_lm;
  unsigned seed = 20240521;            // NLopt random seed: same config and seed -> same design
  int global_evaluations = 1500;       // merit evaluations of the global phase (0: no global phase)
  int global_runs = 3;                 // independent NLopt runs (seeds seed + 7919 k) sharing the budget
  int polish_starts = 12;              // global-phase points polished by NLopt LD_SLSQP
  int polish_evaluations = 60;         // SLSQP evaluations per polish (0: no polishing)
  int starts = 2;                      // Ipopt solves, from the best polished points
  double start_separation = 0.3;       // min inf-norm distance between two starts (ln units)
  double penalty_per_db = 1.0;         // merit = ln w_o + penalty_per_db * sum of violations (dB)
  double omega_o_max = 0.0;            // upper end of the w_o box (rad/s); 0: 100 x max(omega_min, w_i), 1e4 x for a geso
  int global_points_per_decade = 16;   // density of the H-inf frequency set (merit, SLSQP, Ipopt's fixed set)
  int role_starts = 2;                 // structured starts (role families of the resonances), each a full local solve before the random search's (0: none)
  int role_evaluations = 8000;         // merit evaluations of the structured starts (all role assignments when they fit)
  int role_rank = 10;                  // structured assignments (best ladder merit first) ranked by a short local solve (0: all)
  int role_rank_iterations = 6;        // Ipopt iterations of that short solve (0: rank by the ladder's merit)
  int goal_steps = 4;                  // margin goals: continuation steps from the (52) optimum of the best structured start (0: none)
  // Local phase (Ipopt) and exchange method.
  int max_iterations = 100;            // Ipopt iterations per solve
  int persist_solves = 4;              // second pass (no start gave a verdict): re-solves from the last iterate after max_iterations
  bool exact_hessian = true;           // Hessian by central differences of the exact Jacobian (else L-BFGS)
  double tolerance = 1e-8;             // Ipopt `tol`
  double acceptable_tolerance = 1e-6;  // Ipopt `acceptable_tol`
  int role_moves = 3;                  // rounds of re-solving the best optimum with its resonances' roles permuted
  int exchange_rounds = 20;            // max exchange rounds per start
  double backoff_db = 0.0;             // internal gain limits are the spec's minus this (dB)
  double exchange_tolerance_db = 0.001;  // a verified peak this far above the internal limit is added
  double stability_backoff = 1e-3;     // internal stability constraint: Re p <= -(margin + this), rad/s
  double max_seconds = 120.0;          // wall-time budget of the whole run (s)
  int robust_rounds = 6;               // robust goal: certificates (and re-solves) at most
  SampledGains sampled_gains = SampledGains::automatic;  // the controller gains on the sampled loop
  std::function<void(const Progress&)> progress;  // called every ~100 global evaluations (may be empty)
  // Asked after every progress report, between the search's steps and at every Ipopt
  // iteration: true ends the run as the end of max_seconds does (status budget_ended,
  // the best design so far, the message saying it was stopped). May be empty.
  std::function<bool()> stop;
  bool stop_requested() const { return stop && stop(); }

  // Every field but `progress` and `stop` with its config key, meaning, unit and rule (algebra/fields.h).
  template <class Archive>
  void visit(Archive& a) {
    a("seed", seed, "NLopt random seed: same config and seed -> same design", "", in(0, 4294967295.0));
    a("global_algorithm", global_algorithm, "NLopt algorithm of the global phase (derivative-free, bound-constrained)");
    a("global_evaluations", global_evaluations,
      "merit evaluations of the global phase (0: no global phase; the config's design is then the start)", "",
      in(0, 1e7));
    a("global_runs", global_runs, "independent NLopt runs (seeds seed + 7919 k) sharing the budget", "", in(1, 1000));
    a("polish_starts", polish_starts, "global-phase points polished by NLopt LD_SLSQP", "", in(0, 1e4));
    a("polish_evaluations", polish_evaluations, "SLSQP evaluations per polish (0: no polishing)", "", in(0, 1e5));
    a("starts", starts, "Ipopt solves, from the best polished points", "", in(1, 1000));
    a("start_separation", start_separation, "min inf-norm distance between two starts", "ln units", at_least(0));
    a("penalty_per_db", penalty_per_db, "merit = ln w_o + penalty_per_db * sum of violations (dB)", "1/dB", above(0));
    a("omega_o_max", omega_o_max, "upper end of the w_o box; 0: 100 x max(omega_min, w_i), 1e4 x for a geso", "rad/s",
      at_least(0).note("0 = automatic"));
    a("global_points_per_decade", global_points_per_decade,
      "density of the H-inf frequency set (merit, SLSQP, Ipopt's fixed set)", "", in(2, 1000));
    a("role_starts", role_starts,
      "structured starts (one role family per resonance, deterministic), each a local solve before the random search's starts", "",
      in(0, 1000).note("0 = none"));
    a("role_evaluations", role_evaluations, "merit evaluations of the structured starts", "", in(0, 1e7));
    a("role_rank", role_rank,
      "structured assignments (best ladder merit first) ranked by a short local solve", "", in(0, 1e5).note("0 = all"));
    a("role_rank_iterations", role_rank_iterations, "Ipopt iterations of that short solve", "",
      in(0, 1e4).note("0: rank by the ladder's merit"));
    a("goal_steps", goal_steps,
      "margin goals: warm-started solves tightening them from the (52) optimum of the best structured start to their limits", "",
      in(0, 100).note("0 = none"));
    a("max_iterations", max_iterations, "Ipopt iterations per solve", "", in(1, 1e5));
    a("persist_solves", persist_solves,
      "second pass (no start gave a verdict): re-solves from the last iterate after max_iterations", "", in(0, 1000));
    a("exact_hessian", exact_hessian, "Hessian by central differences of the exact Jacobian (false: L-BFGS)");
    a("tolerance", tolerance, "Ipopt `tol`", "", in_open(0, 1));
    a("acceptable_tolerance", acceptable_tolerance, "Ipopt `acceptable_tol`, at least tolerance", "", in_right_open(0, 1));
    a("role_moves", role_moves, "rounds of re-solving the best optimum with its resonances' roles permuted", "",
      in(0, 1000));
    a("exchange_rounds", exchange_rounds, "max exchange rounds per start", "", in(1, 1000));
    a("backoff_db", backoff_db, "internal gain limits are the spec's minus this", "dB",
      in_right_open(0, 0.01).note("below the re-check tolerance"));
    a("exchange_tolerance_db", exchange_tolerance_db, "a verified peak this far above the internal limit is added", "dB",
      in_left_open(0, 0.01));
    a("stability_backoff", stability_backoff, "internal stability constraint: Re p <= -(margin + this)", "rad/s",
      at_least(0));
    a("max_seconds", max_seconds, "wall-time budget of the whole run", "s", above(0));
    a("sampled_gains", sampled_gains,
      "tuning on the sampled loop: the controller gains fixed (the config's), tuned with the observer, or auto (tuned "
      "when no design meets the spec with the config's gains)");
    a("robust_rounds", robust_rounds,
      "robust goal (spec.robust_variation): certify-and-resolve rounds at most, each adding the critical member", "",
      in(1, 100));
  }

  // The declared rules (visit) and acceptable_tolerance >= tolerance; throws
  // InvalidArgument("tuning.<key>", rule with the value).
  void validate() const;
};

}  // namespace rgeso::tuning
