// `rgeso-tune schema`: prints the JSON Schema (draft 2020-12) of the config, generated
// from the same declarations as the reader (docs/config.md), for editors to validate
// configs as users type.
#include <iostream>

#include "app.h"
#include "commands.h"

namespace rgeso::app {

void register_schema(CLI::App& app, int& rc) {
  auto* sub = app.add_subcommand("schema", "print the JSON Schema of the config");
  sub->callback([&rc] {
    rc = guarded([] {
      std::cout << io::config_schema().dump(2) << "\n";
      return static_cast<int>(kOk);
    });
  });
}

}  // namespace rgeso::app
