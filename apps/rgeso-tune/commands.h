// Subcommand registration. Each subcommand lives in its own cmd_<name>.cpp, which
// defines `Command <name>_command()`; RGESO_COMMANDS lists them once, in --help order.
// Adding a command is one new file plus one entry here. main.cpp adds every listed
// command with the common options, runs its body through guarded(), and treats a first
// argument that names no registered subcommand as a config for the one command its
// form allows (default_command: dob for a dob config, else tune).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "app.h"

namespace rgeso::app {

// The body of a subcommand, run after parsing; returns the exit code.
using Body = std::function<int()>;

struct Command {
  std::string name;  // as typed on the command line
  std::string help;  // one line for --help
  // Adds the command's own options to `sub` (the common ones are added for every
  // command) and returns its body. Option values live in state the body owns, so
  // nothing outlives the parse in a static.
  std::function<Body(CLI::App& sub, const CommonOptions& common)> setup;
  bool takes_config = true;  // false: no config positional and no output options (schema)
  // false: the command never calls emit() (validate): main() neither checks its output
  // directory nor marks it FAILED when the command fails.
  bool writes_outputs = true;
  // What the command needs of a parsed config beyond parse_config's rules (which check
  // every section present for every command): e.g. a design, a spec. Throws ConfigError
  // (exit 2). load_config() runs it for the running command before any computation, and
  // `validate` runs it for every command to say which the config is valid for. Empty:
  // the rules of the built-in commands of that name (builtin_requirements), else none.
  std::function<void(const io::Config&)> requirements = nullptr;
};

// The requirements of the built-in commands (cmd_validate.cpp); empty for other names.
std::function<void(const io::Config&)> builtin_requirements(const std::string& name);

// Every registered command (RGESO_COMMANDS), with requirements filled in.
const std::vector<Command>& registered_commands();

// A command with only the common options.
Command simple_command(std::string name, std::string help, int (*run)(const CommonOptions&));

// The positional config and -o/--output, --json, --quiet of every subcommand.
void add_common_options(CLI::App* sub, CommonOptions& o);

#define RGESO_COMMANDS(X) \
  X(tune)                 \
  X(tradeoff)             \
  X(compare)              \
  X(margins)              \
  X(validate)             \
  X(robust_check)         \
  X(anf)                  \
  X(dob)                  \
  X(bsf)                  \
  X(table)                \
  X(merge)                \
  X(export)               \
  X(simulate)             \
  X(schema)

#define RGESO_DECLARE_COMMAND(name) Command name##_command();
RGESO_COMMANDS(RGESO_DECLARE_COMMAND)
#undef RGESO_DECLARE_COMMAND

}  // namespace rgeso::app
