// The config's optional "implementation" section (docs/implementation.md):
// implementation::ImplementationOptions read and written through its visit() list, and
// the --fs flag ("auto" or a number in Hz).
#pragma once

#include <optional>
#include <string>

#include "implementation/options.h"
#include "io/json_reader.h"

namespace rgeso::io {

// `implementation` is the config's "implementation" value (null = every default). Throws
// ConfigError naming the JSON pointer (e.g. /implementation/delay_samples) for unknown
// keys, wrong types and values that break a rule.
implementation::ImplementationOptions parse_implementation_options(const json& implementation);

json implementation_options_json(const implementation::ImplementationOptions& o);

// --fs: "auto" -> nullopt (search), else a finite number > 0; throws
// InvalidArgument("implementation.sampling_frequency_hz", rule).
std::optional<double> parse_sampling_frequency(const std::string& text);

}  // namespace rgeso::io
