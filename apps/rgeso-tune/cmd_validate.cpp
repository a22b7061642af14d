// `rgeso-tune validate CONFIG`: the validation every command runs (parse_config, which
// checks every section present), then each command's own requirements
// (Command::requirements), the same functions the commands run before computing. Prints
// which commands the config is valid for (with --json as a JSON object); writes no
// file. Exit 0 when the config is valid (for at least the commands it names), 2 when
// parse_config rejects it. A config of `rgeso-tune dob` (a top-level `dob` key and no
// `b0`, docs/dob.md) is checked by the dob parser and is valid for `dob` only.
#include <iostream>

#include "app.h"
#include "commands.h"
#include "io/bsf_config.h"
#include "io/dob_config.h"
#include "io/format.h"
#include "io/json_reader.h"
#include "io/command_setup.h"

namespace rgeso::app {

namespace {

void needs_spec(const io::Config& cfg, const std::string& command, const std::string& why) {
  if (!cfg.spec) throw io::ConfigError("/spec", command + " needs a spec (" + why + ")");
}

int run_validate(const CommonOptions& o) {
  const std::string text = read_config_text(o.config_path);
  if (io::is_dob_config(io::parse_json_strict(text))) {
    (void)io::parse_dob_config(text);
    if (o.json)
      std::cout << io::json{{"config", io::escape_control(o.config_path)}, {"valid", true}, {"commands", {{"dob", {{"valid", true}}}}}}.dump(2)
                << "\n";
    say(o, "config OK: " + o.config_path + "\nvalid for: dob\n");
    return kOk;
  }
  const io::Config cfg = load_config(o.config_path);
  io::json commands = io::json::object();
  std::string valid, invalid;
  for (const Command& c : registered_commands()) {
    if (!c.takes_config || c.name == "validate") continue;
    io::json entry{{"valid", true}};
    try {
      if (c.requirements) c.requirements(cfg);
    } catch (const io::ConfigError& e) {
      entry = {{"valid", false}, {"pointer", e.pointer()}, {"error", e.rule()}};
    } catch (const InvalidArgument& e) {
      entry = {{"valid", false}, {"pointer", io::field_location(e.field())}, {"error", e.rule()}};
    }
    if (entry["valid"].get<bool>()) {
      valid += (valid.empty() ? "" : ", ") + c.name;
    } else {
      invalid += "  " + c.name + ": " + io::display_pointer(entry["pointer"].get<std::string>()) + ": " +
                 io::escape_control(entry["error"].get<std::string>()) + "\n";
    }
    commands[c.name] = entry;
  }
  if (o.json) std::cout << io::json{{"config", io::escape_control(o.config_path)}, {"valid", true}, {"commands", commands}}.dump(2) << "\n";
  say(o, "config OK: " + o.config_path + "\nvalid for: " + (valid.empty() ? "no command" : valid) + "\n" +
             (invalid.empty() ? "" : "not valid for:\n" + invalid));
  return kOk;
}

}  // namespace

std::function<void(const io::Config&)> builtin_requirements(const std::string& name) {
  if (name == "tune") return [](const io::Config& c) { needs_spec(c, "tune", "the constraints of (52)"); };
  if (name == "compare")
    return [](const io::Config& c) {
      needs_spec(c, "compare", "S_i of (66)");
      if (c.loop.observer != ObserverType::rgeso)
        throw io::ConfigError("/observer/type", "compare needs an rgeso observer (the GESOs are built from it)");
    };
  if (name == "margins") return [](const io::Config& c) { (void)c.closed_loop_of_design(); };
  if (name == "robust-check")
    return [](const io::Config& c) {
      const ClosedLoop loop = c.closed_loop_of_design();
      const std::size_t N = loop.has_resonance() ? loop.design().resonances.size() : 0;
      if (c.disturbances.size() != N)
        throw io::ConfigError("/disturbances", "robust-check: the family needs one range per resonance of the loop (" +
                                                   std::to_string(N) + "), got " + std::to_string(c.disturbances.size()) +
                                                   (N == 0 ? " (a geso loop has no resonance: give no disturbances)" : ""));
    };
  if (name == "dob")
    return [](const io::Config&) {
      throw io::ConfigError("/dob", "dob needs a config with plant.state_space, a dob section and no b0 (docs/dob.md); "
                                    "the dob section of an RGESO config is compare --methods dob's (docs/compare.md)");
    };
  if (name == "bsf") return [](const io::Config& c) { (void)io::design_of(c.bsf_section()); };
  if (name == "export")
    return [](const io::Config& c) { (void)c.closed_loop_of_design(); };
  if (name == "simulate") return [](const io::Config& c) { io::check_simulation(c); };
  if (name == "table")
    return [](const io::Config& c) {
      if (!c.table) throw io::ConfigError("/table", "table needs a table section (docs/batch.md)");
    };
  return {};
}

Command validate_command() {
  Command c = simple_command("validate", "check the config, and say which commands it is valid for", &run_validate);
  c.writes_outputs = false;
  return c;
}

}  // namespace rgeso::app
