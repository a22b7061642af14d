// `rgeso-tune validate CONFIG`: parse the config and every optional section (robust,
// anf, tuning) with the parser of the command that reads it (a config with a "dob"
// section: the dob parser); write nothing. Exit 0 for a valid config, 2 otherwise.
#include "app.h"
#include "commands.h"
#include "io/anf_config.h"
#include "io/dob_config.h"
#include "io/bsf_config.h"
#include "io/implementation_config.h"
#include "io/robust_config.h"
#include "io/tuning_config.h"

namespace rgeso::app {

namespace {

int run_validate(const CommonOptions& o) {
  const std::string text = read_config_text(o.config_path);
  const io::json doc = io::parse_json_strict(text);
  if (io::is_dob_config(doc)) {
    (void)io::parse_dob_config(doc);  // a `dob` config (docs/dob.md)
    say(o, "config OK: " + o.config_path + "\n");
    return kOk;
  }
  const io::Config cfg = io::parse_config(text);
  // The sections owned by other commands are checked by their own parsers.
  if (!cfg.robust.is_null()) (void)io::parse_robust_settings(cfg.robust);
  if (!cfg.anf.is_null()) (void)io::parse_anf_options(cfg.anf, cfg.disturbances);
  if (!cfg.tuning.is_null()) (void)io::parse_tuning_options(cfg.tuning);
  if (!cfg.bsf.is_null()) (void)io::design_of(io::bsf_setup(cfg));
  if (!cfg.implementation.is_null()) (void)io::parse_implementation_options(cfg.implementation);
  say(o, "config OK: " + o.config_path + "\n");
  return kOk;
}

}  // namespace

Command validate_command() { return simple_command("validate", "check the config only", &run_validate); }

}  // namespace rgeso::app
