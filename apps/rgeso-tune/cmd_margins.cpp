// `rgeso-tune margins CONFIG`: the analysis of the config's design (docs/margins.md):
// closed-loop poles, margins, peaks and, with a spec, the constraints of (52). Exit 0
// when the loop is stable and meets every constraint; 1 otherwise.
#include "app.h"
#include "commands.h"
#include "io/report.h"

namespace rgeso::app {

namespace {

int run_margins(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  const ClosedLoop loop = cfg.closed_loop_of_design();
  const LoopAnalysis a = analyse(loop);
  std::vector<ConstraintValue> cs;
  if (cfg.spec) cs = evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
  const Outputs out = analysis_outputs(o, "margins", cfg, loop, a, cs, "margins");
  say(o, io::analysis_summary(loop, a, cs));
  emit(o, out);
  const bool ok = a.poles.stable && all_satisfied(cs);
  return ok ? kOk : kRequirement;
}

}  // namespace

Command margins_command() { return simple_command("margins", "analyse the design given in the config", &run_margins); }

}  // namespace rgeso::app
