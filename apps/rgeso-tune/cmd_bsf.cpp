// `rgeso-tune bsf CONFIG`: Landau's band-stop-filter RST design with its Youla-Kucera
// form (docs/bsf.md) on the config's plant (ZOH at bsf.sampling_frequency_hz, or
// plant.discrete) and disturbances. Exit status: 0 when the closed loop is stable and
// the direct and YK designs agree; 1 when not; 2 bad input; 3 numerical failure.
#include "app.h"
#include "commands.h"
#include "io/command_setup.h"
#include "io/commands.h"

namespace rgeso::app {

namespace {

int run_bsf(const CommonOptions& o) {
  return emit_output(o, io::bsf_output(io::parse_bsf_config(read_config_text(o.config_path)), o.config_path));
}

}  // namespace

Command bsf_command() {
  return simple_command("bsf", "Landau's band-stop-filter RST design with the Youla-Kucera parametrisation", &run_bsf);
}

}  // namespace rgeso::app
