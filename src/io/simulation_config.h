// The config's optional "simulation" section (docs/implementation.md, "The adaptive loop
// in simulation"): simulation::SimulationOptions read and written through its visit()
// list. The whole setup of `rgeso-tune simulate` is io/command_setup.h.
#pragma once

#include "io/json_reader.h"
#include "simulation/options.h"

namespace rgeso::io {

// `simulation` is the config's "simulation" value (null = every default but duration_s,
// which is required). Throws ConfigError naming the JSON pointer (e.g.
// /simulation/noise_std) for unknown keys, wrong types and values that break a rule.
simulation::SimulationOptions parse_simulation_options(const json& simulation);

json simulation_options_json(const simulation::SimulationOptions& o);

}  // namespace rgeso::io
