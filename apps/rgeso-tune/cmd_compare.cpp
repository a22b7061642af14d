// `rgeso-tune compare CONFIG`: GESO_1..4 of (62), bandwidths from (66), against the
// RGESO of the config's design (or, without one, the tuned design): Tables 4 and 6,
// the noise figures of G_n^u (Fig. 8), the G_r^y bandwidth (Fig. 7) and one SVG per
// response overlaying all five (Fig. 6: G_d^y). Exit 0 when every loop is stable and the
// RGESO meets its spec; 1 otherwise; 3 when the tuner failed.
#include "app.h"
#include "commands.h"
#include "io/plots.h"
#include "io/report.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"
#include "tuning/compare.h"
#include "tuning/realisation.h"

namespace rgeso::app {

namespace {

int run_compare(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  if (!cfg.spec) throw io::ConfigError("/spec", "compare needs a spec (S_i of (66))");
  if (cfg.loop.observer != ObserverType::rgeso)
    throw io::ConfigError("/observer/type", "compare needs an rgeso observer (the GESOs are built from it)");
  std::optional<tuning::Result> tuned;
  tuning::Options opt;
  ObserverDesign design;
  if (cfg.design) {
    design = cfg.closed_loop_of_design().design();
  } else {
    opt = io::parse_tuning_options(cfg.tuning);
    tuned = tune_config(o, cfg, opt);
    if (!tuned->has_design) return report_tuning_failure(o, "compare", cfg, *tuned, opt);
    design = tuned->design;
  }
  const ClosedLoop rgeso(cfg.loop, design);
  const tuning::CompareResult c = tuning::compare_observers(rgeso, cfg.disturbances, *cfg.spec);
  const LoopAnalysis& a = c.entries.back().analysis;
  const std::vector<ConstraintValue> cs = evaluate_constraints(rgeso, a, *cfg.spec, cfg.resonance_frequencies());
  Outputs out = analysis_outputs(o, "compare", cfg, rgeso, a, cs, "compare (RGESO)");
  out.report["comparison"] = io::comparison_json(c);
  out.report["comparison_frequency"] = c.compare_frequency;
  out.report["comparison_limit_db"] = c.compare_limit_db;
  out.report["realisation"] = io::realisation_json(rgeso_realisation(rgeso));
  if (tuned) out.report["tuning"] = io::tuning_json(*tuned, opt);
  out.markdown += "\n" + io::comparison_markdown(c) + (tuned ? "\n" + io::tuning_markdown(*tuned) : std::string());
  out.files.merge(io::comparison_plots(c, cfg));

  say(o, io::comparison_summary(c));
  emit(o, out);
  bool ok = all_satisfied(cs);
  for (const auto& e : c.entries) ok = ok && e.analysis.poles.stable;
  return ok ? kOk : kRequirement;
}

}  // namespace

Command compare_command() {
  return simple_command("compare", "GESO_1..4 of (62) against the RGESO (Tables 4, 6; Figs 6-8)", &run_compare);
}

}  // namespace rgeso::app
