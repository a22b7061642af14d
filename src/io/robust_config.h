// The config's optional "robust" section (docs/robust.md): workflow::RobustRunOptions
// read and written through its visit() list, and the --sweep flag.
// Units: rad/s, seconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/fields.h"
#include "io/json_reader.h"
#include "workflow/robust_run.h"

namespace rgeso::io {

// `robust` is the config's "robust" value (null = every default). Throws ConfigError
// naming the JSON pointer (e.g. /robust/variation) for unknown keys, wrong types,
// non-finite numbers and values that break a rule.
workflow::RobustRunOptions parse_robust_options(const json& robust);

// "F1:F2:STEP" (0 <= F1 <= F2 < 1, STEP > 0) -> F1, F1 + STEP, ..., <= F2 (at most 1000
// values). Throws InvalidArgument("robust.sweep", rule).
std::vector<double> parse_sweep(const std::string& text);

}  // namespace rgeso::io
