#include "app.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "algebra/errors.h"
#include "io/plots.h"
#include "io/report.h"
#include "robust/robust_check.h"
#include "io/dob_config.h"
#include "io/fields_json.h"
#include "output_dir.h"

namespace rgeso::app {

namespace fs = std::filesystem;

namespace {
std::string g_config_sha256;  // of the text read_config_text read last ("" before)
bool g_emitted = false;       // emit() or mark_failed() replaced the output directory
std::function<void(const io::Config&)> g_requirements;  // of the running command
}  // namespace

void set_config_requirements(std::function<void(const io::Config&)> requirements) {
  g_requirements = std::move(requirements);
}

std::string read_config_text(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw io::ConfigError("", "cannot read config file '" + path + "': a directory");
  const std::uintmax_t size = fs::file_size(path, ec);
  // A regular file larger than the limit is rejected unread (a pipe has no size: its
  // text is read up to one byte past the limit).
  if (!ec && size > io::kMaxConfigBytes)
    throw io::ConfigError("", "the config file '" + path + "' has " + std::to_string(size) +
                                  " bytes, more than the limit of " + std::to_string(io::kMaxConfigBytes) + " (8 MiB)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw io::ConfigError("", "cannot read config file '" + path + "'");
  std::string text;
  char buf[65536];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(f.gcount()));
    if (text.size() > io::kMaxConfigBytes) break;  // parse_config names the limit
  }
  g_config_sha256 = sha256_hex(text);
  return text;
}

std::string default_command(const std::string& config_path) {
  std::error_code ec;
  if (!fs::is_regular_file(config_path, ec)) return "tune";
  try {
    return io::command_of_form(read_config_text(config_path));
  } catch (const io::ConfigError&) {
    return "tune";
  }
}

io::Config load_config(const std::string& path) {
  io::Config cfg = io::parse_config(read_config_text(path));
  if (g_requirements) g_requirements(cfg);
  return cfg;
}

std::string default_output_dir(const std::string& config_path) {
  return (fs::path("out") / fs::path(config_path).stem()).string();
}

io::json report_header(const CommonOptions& o, const std::string& command) {
  return io::report_header(command, o.config_path);
}

std::string report_title(const io::Config& cfg, const CommonOptions& o, const std::string& what) {
  return io::report_title(cfg, o.config_path, what);
}

void say(const CommonOptions& o, const std::string& text) {
  if (o.quiet) return;
  (o.json ? std::cerr : std::cout) << text << std::flush;
}

void write_atomic(const std::string& target_path, const std::string& contents) {
  const fs::path target(target_path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    f << contents;
    f.flush();
    if (!f) throw std::runtime_error("failed writing '" + tmp.string() + "'");
  }
  fs::rename(tmp, target);
}

std::string output_dir(const CommonOptions& o) {
  return o.output_dir.empty() ? default_output_dir(o.config_path) : o.output_dir;
}

// The manifest's keys other than "files" (replace_directory adds them).
static io::json manifest(const CommonOptions& o, const std::string& command, const std::string& status) {
  io::json m;
  m["tool"] = io::tool_json();
  m["command"] = command;
  m["status"] = status;
  m["config"] = io::escape_control(o.config_path);  // JSON holds UTF-8 only
  m["config_sha256"] = g_config_sha256.empty() ? io::json(nullptr) : io::json(g_config_sha256);
  return m;
}

void emit(const CommonOptions& o, const Outputs& out) {
  const std::string dir = output_dir(o);
  const std::string report = out.report.dump(2) + "\n";
  std::map<std::string, std::string> files = out.files;
  if (!out.markdown.empty()) files["report.md"] = out.markdown;
  files["report.json"] = report;
  replace_directory(dir, files, manifest(o, out.report.value("command", std::string()), "complete"));
  g_emitted = true;
  if (o.json) std::cout << report << std::flush;
  else say(o, "report: " + (fs::path(dir) / "report.json").string() + "\n");
}

int emit_output(const CommonOptions& o, const io::CommandOutput& out) {
  say(o, out.summary);
  emit(o, {out.report, out.markdown, out.files});
  switch (out.verdict) {
    case io::Verdict::ok: return kOk;
    case io::Verdict::requirement: return kRequirement;
    case io::Verdict::failure: return kInternal;
  }
  return kInternal;
}

void check_output_dir(const CommonOptions& o) { check_replaceable(output_dir(o)); }

void mark_failed(const CommonOptions& o, const std::string& command, int code, const std::string& message) {
  if (g_emitted) return;
  const std::string dir = output_dir(o);
  if (!is_replaceable_output(dir)) return;  // absent (nothing to make stale) or not ours
  io::json m = manifest(o, command, "failed");
  m["exit_code"] = code;
  m["error"] = message;
  try {
    replace_directory(dir, {{"FAILED", "rgeso-tune " + command + " failed (exit " + std::to_string(code) + "): " + message + "\n"}}, m);
    g_emitted = true;
  } catch (const std::exception& e) {
    std::cerr << "rgeso-tune: could not mark " << dir << " as failed: " << io::escape_control(e.what()) << "\n";
  }
}

namespace {
std::string g_last_error;  // the message of the last failure guarded() reported
}  // namespace

int fail(int code, const std::string& message) {
  g_last_error = io::escape_control(message);
  std::cerr << "rgeso-tune: " << g_last_error << "\n";
  return code;
}

const std::string& last_error() { return g_last_error; }

int guarded(const std::function<int()>& body, const io::Origins& flags) {
  try {
    return body();
  } catch (const io::ConfigError& e) {
    return fail(kBadInput, "config error at " + io::display_pointer(e.pointer()) + ": " + e.rule());
  } catch (const InvalidArgument& e) {
    const std::string where = io::field_location(e.field(), flags);
    if (where.rfind("--", 0) == 0) return fail(kBadInput, "invalid option " + where + ": " + e.rule());
    return fail(kBadInput, "invalid input at " + io::display_pointer(where) + ": " + e.rule());
  } catch (const UsageError& e) {
    return fail(kBadInput, e.what());
  } catch (const NumericalError& e) {
    return fail(kInternal, std::string("numerical failure: ") + e.what());
  } catch (const std::exception& e) {
    return fail(kInternal, std::string("internal error: ") + e.what());
  }
}

}  // namespace rgeso::app
