// Tuning of the RGESO parameters: problem (52) of Piao et al. 2024 (Sec. 5.1) solved by
// an NLopt global phase that chooses starting points, Ipopt local solves with an
// exchange method for the semi-infinite H-inf constraint, and an independent re-check
// of every constraint (evaluate_constraints on a fresh analysis) of each solution.
//
// Conventions: rad/s, dB; see options.h and problem.h. docs/tuning.md describes the method.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "tuning/options.h"

namespace rgeso::tuning {

// What every local solve reports, on the continuous loop (Attempt) and on the sampled
// one (digital::SampledAttempt). visit() lists its report keys (io/result_fields.h);
// the design's w_o and the error are written by io from has_design, design and error.
struct LocalSolve {
  double start_omega_o = 0.0;   // w_o of the starting point (rad/s)
  std::string ipopt_status;     // Ipopt's status of the last round ("" when Ipopt did not run)
  bool converged = false;       // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;           // Ipopt iterations over all rounds
  int exchange_rounds = 0;      // local solves made (1 = no point had to be added)
  bool has_design = false;      // Ipopt returned an iterate
  ObserverDesign design;        // that iterate
  std::string error;            // exception text when the attempt threw

  template <class A>
  void visit(A& a) {
    a("start_omega_o", start_omega_o, "w_o of the starting point", "rad/s");
    a("converged", converged, "Solve_Succeeded or Solved_To_Acceptable_Level");
    a("iterations", iterations, "Ipopt iterations over all rounds");
    a("exchange_rounds", exchange_rounds, "local solves made (finite problems solved)");
  }
};

// One Ipopt-started local solve (all its exchange rounds).
struct Attempt : LocalSolve {
  std::string origin;           // "global" (global-phase candidate k), "config" (the config's design)
                                // "structured" (a role-family start, seed-independent),
                                // "continuation" (the goal limits tightened in steps) or
                                // "role" (a verified optimum with its resonances permuted)
  int candidate = -1;           // global: candidate index; role: index of the permuted attempt; config: -1
  double start_merit = 0.0;
  int ipopt_code = 0;           // Ipopt ApplicationReturnStatus of the last round
  int evaluations = 0;          // closed-loop evaluations over all rounds (incl. peak searches)
  int hinf_points = 0;          // size of the final H-inf frequency set
  bool verified = false;        // re-check: every constraint of (52) holds (within 0.01 dB)
  double violation = 0.0;       // re-check: sum of violations (dB; rad/s for stability)

  // Its report keys beside LocalSolve's (the Ipopt status and code, null when Ipopt did
  // not run, are io's).
  template <class A>
  void visit(A& a) {
    a("origin", origin, "where the start came from: config, structured, continuation, global, role, robust, ... (docs/tuning.md, \"Report keys\")");
    a("candidate", candidate, "global: the candidate's index; role: the permuted attempt's; else -1");
    a("start_merit", start_merit, "the global phase's merit of the start");
    LocalSolve::visit(a);
    a("evaluations", evaluations, "closed-loop evaluations over all rounds (peak searches included)");
    a("hinf_points", hinf_points, "size of the final H-inf frequency set");
    a("verified", verified, "the re-check on the real margins: every constraint of (52) holds");
    a("violation", violation, "the re-check's sum of violations (dB; rad/s for stability)");
  }
};

// The robust goal's certificate of one design (spec.robust_variation), computed by the
// caller (the value-set check is the robust area's; tuning does not depend on it).
struct Certificate {
  bool certified = false;        // verdict robustly_stable
  std::string verdict;           // robustly_stable | inconclusive | not_robust
  double critical_frequency = 0.0;  // rad/s
  // The critical member of the box where the certificate fails (its resonance
  // frequencies, rad/s) and its spectral abscissa; empty when none is known.
  std::vector<double> member;
  double member_abscissa = 0.0;
};
using Certifier = std::function<Certificate(const ClosedLoop&)>;

struct Result {
  Status status = Status::failed;
  std::string message;          // one line: what was found
  bool has_design = false;      // optimal or infeasible (least-violating) design available
  ObserverDesign design;
  std::optional<LoopAnalysis> analysis;          // fresh analysis of `design` (the re-check)
  std::vector<ConstraintValue> constraints;      // re-checked constraints of `design`
  std::vector<Attempt> attempts;
  int best_attempt = -1;
  // Effort.
  int global_evaluations = 0;
  int global_code = 0;          // nlopt::result of the global phase
  std::string global_status;
  double global_seconds = 0.0;
  int iterations = 0;           // Ipopt iterations, all attempts
  int evaluations = 0;          // closed-loop evaluations, global + local
  double seconds = 0.0;
  int starts_tried = 0;
  double omega_o_max = 0.0;     // upper end of the w_o box used (rad/s)
  // Robust goal (spec.robust_variation): certify-and-resolve rounds.
  int robust_rounds = 0;        // certificates computed (1 = the first design was certified)
  int robust_members = 0;       // critical members added as constraints
  std::optional<Certificate> certificate;  // of `design`
  bool budget_ended = false;    // tuning.max_seconds ended before the search did (status budget_ended)

  // Its report keys (io adds the solvers, the options', the global phase's, the
  // attempts' and the robust goal's).
  template <class A>
  void visit(A& a) {
    a("status", status, "optimal, feasible, infeasible, budget_ended or failed (docs/tuning.md, \"Statuses and exit codes\")");
    a("message", message, "one line: what the tuner found");
    a("iterations", iterations, "Ipopt iterations, all attempts");
    a("evaluations", evaluations, "closed-loop evaluations, global and local");
    a("seconds", seconds, "wall time of the tune", "s");
    a("starts_tried", starts_tried, "Ipopt starts");
    a("best_attempt", best_attempt, "index of the reported attempt in attempts (-1: none)");
    a("omega_o_max", omega_o_max, "upper end of the w_o box searched", "rad/s");
  }
};

// Solves (52) for `structure` (which must be an rgeso or geso loop; a geso loop has
// only w_o as variable). Resonances sit at design_frequencies(disturbances, spec).
// `start` (optional) is tried as an extra starting point. Throws InvalidArgument for a
// bad spec or options; solver failures are reported in the Result, not thrown.
// With spec.robust_variation, `certify` certifies a design over the goal's box (required then).
Result tune(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
            const std::optional<ObserverDesign>& start, const TuningOptions& options = {}, const Certifier& certify = {});

// A local maximum of 20 log10|G_d^y(jw)|.
struct GainPeak {
  double frequency = 0.0;    // rad/s
  double db = 0.0;
  double halfwidth = 0.0;    // ln-frequency half-width of the bracket it was refined in
};

// Every local maximum of 20 log10|G_d^y(jw)| over w > 0 above `threshold_db`, each
// refined by Brent's method on an adaptive grid that resolves the loop's features.
// The exchange method adds these to the H-inf constraint as tracked peaks.
std::vector<GainPeak> gdy_peaks_above(const ClosedLoop& loop, double threshold_db);
// The same for the response of a point-constraint kind (Problem::response_db: G_d^y, S or S - 1/2).
std::vector<GainPeak> response_peaks_above(const ClosedLoop& loop, ConstraintKind kind, double threshold_db);

}  // namespace rgeso::tuning
