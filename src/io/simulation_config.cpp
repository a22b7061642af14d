#include "io/simulation_config.h"

#include "io/fields_json.h"

namespace rgeso::io {

simulation::SimulationOptions parse_simulation_options(const json& j) {
  return read_section<simulation::SimulationOptions>(j, "/simulation");
}

json simulation_options_json(const simulation::SimulationOptions& o) { return write_fields(o); }

}  // namespace rgeso::io
