// The report of `rgeso-tune dob` (docs/dob.md, docs/report.md): the report key "dob"
// (the design, the b / b_hat interval, the loop analysis and the simulation when the
// config asks for them), the Markdown, the stdout summary and the extra files (the
// simulated traces as CSV, theta(t) of Figs 4 and 6 and G_d^y as SVG, io/plots.h).
#pragma once

#include <map>
#include <optional>
#include <string>

#include "dob/design.h"
#include "dob/loop_analysis.h"
#include "dob/robustness.h"
#include "dob/time_response.h"
#include "io/json_reader.h"

namespace rgeso::io {

struct DobOutcome {
  dob::DobDesign design;
  std::optional<dob::BRatioRange> b_ratio;  // null when Section 3.2 does not apply:
  std::string b_ratio_reason;               // why
  std::optional<dob::DobLoopAnalysis> loop;
  std::optional<dob::TimeResponse> simulation;
  double disturbance_start = 0.0;
  double reference = 0.0;
};

json dob_json(const DobOutcome& o);
std::string dob_markdown(const std::string& title, const DobOutcome& o);
std::string dob_summary(const DobOutcome& o);
// dob_traces.csv, dob_theta.svg (Fig. 4), dob_theta_zoom.svg (Fig. 6), bode_gdy_dob.svg.
std::map<std::string, std::string> dob_files(const DobOutcome& o);

}  // namespace rgeso::io
