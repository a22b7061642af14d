#include "io/simulation_config.h"

#include "io/fields_json.h"

namespace rgeso::io {

simulation::SimulationOptions parse_simulation_options(const json& simulation) {
  return read_section<simulation::SimulationOptions>(simulation, "/simulation");
}

json simulation_options_json(const simulation::SimulationOptions& o) { return write_fields(o); }

}  // namespace rgeso::io
