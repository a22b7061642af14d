// What a command builds from a whole parsed Config, beyond the sections parse_config
// holds: the bsf command's config of either form, the setup of `simulate`, the table's
// point configs and point problems, and the schema of every config form. The section
// parsers (io/*_config.h) do not see the Config; these functions do.
#pragma once

#include <string>
#include <vector>

#include "estimation/anf.h"
#include "implementation/controller.h"
#include "io/config.h"
#include "io/table_config.h"
#include "simulation/options.h"
#include "table/point.h"

namespace rgeso::io {

// The text of `rgeso-tune bsf` (io/bsf_config.h): a full config (it has "b0") with a bsf
// section, validated by parse_config, or a bsf-only config. ConfigError at the pointer.
BsfSetup parse_bsf_config(const std::string& text);

// What `rgeso-tune schema` prints: oneOf the config schema (config_schema()) and the dob
// config schema, each with its title (a document matches at most one: a dob config has
// no b0, an RGESO config requires it).
json every_config_schema();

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

// The parsed config of point x. A config error is
// rethrown at the same pointer with the label first, e.g. "/disturbances/0/min: table
// point 3 (/disturbances/0/frequency = 250): must satisfy min <= frequency <= max".
struct PointConfig {
  Config config;
};
PointConfig parse_point_config(const TablePlan& plan, const std::vector<double>& x, const std::string& label);

// Every point config of the grid parsed up front (and, with validate_between, every
// cell midpoint's), before any work: the first invalid one throws as above.
std::vector<PointConfig> check_points(const TablePlan& plan);

// What the library evaluates for a point: the table's mode, the config's structure,
// spec and design (margins: analysed; tune: an extra start, the only warm start), the
// tuning options and the robust family (the disturbances' min/max or robust.variation).
table::PointProblem point_problem(const TablePlan& plan, const PointConfig& pc);

}  // namespace rgeso::io
