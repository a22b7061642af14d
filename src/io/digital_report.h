// The report keys of tuning on the sampled-data loop (docs/digital.md, docs/report.md):
// `tuning.domain`, `tuning.sampled` (the sampled solve: status, attempts, the binding
// requirement) and, with `tune --fs auto`, `tuning.sampling_frequency_search`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "digital/sampled_tune.h"
#include "io/json_reader.h"

namespace rgeso::io {

// The keys below are declared once (io/result_fields.h); docs/digital.md's key tables
// are generated from the same visit().

// One attempt of `tuning.sampled.attempts`.
struct SampledAttemptResult {
  std::string origin;
  double start_omega_o = 0.0;
  std::string ipopt_status;
  bool converged = false;
  int iterations = 0, exchange_rounds = 0, rows = 0;
  bool verified = false;
  double violation = 0.0;
  std::optional<double> omega_o;
  std::optional<std::vector<double>> controller_gains;
  std::optional<std::string> error;

  template <class A>
  void visit(A& a) {
    a("origin", origin, "continuous, attempt, scaled or previous (docs/digital.md)");
    a("start_omega_o", start_omega_o, "w_o of the start", "rad/s");
    a("ipopt_status", ipopt_status, "the solver's status");
    a("converged", converged, "the solve converged");
    a("iterations", iterations, "solver iterations");
    a("exchange_rounds", exchange_rounds, "finite problems solved");
    a("rows", rows, "rows of the last finite problem");
    a("verified", verified, "the sampled re-check holds every constraint and stability");
    a("violation", violation, "the re-check's sum of relative violations (0 when verified)");
    a("omega_o", omega_o, "w_o of the attempt's design (null: no design)", "rad/s");
    a.when("controller_gains", controller_gains, "k_1..k_n, when the attempt tuned them");
    a.when("error", error, "the exception text when the attempt threw");
  }
};

// `tuning.sampled.binding` (null when the design meets the spec): the requirement
// missed most.
struct SampledBindingResult {
  ConstraintKind constraint = ConstraintKind::attenuation;
  int index = -1;
  double value = 0.0, limit = 0.0;

  template <class A>
  void visit(A& a) {
    a("constraint", constraint, "its kind, as constraints[].name");
    a("index", index, "the disturbance, 0-based (-1: not per disturbance)");
    a("value", value, "its value on the sampled loop (null when infinite)");
    a("limit", limit, "its limit");
  }
};

// `tuning.sampled`: the solve on the sampled-data loop (binding written beside it).
struct SampledSolveResult {
  tuning::Status status = tuning::Status::failed;
  std::string message;
  double sampling_frequency_hz = 0.0;
  int iterations = 0;
  double seconds = 0.0;
  int best_attempt = -1;
  std::vector<SampledAttemptResult> attempts;
  std::optional<std::vector<double>> controller_gains;
  bool controller_gains_tuned = false;

  template <class A>
  void visit(A& a) {
    a("status", status, "optimal, feasible, infeasible, budget_ended or failed");
    a("message", message, "one line: what the sampled solve found");
    a("sampling_frequency_hz", sampling_frequency_hz, "the rate tuned at", "Hz");
    a("iterations", iterations, "row evaluations of the solves, all attempts");
    a("seconds", seconds, "wall time of the sampled solve", "s");
    a("best_attempt", best_attempt, "index of the reported attempt (-1: none)");
    a.list("attempts", attempts, "every attempt, in the order run");
    a("controller_gains", controller_gains, "k_1..k_n of the design (null: no design)");
    a("controller_gains_tuned", controller_gains_tuned, "the gains were tuned with it (tuning.sampled_gains)");
  }
};

// The keys a run on the sampled loop adds to `tuning`.
struct SampledTuningResult {
  std::string domain = "sampled";
  SampledSolveResult sampled;

  template <class A>
  void visit(A& a) {
    a("domain", domain, "sampled: tuned on the sampled-data loop");
    a.section("sampled", sampled, "the solve on the sampled-data loop (docs/digital.md)");
  }
};
SampledTuningResult sampled_tuning_result(const digital::SampledResult& r);

// One rate of `tuning.sampling_frequency_search` (tune --fs auto).
struct RateTrialResult {
  double sampling_frequency_hz = 0.0;
  tuning::Status status = tuning::Status::failed;
  bool passed = false;
  std::optional<double> omega_o;
  std::optional<std::string> binding;

  template <class A>
  void visit(A& a) {
    a("sampling_frequency_hz", sampling_frequency_hz, "the rate tried", "Hz");
    a("status", status, "the sampled solve's status there");
    a("passed", passed, "a verified design exists at this rate");
    a("omega_o", omega_o, "w_o of its design (null: none)", "rad/s");
    a("binding", binding, "not passed: the requirement missed most (null: none)");
  }
};
std::vector<RateTrialResult> rate_trial_results(const digital::RateSearch& s);

// What tune --fs auto adds to `implementation`.
struct RateSearchSummaryResult {
  std::optional<double> minimum_sampling_frequency_hz;

  template <class A>
  void visit(A& a) {
    a("minimum_sampling_frequency_hz", minimum_sampling_frequency_hz, "the lowest passing rate (null: none passed)", "Hz");
  }
};
RateSearchSummaryResult rate_search_summary_result(const digital::RateSearch& s);

// `tuning.sampled`: status, message, sampling_frequency_hz, iterations, seconds, the
// attempts and (not met) `binding` {constraint, index, value, limit}, else null.
json sampled_tuning_json(const digital::SampledResult& r);
// `tuning.sampling_frequency_search`: one {sampling_frequency_hz, status, passed,
// omega_o, binding} per rate tried, in the order tried.
json rate_search_json(const digital::RateSearch& s);
// Report key `tuning` of a run on the sampled loop: the continuous tune's keys
// (tuning_json) with `domain`, `sampled` and, with a search, `sampling_frequency_search`.
json sampled_tuning_keys(const tuning::Result& c, const tuning::TuningOptions& opt, const digital::SampledResult& r,
                         const digital::RateSearch* search);

// "sampled tuning <status>: <message>\n" (and the search's line with --fs auto).
std::string sampled_tuning_summary(const digital::SampledResult& r, const digital::RateSearch* search);
// The report.md section: the sampled solve and, with the search, the table of rates.
std::string sampled_tuning_markdown(const digital::SampledResult& r, const digital::RateSearch* search);

}  // namespace rgeso::io
