// The CLI's shared pieces: common options, loading the config, writing outputs
// atomically, and mapping outcomes to the contract's exit codes.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "io/config.h"
#include "io/fields_json.h"

namespace rgeso::app {

enum ExitCode : int {
  kOk = 0,           // ran and every requirement holds
  kRequirement = 1,  // ran, but the design fails a requirement
  kBadInput = 2,     // bad input or usage
  kInternal = 3,     // internal or numerical failure
};

struct CommonOptions {
  std::string config_path;
  std::string output_dir;  // default out/<config stem>/
  bool json = false;       // print the report JSON, and nothing else, on stdout
  bool quiet = false;
};

// What a command produces; written only when the command completes.
struct Outputs {
  io::json report;
  std::string markdown;                       // report.md ("" = none)
  std::map<std::string, std::string> files;   // other files (name -> contents), e.g. bode_gdy.svg
};

// Reads and parses the config (throws io::ConfigError, or std::runtime_error for an
// unreadable file, which maps to exit 2).
io::Config load_config(const std::string& path);

std::string default_output_dir(const std::string& config_path);

// Human-readable text: stdout without --json, stderr with it; nothing with --quiet.
void say(const CommonOptions& o, const std::string& text);

// Writes report.json, report.md and the files into the output dir, each through a
// temporary file renamed into place, then prints the JSON when --json.
void emit(const CommonOptions& o, const Outputs& out);

// Runs a command body: loads nothing itself; maps exceptions to exit codes with a
// one-line message on stderr (ConfigError / InvalidArgument -> 2, NumericalError -> 3,
// anything else -> 3). An InvalidArgument's field is named by io::field_location: the
// flag in `flags` that set it, else its JSON pointer.
int guarded(const std::function<int()>& body, const io::Origins& flags = {});

// The bodies of `margins` and `validate` (cmd_margins.cpp); registration of every
// subcommand is declared in commands.h.
int run_margins(const CommonOptions& o);
int run_validate(const CommonOptions& o);

// Analysis plots: SVG Bode plots of G_d^y (with the spec limits), G_r^y, G_n^u and L.
void add_bode_plots(Outputs& out, const ClosedLoop& loop, const io::Config& cfg, const std::vector<double>& grid);

}  // namespace rgeso::app
