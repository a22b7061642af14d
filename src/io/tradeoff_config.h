// The config's optional "tradeoff" section (docs/tuning.md, "Trade-off curves") and the
// --values flag of `rgeso-tune tradeoff`: which spec goal sweeps and over which limits.
#pragma once

#include <string>
#include <vector>

#include "io/json_reader.h"
#include "workflow/tradeoff_options.h"

namespace rgeso::io {

// `section` is the config's "tradeoff" value (null = absent: goal and values empty).
// Throws ConfigError naming the JSON pointer (/tradeoff/values/2) for unknown keys,
// wrong types, non-finite numbers, an empty or over-long list.
workflow::TradeoffOptions parse_tradeoff_options(const json& section);

// "A:B:STEPS" (finite A and B, integer STEPS in [1, 1000]) -> A, ..., B in STEPS equal
// steps (STEPS = 1: A alone). Throws InvalidArgument("tradeoff.values", rule).
std::vector<double> parse_tradeoff_values(const std::string& text);

}  // namespace rgeso::io
