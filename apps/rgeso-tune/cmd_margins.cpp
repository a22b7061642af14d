// `rgeso-tune margins` and `rgeso-tune validate`.
#include <cmath>
#include <sstream>

#include "app.h"
#include "commands.h"
#include "io/anf_config.h"
#include "io/anf_report.h"
#include "io/report.h"
#include "io/robust_config.h"
#include "io/robust_report.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"

namespace rgeso::app {

int run_margins(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  const ClosedLoop loop = cfg.closed_loop_of_design();
  const LoopAnalysis a = analyse(loop);
  std::vector<ConstraintValue> cs;
  if (cfg.spec) cs = evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
  Outputs out;
  out.report = io::analysis_report("margins", o.config_path, loop, a, cs);
  const std::string title = cfg.name.empty() ? o.config_path : cfg.name;
  out.markdown = io::analysis_markdown(title + ": margins", loop, a, cs);
  add_bode_plots(out, loop, cfg, a.grid);
  say(o, io::analysis_summary(loop, a, cs));
  emit(o, out);
  const bool ok = a.poles.stable && all_satisfied(cs);
  return ok ? kOk : kRequirement;
}

int run_validate(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  // The sections owned by other commands are checked by their own parsers.
  if (!cfg.robust.is_null()) (void)io::parse_robust_settings(cfg.robust);
  if (!cfg.anf.is_null()) (void)io::parse_anf_options(cfg.anf, cfg.disturbances);
  if (!cfg.tuning.is_null()) (void)io::parse_tuning_options(cfg.tuning);
  say(o, "config OK: " + o.config_path + "\n");
  return kOk;
}

void register_margins_validate(CLI::App& app, CommonOptions& common, int& rc) {
  auto* margins = app.add_subcommand("margins", "analyse the design given in the config");
  add_common_options(margins, common);
  margins->callback([&common, &rc] { rc = guarded([&] { return run_margins(common); }); });
  auto* validate = app.add_subcommand("validate", "check the config only");
  add_common_options(validate, common);
  validate->callback([&common, &rc] { rc = guarded([&] { return run_validate(common); }); });
}

}  // namespace rgeso::app
