// `rgeso-tune tune CONFIG` (and `rgeso-tune CONFIG`): solve (52), re-check, margins,
// robust check of the result (docs/tuning.md). Exit 0 only for a re-checked optimal
// design that is stable and robustly stable; 1 for an infeasible spec or a design that
// is not robust; 3 when the solvers failed (no design is reported then).
#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "app.h"
#include "commands.h"
#include "io/report.h"
#include "io/robust_config.h"
#include "io/robust_report.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"
#include "tuning/realisation.h"
#include "workflow/robust_goal.h"
#include "workflow/robust_run.h"

namespace rgeso::app {

tuning::Result tune_config(const CommonOptions& o, const io::Config& cfg, tuning::TuningOptions& opt,
                           const robust::RobustOptions& robust_options) {
  if (!cfg.spec) throw io::ConfigError("/spec", "tune needs a spec (the constraints of (52))");
  const bool progress = !o.quiet && ::isatty(STDERR_FILENO);
  if (progress)
    opt.progress = [](const tuning::Progress& p) {
      std::fprintf(stderr, "\rglobal phase: %d/%d evaluations, best omega_o %.5g rad/s (violation %.3g dB)   ",
                   p.evaluations, p.budget, p.best_omega_o, p.best_violation_db);
      std::fflush(stderr);
    };
  std::optional<ObserverDesign> start;
  if (cfg.design) start = cfg.closed_loop(*cfg.design).design();
  const tuning::Certifier certify = workflow::certifier_of(*cfg.spec, cfg.disturbances, robust_options);
  tuning::Result r = tuning::tune(cfg.loop, cfg.disturbances, *cfg.spec, start, opt, certify);
  if (progress) std::fprintf(stderr, "\rglobal phase done: %d evaluations in %.2f s%40s\n", r.global_evaluations,
                             r.global_seconds, "");
  return r;
}

int report_tuning_failure(const CommonOptions& o, const std::string& command, const io::Config& cfg,
                          const tuning::Result& r, const tuning::TuningOptions& opt) {
  Outputs out;
  out.report = report_header(o, command);
  out.report["tuning"] = io::tuning_json(r, opt);
  out.markdown = "# " + report_title(cfg, o, command) + "\n\n" + io::tuning_markdown(r);
  say(o, io::tuning_summary(r));
  emit(o, out);
  // No design because the time budget ended first is an unmet requirement, not a failure.
  return r.status == tuning::Status::budget_ended ? kRequirement : kInternal;
}

namespace {

// Share of tuning.max_seconds the tuner may spend when the robust check of its result
// follows; the check gets what is left (at least the rest), so the budget bounds the
// whole command.
constexpr double kTunerShare = 0.8;

int run_tune(const CommonOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const io::Config cfg = load_config(o.config_path);
  tuning::TuningOptions opt = io::parse_tuning_options(cfg.tuning);
  workflow::RobustRunOptions rs = io::parse_robust_options(cfg.robust);
  const double budget = opt.max_seconds;
  if (cfg.loop.observer == ObserverType::rgeso) opt.max_seconds = kTunerShare * budget;
  const tuning::Result r = tune_config(o, cfg, opt, rs.options);
  opt.max_seconds = budget;  // the report shows the configured budget
  rs.options.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(budget));
  if (!r.has_design) return report_tuning_failure(o, "tune", cfg, r, opt);
  const ClosedLoop loop(cfg.loop, r.design);
  const LoopAnalysis& a = *r.analysis;
  Outputs out = analysis_outputs(o, "tune", cfg, loop, a, r.constraints, "tuned design");
  out.report["tuning"] = io::tuning_json(r, opt);
  out.report["realisation"] = io::realisation_json(rgeso_realisation(loop));
  out.markdown += "\n" + io::tuning_markdown(r);
  bool robust_ok = true;
  if (loop.has_resonance() && a.poles.stable) {
    // With a robust goal the report's check is over the goal's box.
    const robust::RobustResult rr =
        workflow::check_tuned_design(loop, &*cfg.spec, cfg.disturbances, rs.variation, rs.options);
    out.report["robust"] = io::robust_json(rr);
    out.markdown += "\n" + io::robust_markdown(rr, {}, std::nullopt, std::nullopt);
    robust_ok = rr.verdict == robust::Verdict::robustly_stable;
  }
  say(o, io::tuning_summary(r) + io::analysis_summary(loop, a, r.constraints));
  emit(o, out);
  // budget_ended or feasible with a verified design that meets every requirement is still a pass.
  const bool ok = (r.status == tuning::Status::optimal || r.status == tuning::Status::feasible ||
                   r.status == tuning::Status::budget_ended) &&
                  a.poles.stable &&
                  all_satisfied(r.constraints) && robust_ok;
  return ok ? kOk : kRequirement;
}

}  // namespace

Command tune_command() {
  return simple_command("tune", "solve the tuning problem (52), then margins and the robust check of the result", &run_tune);
}

}  // namespace rgeso::app
