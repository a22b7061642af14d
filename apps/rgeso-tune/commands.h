// Subcommand registration: one function per cmd_*.cpp, called from main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include "app.h"

namespace rgeso::app {

// The positional config and -o/--output, --json, --quiet of every subcommand.
void add_common_options(CLI::App* sub, CommonOptions& o);

// Each registers its subcommand(s) on `app`; their callbacks store the exit code in rc.
void register_margins_validate(CLI::App& app, CommonOptions& common, int& rc);  // cmd_margins.cpp
void register_tune_compare(CLI::App& app, CommonOptions& common, int& rc);      // cmd_tune.cpp
void register_robust_check(CLI::App& app, CommonOptions& common, int& rc);      // cmd_robust.cpp
void register_anf(CLI::App& app, CommonOptions& common, int& rc);               // cmd_anf.cpp
void register_schema(CLI::App& app, int& rc);                                    // cmd_schema.cpp

}  // namespace rgeso::app
