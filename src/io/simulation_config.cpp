#include "io/simulation_config.h"

#include "io/fields_json.h"

namespace rgeso::io {

simulation::SimulationOptions parse_simulation_options(const json& j) {
  simulation::SimulationOptions o;
  read_fields(j, "/simulation", o);
  return o;
}

json simulation_options_json(const simulation::SimulationOptions& o) { return write_fields(o); }

}  // namespace rgeso::io
