// `rgeso-tune dob CONFIG`: Kim and Son's low-order harmonic disturbance observer for the
// state-space plant of the config (docs/dob.md): the design (13)-(17), the orders of
// Remark 3, the b / b_hat interval of (28), and, when the config gives them, the loop
// with the nominal control (37) (poles, margins at the plant input, G_d^y) and the
// simulation of Section 4.2.3. Exit status: 0 when the design exists and every analysed
// or simulated loop of the proposed DOB is stable; 1 when such a loop is unstable; 2 bad
// input (also when no low-order DOB of this form exists for the plant); 3 numerical
// failure.
#include "app.h"
#include "commands.h"
#include "dob/loop_analysis.h"
#include "dob/robustness.h"
#include "dob/time_response.h"
#include "io/dob_config.h"
#include "io/dob_report.h"

namespace rgeso::app {

namespace {

int run_dob(const CommonOptions& o) {
  const io::DobConfig cfg = io::parse_dob_config(read_config_text(o.config_path));
  io::DobOutcome r;
  r.design = dob::design_dob(cfg.plant, cfg.options);
  if (const auto why = dob::b_ratio_not_applicable(cfg.plant, cfg.options.rank_tolerance))
    r.b_ratio_reason = *why;
  else
    r.b_ratio = dob::b_ratio_range(r.design.model);
  if (cfg.options.controller) r.loop = dob::analyse_dob_loop(r.design, *cfg.options.controller);
  if (cfg.options.simulation) {
    r.simulation = dob::time_response(r.design, *cfg.options.controller, *cfg.options.simulation);
    r.disturbance_start = cfg.options.simulation->disturbance.start;
    r.reference = cfg.options.simulation->reference;
  }
  Outputs out;
  out.report = report_header(o, "dob");
  out.report["dob"] = io::dob_json(r);
  out.markdown = io::dob_markdown((cfg.name.empty() ? o.config_path : cfg.name) + ": low-order DOB", r);
  out.files = io::dob_files(r);
  say(o, io::dob_summary(r));
  emit(o, out);
  bool ok = !r.loop || r.loop->stable;
  if (r.simulation)
    for (const auto& run : r.simulation->runs)
      if (run.method == dob::Method::prop && !run.stable) ok = false;
  return ok ? kOk : kRequirement;
}

}  // namespace

Command dob_command() {
  return simple_command("dob", "Kim and Son's low-order harmonic DOB (state-space plant)", &run_dob);
}

}  // namespace rgeso::app
