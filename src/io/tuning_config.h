// The `tuning` config section: the tuner's Options (docs/tuning.md lists the keys).
#pragma once

#include <string>

#include "io/json_reader.h"
#include "tuning/options.h"

namespace rgeso::io {

// Parses the optional `tuning` section (null -> defaults). Every key is an Options field
// (docs/tuning.md lists them); unknown keys, wrong types and values breaking
// Options::validate() are ConfigError naming the pointer, e.g. /tuning/starts.
tuning::Options parse_tuning_options(const json& section, const std::string& pointer = "/tuning");

}  // namespace rgeso::io
