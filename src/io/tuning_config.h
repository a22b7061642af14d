// The `tuning` config section: the tuner's Options, read and written through their
// visit() list (docs/tuning.md lists the keys).
#pragma once

#include <string>

#include "io/json_reader.h"
#include "robust/robust_check.h"
#include "tuning/options.h"
#include "tuning/tune.h"

namespace rgeso::io {

// Parses the optional `tuning` section (null -> defaults) found at `pointer`. Unknown
// keys, wrong types and values breaking Options::validate() are ConfigError naming the
// pointer, e.g. /tuning/starts.
tuning::TuningOptions parse_tuning_options(const json& section, const std::string& pointer = "/tuning");

// Every field of `o` (the section as parse_tuning_options reads it back).
json tuning_options_json(const tuning::TuningOptions& o);

// The box of the spec's robust goal: the disturbances' ranges ("ranges") or +-F about
// their frequencies (spec.robust_variation = F).
std::vector<Disturbance> robust_goal_box(const Spec& spec, const std::vector<Disturbance>& disturbances);

// The robust goal's certificate for tuning::tune: robust::check_family over `box` with
// `options` (without the certified-variation bisection); the critical member is the
// check's worst-case member.
tuning::Certifier robust_goal_certifier(const std::vector<Disturbance>& box, const robust::RobustOptions& options);

}  // namespace rgeso::io
