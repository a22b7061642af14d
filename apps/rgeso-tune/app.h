// The CLI's shared pieces: common options, loading the config, the report header and
// title, writing outputs atomically, and mapping outcomes to the exit codes of
// docs/report.md.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/commands.h"
#include "io/config.h"
#include "observer/analysis.h"
#include "observer/spec.h"
#include "tuning/tune.h"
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
struct Outputs {  // NOLINT(bugprone-exception-escape): implicit members of a struct holding nlohmann::json (its noexcept destructor's assertion path)
  io::json report;
  std::string markdown;                       // report.md ("" = none)
  std::map<std::string, std::string> files;   // other files (name -> contents), e.g. bode_gdy.svg
};

// The text of the config file (a file above io::kMaxConfigBytes is refused unread);
// ConfigError when it cannot be read (exit 2). Its SHA-256 goes into files.json.
std::string read_config_text(const std::string& path);

// The command of `rgeso-tune CONFIG.json`: the one the config's form allows
// (io::command_of_form: dob for a dob config, else tune). Only a regular file is read
// here (a pipe could not be read twice); anything else, or a file that cannot be read,
// is tune's, which reports the error.
std::string default_command(const std::string& config_path);

// Reads and parses the config, then checks the running command's requirements (see
// set_config_requirements); throws io::ConfigError for an unreadable file as for a bad
// one (exit 2).
io::Config load_config(const std::string& path);

// The requirements load_config() checks after parsing (main() sets the running
// command's; commands.h, Command::requirements). Empty: none.
void set_config_requirements(std::function<void(const io::Config&)> requirements);

std::string default_output_dir(const std::string& config_path);

// The report.json keys every command writes first: tool, command, config.
io::json report_header(const CommonOptions& o, const std::string& command);

// The title of report.md: "<config name, or the config path without one>: <what>".
std::string report_title(const io::Config& cfg, const CommonOptions& o, const std::string& what);

// Human-readable text: stdout without --json, stderr with it; nothing with --quiet.
void say(const CommonOptions& o, const std::string& text);

// Writes `contents` to `target` through a temporary file in the same directory renamed
// into place (a reader never sees a half-written file).
void write_atomic(const std::string& target, const std::string& contents);

// The output directory: -o, else default_output_dir.
std::string output_dir(const CommonOptions& o);

// Makes the output dir hold exactly report.json, report.md, the files and the manifest
// files.json, written as a whole (output_dir.h: a temporary directory beside it, one
// swap), then prints the JSON when --json. Call once per run, when the command is done.
void emit(const CommonOptions& o, const Outputs& out);

// A command's run as the library returns it (io/commands.h): says its summary, emits its
// files and returns the exit code of its verdict.
int emit_output(const CommonOptions& o, const io::CommandOutput& out);

// UsageError (exit 2) when the output dir holds files rgeso-tune did not write; main()
// checks it before a command that writes outputs runs.
void check_output_dir(const CommonOptions& o);

// After a run of `command` that failed (exit 2 or 3) without emit(): when the output dir
// holds an earlier output, replaces it by FAILED (one line: command, exit code, message)
// and a files.json with status "failed", so no stale report survives. An absent output
// dir stays absent. Nothing when emit() ran.
void mark_failed(const CommonOptions& o, const std::string& command, int code, const std::string& message);

// Runs a command body and maps exceptions to exit codes with a
// one-line message on stderr (ConfigError / InvalidArgument -> 2, NumericalError -> 3,
// anything else -> 3). An InvalidArgument's field is named by io::field_location: the
// flag in `flags` that set it, else its JSON pointer.
int guarded(const std::function<int()>& body, const io::Origins& flags = {});

// Prints "rgeso-tune: <message>" on stderr as one line (control characters escaped) and
// returns `code`: every failure the CLI reports goes through it.
int fail(int code, const std::string& message);

// The message (without the "rgeso-tune: " prefix) of the last failure guarded() printed.
const std::string& last_error();

// Shared by `tune` and `compare` (cmd_tune.cpp): the tuner's progress lines on a terminal
// (stderr, not with --quiet).
io::TuneHooks terminal_hooks(const CommonOptions& o);

}  // namespace rgeso::app
