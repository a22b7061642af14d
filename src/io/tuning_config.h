// The `tuning` config section: the tuner's Options, read and written through their
// visit() list (docs/tuning.md lists the keys).
#pragma once

#include <string>

#include "io/json_reader.h"
#include "tuning/options.h"
#include "tuning/tune.h"

namespace rgeso::io {

// Parses the optional `tuning` section (null -> defaults) found at `pointer`. Unknown
// keys, wrong types and values breaking Options::validate() are ConfigError naming the
// pointer, e.g. /tuning/starts.
tuning::TuningOptions parse_tuning_options(const json& section, const std::string& pointer = "/tuning");

}  // namespace rgeso::io
