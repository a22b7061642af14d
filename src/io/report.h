// The analysis report of `margins`, `tune` and `compare`: the report keys of the design,
// closed loop, margins and constraints (JSON, docs/report.md), the Markdown for people
// and a plain-text table for stdout. Strings only; the app writes the files.
#pragma once

#include <string>
#include <vector>

#include "comparison/comparison.h"
#include "io/config.h"
#include "io/format.h"
#include "observer/analysis.h"
#include "observer/spec.h"

namespace rgeso::io {

json tool_json();

// The keys every report starts with: tool (name, version), command, config (the path
// as given, through escape_control: bytes outside UTF-8 as \xff).
struct ReportHeaderResult {
  struct Tool {
    std::string name, version;
    template <class A>
    void visit(A& a) {
      a("name", name, "rgeso-tune");
      a("version", version, "the program's version");
    }
  } tool;
  std::string command, config;
  template <class A>
  void visit(A& a) {
    a.section("tool", tool, "the program");
    a("command", command, "the subcommand");
    a("config", config, "the config path as given (a byte outside UTF-8 as \\xff, a control character as its JSON escape)");
  }
};
json report_header(const std::string& command, const std::string& config_path);

json design_json(const ClosedLoop& loop);
json closed_loop_json(const ClosedLoopPoles& p);
json margins_json(const Margins& m);
// margins.disk_margin: alpha, gain_low_db, gain_high_db, phase_deg, frequency (infinite values null).
json disk_margin_json(const DiskMargin& d);
json constraints_json(const std::vector<ConstraintValue>& c);

// The common part of every analysing command's report.
json analysis_report(const std::string& command, const std::string& config_path, const ClosedLoop& loop,
                     const LoopAnalysis& a, const std::vector<ConstraintValue>& constraints);

// Markdown: design, closed loop, margins (all crossings), constraints with verdicts.
std::string analysis_markdown(const std::string& title, const ClosedLoop& loop, const LoopAnalysis& a,
                              const std::vector<ConstraintValue>& constraints);

// Fixed-width summary for stdout.
std::string analysis_summary(const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& constraints);

// `compare --methods`: report key `comparison` (one object per row, each with `method`,
// both responses named) and its Markdown table (docs/compare.md).
json method_rows_json(const std::vector<comparison::Row>& rows);
std::string method_rows_markdown(const std::vector<comparison::Row>& rows, const std::vector<Disturbance>& d,
                                 const std::vector<double>& band_fractions);
// The stdout summary: per row both responses at each w_i, the output-disturbance response
// and the input-disturbance attenuation, each column named in the header.
std::string method_rows_summary(const std::vector<comparison::Row>& rows);

}  // namespace rgeso::io
