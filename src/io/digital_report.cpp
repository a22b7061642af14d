#include "io/digital_report.h"

#include <cstdio>

#include "io/format.h"
#include "io/report.h"
#include "io/result_fields.h"
#include "io/tuning_report.h"

namespace rgeso::io {

namespace {

std::string binding_text(const ConstraintValue& c) {
  return to_string(c.kind) + (c.index >= 0 ? " " + std::to_string(c.index + 1) : "");
}

// `tuning.sampled.binding`: an object or null (a declared section is always an object).
json binding_json(const digital::SampledResult& r) {
  if (!r.binding) return nullptr;
  return write_result(SampledBindingResult{r.binding->kind, r.binding->index, r.binding->value, r.binding->limit});
}

}  // namespace

SampledAttemptResult::SampledAttemptResult(const digital::SampledAttempt& a) : attempt(a), solve(a) {
  if (!a.controller_gains.empty()) controller_gains = a.controller_gains;
}

SampledSolveResult::SampledSolveResult(const digital::SampledResult& r) : result(r) {
  for (const digital::SampledAttempt& a : r.attempts) attempts.emplace_back(a);
  if (r.has_design) controller_gains = r.controller_gains;
}

RateTrialResult::RateTrialResult(const digital::RateTrial& t) : trial(t) {
  if (t.omega_o > 0.0) omega_o = t.omega_o;
  if (!t.binding.empty()) binding = t.binding;
}

RateSearchSummaryResult rate_search_summary_result(const digital::RateSearch& s) {
  RateSearchSummaryResult r;
  if (s.found) r.minimum_sampling_frequency_hz = s.minimum_sampling_frequency_hz;
  return r;
}

json sampled_tuning_json(const digital::SampledResult& r) {
  json j = write_result(SampledSolveResult(r));
  j["binding"] = binding_json(r);
  return j;
}

json rate_search_json(const digital::RateSearch& s) {
  json a = json::array();
  for (const digital::RateTrial& t : s.trials) a.push_back(write_result(RateTrialResult(t)));
  return a;
}

json sampled_tuning_keys(const tuning::Result& c, const tuning::TuningOptions& opt, const digital::SampledResult& r,
                         const digital::RateSearch* search) {
  json t = tuning_json(c, opt);
  t.update(write_result(SampledTuningResult{"sampled", SampledSolveResult(r)}));
  t["sampled"]["binding"] = binding_json(r);
  if (search) t["sampling_frequency_search"] = rate_search_json(*search);
  return t;
}

std::string sampled_tuning_summary(const digital::SampledResult& r, const digital::RateSearch* search) {
  std::string s;
  if (search) {
    s += search->found ? "lowest sampling frequency: " + format_value(search->minimum_sampling_frequency_hz) + " Hz (" +
                             std::to_string(search->trials.size()) + " rates tuned)\n"
                       : "no sampling frequency up to " + format_value(search->trials.back().sampling_frequency_hz) +
                             " Hz gives a design meeting the spec (" + std::to_string(search->trials.size()) +
                             " rates tuned)\n";
  }
  return s + "sampled tuning " + tuning::to_string(r.status) + ": " + r.message + "\n";
}

std::string sampled_tuning_markdown(const digital::SampledResult& r, const digital::RateSearch* search) {
  std::string md = "## Tuning on the sampled-data loop\n\nStatus: **" + tuning::to_string(r.status) + "**: " +
                   r.message + ".\n\n";
  if (r.binding) md += "Binding requirement: " + binding_text(*r.binding) + ".\n\n";
  md += "| attempt | origin | start w_o (rad/s) | Ipopt | rounds | verified |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < r.attempts.size(); ++k) {
    const digital::SampledAttempt& a = r.attempts[k];
    md += "| " + std::to_string(k) + " | " + a.origin + " | " + format_value(a.start_omega_o) + " | " +
          (a.error.empty() ? a.ipopt_status : "error: " + a.error) + " | " + std::to_string(a.exchange_rounds) +
          " | " + (a.verified ? "yes" : "no") + " |\n";
  }
  if (search) {
    md += "\n### Sampling frequency search\n\n| f_s (Hz) | status | passed | w_o (rad/s) | binding |\n|---|---|---|---|---|\n";
    for (const digital::RateTrial& t : search->trials)
      md += "| " + format_value(t.sampling_frequency_hz) + " | " + tuning::to_string(t.status) + " | " +
            (t.passed ? "yes" : "no") + " | " + (t.omega_o > 0 ? format_value(t.omega_o) : "-") + " | " +
            (t.binding.empty() ? "-" : t.binding) + " |\n";
  }
  return md;
}

}  // namespace rgeso::io
