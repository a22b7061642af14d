// Subcommand registration. Each subcommand lives in its own cmd_<name>.cpp, which
// defines `Command <name>_command()`; RGESO_COMMANDS lists them once, in --help order.
// Adding a command is one new file plus one entry here. main.cpp adds every listed
// command with the common options, runs its body through guarded(), and treats a first
// argument that names no registered subcommand as a config for `tune`.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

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
};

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
  X(schema)

#define RGESO_DECLARE_COMMAND(name) Command name##_command();
RGESO_COMMANDS(RGESO_DECLARE_COMMAND)
#undef RGESO_DECLARE_COMMAND

}  // namespace rgeso::app
