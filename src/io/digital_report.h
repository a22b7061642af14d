// The report keys of tuning on the sampled-data loop (docs/digital.md, docs/report.md):
// `tuning.domain`, `tuning.sampled` (the sampled solve: status, attempts, the binding
// requirement) and, with `tune --fs auto`, `tuning.sampling_frequency_search`.
#pragma once

#include <string>

#include "digital/sampled_tune.h"
#include "io/json_reader.h"

namespace rgeso::io {

// `tuning.sampled`: status, message, sampling_frequency_hz, iterations, seconds, the
// attempts and (not met) `binding` {constraint, index, value, limit}.
json sampled_tuning_json(const digital::SampledResult& r);
// `tuning.sampling_frequency_search`: one {sampling_frequency_hz, status, passed,
// omega_o, binding} per rate tried, in the order tried.
json rate_search_json(const digital::RateSearch& s);

// "sampled tuning <status>: <message>\n" (and the search's line with --fs auto).
std::string sampled_tuning_summary(const digital::SampledResult& r, const digital::RateSearch* search);
// The report.md section: the sampled solve and, with the search, the table of rates.
std::string sampled_tuning_markdown(const digital::SampledResult& r, const digital::RateSearch* search);

}  // namespace rgeso::io
