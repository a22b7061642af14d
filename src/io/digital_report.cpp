#include "io/digital_report.h"

#include <cstdio>

#include "io/format.h"
#include "io/report.h"

namespace rgeso::io {

namespace {

json attempt_json(const digital::SampledAttempt& a) {
  json j{{"origin", a.origin},
         {"start_omega_o", a.start_omega_o},
         {"ipopt_status", a.ipopt_status},
         {"converged", a.converged},
         {"iterations", a.iterations},
         {"exchange_rounds", a.exchange_rounds},
         {"rows", a.rows},
         {"verified", a.verified},
         {"violation", a.violation}};
  j["omega_o"] = a.has_design ? json(a.design.omega_o) : json(nullptr);
  if (!a.controller_gains.empty()) j["controller_gains"] = a.controller_gains;
  if (!a.error.empty()) j["error"] = a.error;
  return j;
}

std::string binding_text(const ConstraintValue& c) {
  return to_string(c.kind) + (c.index >= 0 ? " " + std::to_string(c.index + 1) : "");
}

}  // namespace

json sampled_tuning_json(const digital::SampledResult& r) {
  json j{{"status", tuning::to_string(r.status)},
         {"message", r.message},
         {"sampling_frequency_hz", r.sampling_frequency_hz},
         {"iterations", r.iterations},
         {"seconds", r.seconds},
         {"best_attempt", r.best_attempt},
         {"attempts", json::array()}};
  j["controller_gains"] = r.has_design ? json(r.controller_gains) : json(nullptr);
  j["controller_gains_tuned"] = r.gains_tuned;
  for (const digital::SampledAttempt& a : r.attempts) j["attempts"].push_back(attempt_json(a));
  if (r.binding)
    j["binding"] = {{"constraint", to_string(r.binding->kind)},
                    {"index", r.binding->index},
                    {"value", number_or_null(r.binding->value)},
                    {"limit", r.binding->limit}};
  else
    j["binding"] = nullptr;
  return j;
}

json rate_search_json(const digital::RateSearch& s) {
  json a = json::array();
  for (const digital::RateTrial& t : s.trials) {
    json j{{"sampling_frequency_hz", t.sampling_frequency_hz},
           {"status", tuning::to_string(t.status)},
           {"passed", t.passed}};
    j["omega_o"] = t.omega_o > 0.0 ? json(t.omega_o) : json(nullptr);
    j["binding"] = t.binding.empty() ? json(nullptr) : json(t.binding);
    a.push_back(j);
  }
  return a;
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
