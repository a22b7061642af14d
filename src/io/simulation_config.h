// The config's optional "simulation" section (docs/implementation.md, "The adaptive loop
// in simulation"): simulation::SimulationOptions read and written through its visit()
// list, and the whole setup of `rgeso-tune simulate` checked against the rest of the
// config (design, implementation, disturbances, anf).
#pragma once

#include <optional>

#include "estimation/anf.h"
#include "io/bsf_config.h"
#include "implementation/controller.h"
#include "io/config.h"
#include "io/json_reader.h"
#include "simulation/options.h"

namespace rgeso::io {

// `simulation` is the config's "simulation" value (null = every default but duration_s,
// which is required). Throws ConfigError naming the JSON pointer (e.g.
// /simulation/noise_std) for unknown keys, wrong types and values that break a rule.
simulation::SimulationOptions parse_simulation_options(const json& simulation);

json simulation_options_json(const simulation::SimulationOptions& o);

// What `simulate` runs: the design's loop, its discrete controller at the implementation
// section's f_s (required, a number: no search), method and delay, the options and the
// estimator's parameters (the anf section's, with the disturbances' ranges).
struct SimulationSetup {
  ClosedLoop loop;
  implementation::ImplementationOptions implementation;
  implementation::DiscreteController controller;
  simulation::SimulationOptions options;
  estimation::AnfOptions anf;
};

// Throws ConfigError (exit 2) at the offending pointer: no simulation section, no design,
// no sampling frequency, and every rule of simulation::check (the duration cap at
// /simulation/duration_s, a schedule frequency outside its range, ...).
SimulationSetup simulation_setup(const Config& cfg);

// simulation.controller: bsf (Landau's indirect adaptive BSF loop): the bsf section's design
// (plant and f_s), the options, the ANF's parameters (sample time = the BSF's T). Throws
// ConfigError: no bsf section, the schedules' rules, the duration cap at the BSF's T.
struct BsfSimulationSetup {
  BsfSetup bsf;
  simulation::SimulationOptions options;
  estimation::AnfOptions anf;
};
BsfSimulationSetup bsf_simulation_setup(const Config& cfg);

// What simulate needs of a config: the setup of the controller its simulation section names.
void check_simulation(const Config& cfg);

}  // namespace rgeso::io
