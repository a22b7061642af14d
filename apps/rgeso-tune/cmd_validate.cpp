// `rgeso-tune validate CONFIG`: parse the config and every optional section (robust,
// anf, tuning) with the parser of the command that reads it; write nothing. Exit 0 for
// a valid config, 2 otherwise.
#include "app.h"
#include "commands.h"
#include "io/anf_config.h"
#include "io/robust_config.h"
#include "io/tradeoff_config.h"
#include "io/tuning_config.h"

namespace rgeso::app {

namespace {

int run_validate(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  // The sections owned by other commands are checked by their own parsers.
  if (!cfg.robust.is_null()) (void)io::parse_robust_settings(cfg.robust);
  if (!cfg.anf.is_null()) (void)io::parse_anf_options(cfg.anf, cfg.disturbances);
  if (!cfg.tuning.is_null()) (void)io::parse_tuning_options(cfg.tuning);
  if (!cfg.tradeoff.is_null()) (void)io::parse_tradeoff_settings(cfg.tradeoff);
  say(o, "config OK: " + o.config_path + "\n");
  return kOk;
}

}  // namespace

Command validate_command() { return simple_command("validate", "check the config only", &run_validate); }

}  // namespace rgeso::app
