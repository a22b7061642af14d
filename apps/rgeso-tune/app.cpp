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
#include "io/fields_json.h"

namespace rgeso::app {

namespace fs = std::filesystem;

std::string read_config_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw io::ConfigError("", "cannot read config file '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

io::Config load_config(const std::string& path) { return io::parse_config(read_config_text(path)); }

std::string default_output_dir(const std::string& config_path) {
  return (fs::path("out") / fs::path(config_path).stem()).string();
}

io::json report_header(const CommonOptions& o, const std::string& command) {
  return io::report_header(command, o.config_path);
}

std::string report_title(const io::Config& cfg, const CommonOptions& o, const std::string& what) {
  return (cfg.name.empty() ? o.config_path : cfg.name) + ": " + what;
}

Outputs analysis_outputs(const CommonOptions& o, const std::string& command, const io::Config& cfg,
                         const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& cs,
                         const std::string& what) {
  Outputs out;
  out.report = io::analysis_report(command, o.config_path, loop, a, cs);
  out.markdown = io::analysis_markdown(report_title(cfg, o, what), loop, a, cs);
  out.files = io::analysis_plots(loop, cfg, a.grid);
  return out;
}

std::vector<Disturbance> robust_ranges(const io::Config& cfg, const std::optional<double>& variation) {
  return variation ? robust::with_variation(cfg.disturbances, *variation) : cfg.disturbances;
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

void emit(const CommonOptions& o, const Outputs& out) {
  const fs::path dir = o.output_dir.empty() ? fs::path(default_output_dir(o.config_path)) : fs::path(o.output_dir);
  fs::create_directories(dir);
  const std::string report = out.report.dump(2) + "\n";
  // Extra files first, report.json last: a report.json on disk means the run completed.
  for (const auto& [name, text] : out.files) write_atomic(dir / name, text);
  if (!out.markdown.empty()) write_atomic(dir / "report.md", out.markdown);
  write_atomic(dir / "report.json", report);
  if (o.json) std::cout << report << std::flush;
  else say(o, "report: " + (dir / "report.json").string() + "\n");
}

int guarded(const std::function<int()>& body, const io::Origins& flags) {
  try {
    return body();
  } catch (const io::ConfigError& e) {
    std::cerr << "rgeso-tune: config error at " << e.what() << "\n";
    return kBadInput;
  } catch (const InvalidArgument& e) {
    const std::string where = io::field_location(e.field(), flags);
    if (where.rfind("--", 0) == 0) std::cerr << "rgeso-tune: invalid option " << where << ": " << e.rule() << "\n";
    else std::cerr << "rgeso-tune: invalid input at " << where << ": " << e.rule() << "\n";
    return kBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "rgeso-tune: numerical failure: " << e.what() << "\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "rgeso-tune: internal error: " << e.what() << "\n";
    return kInternal;
  }
}

}  // namespace rgeso::app
