// The config's optional "anf" section (docs/anf.md): rgeso::estimation::CampaignOptions
// read and written through its visit() list. Units: rad/s, s, dB as in docs/anf.md.
#pragma once

#include <vector>

#include "estimation/monte_carlo.h"
#include "io/json_reader.h"
#include "observer/spec.h"

namespace rgeso::io {

// `anf` is the config's "anf" value (null = every default); frequencies and supervision
// bounds come from `disturbances` (frequency, min, max). Throws ConfigError naming the
// JSON pointer (e.g. /anf/runs) for unknown keys, wrong types, non-finite numbers and
// values that break a rule of the options' validate().
// Prefilter edges left at 0 are set from the ranges (docs/anf.md).
estimation::CampaignOptions parse_anf_options(const json& anf, const std::vector<Disturbance>& disturbances);

// The two steps of parse_anf_options: the section as written (prefilter edges 0 where it
// leaves them to the ranges), and the edges set at the options' sample time plus the
// options' validate(). A command that runs the ANF at another sample time (export: the
// controller's) resolves the written options again with that sample time.
estimation::CampaignOptions read_anf_section(const json& anf, const std::vector<Disturbance>& disturbances);
estimation::CampaignOptions resolve_anf_options(estimation::CampaignOptions written);

}  // namespace rgeso::io
