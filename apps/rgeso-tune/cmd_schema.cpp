// `rgeso-tune schema`: prints the JSON Schema (draft 2020-12) of the configs, generated
// from the same declarations as the readers (docs/config.md): oneOf an RGESO config and a
// dob config (plant.state_space, docs/dob.md), for editors to validate configs as users
// type.
#include <iostream>

#include "app.h"
#include "commands.h"
#include "io/command_setup.h"

namespace rgeso::app {

Command schema_command() {
  Command c{"schema", "print the JSON Schema of the config",
            [](CLI::App&, const CommonOptions&) -> Body {
              return [] {
                std::cout << io::every_config_schema().dump(2) << "\n";
                return static_cast<int>(kOk);
              };
            }};
  c.takes_config = false;
  return c;
}

}  // namespace rgeso::app
