// The report keys of tuning on the sampled-data loop (docs/digital.md, docs/report.md):
// `tuning.domain`, `tuning.sampled` (the sampled solve: status, attempts, the binding
// requirement) and, with `tune --fs auto`, `tuning.sampling_frequency_search`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "digital/sampled_tune.h"
#include "io/json_reader.h"
#include "io/tuning_report.h"

namespace rgeso::io {

// The keys below are declared once (io/result_fields.h); docs/digital.md's key tables
// are generated from the same visit().

// One attempt of `tuning.sampled.attempts`: digital::SampledAttempt's keys with the
// local solve's computed ones (io/tuning_report.h) and the gains it tuned.
struct SampledAttemptResult {
  digital::SampledAttempt attempt;
  LocalSolveKeys solve;
  std::optional<std::vector<double>> controller_gains;
  SampledAttemptResult() = default;
  explicit SampledAttemptResult(const digital::SampledAttempt& a);

  template <class A>
  void visit(A& a) {
    a.flatten(attempt);
    a.flatten(solve);
    a.when("controller_gains", controller_gains, "k_1..k_n, when the attempt tuned them");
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

// `tuning.sampled`: digital::SampledResult's keys with the attempts and the design's
// gains (the binding is written beside it).
struct SampledSolveResult {
  digital::SampledResult result;
  std::vector<SampledAttemptResult> attempts;
  std::optional<std::vector<double>> controller_gains;
  SampledSolveResult() = default;
  explicit SampledSolveResult(const digital::SampledResult& r);

  template <class A>
  void visit(A& a) {
    a.flatten(result);
    a.list("attempts", attempts, "every attempt, in the order run");
    a("controller_gains", controller_gains, "k_1..k_n of the design (null: no design)");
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

// One rate of `tuning.sampling_frequency_search` (tune --fs auto): digital::RateTrial's
// keys with its w_o and binding requirement (null without them).
struct RateTrialResult {
  digital::RateTrial trial;
  std::optional<double> omega_o;
  std::optional<std::string> binding;
  RateTrialResult() = default;
  explicit RateTrialResult(const digital::RateTrial& t);

  template <class A>
  void visit(A& a) {
    a.flatten(trial);
    a("omega_o", omega_o, "w_o of its design (null: none)", "rad/s");
    a("binding", binding, "not passed: the requirement missed most (null: none)");
  }
};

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
