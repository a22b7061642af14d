// `rgeso-tune margins CONFIG`: the analysis of the config's design (docs/margins.md):
// closed-loop poles, margins, peaks and, with a spec, the constraints of (52). Exit 0
// when the loop is stable and meets every constraint; 1 otherwise.
#include "app.h"
#include "commands.h"
#include "io/commands.h"

namespace rgeso::app {

namespace {

int run_margins(const CommonOptions& o) {
  return emit_output(o, io::margins_output(load_config(o.config_path), o.config_path));
}

}  // namespace

Command margins_command() { return simple_command("margins", "analyse the design given in the config", &run_margins); }

}  // namespace rgeso::app
