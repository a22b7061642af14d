// `rgeso-tune tune CONFIG` (and `rgeso-tune CONFIG`): solve (52), re-check, margins,
// robust check of the result (contract.md). Exit 0 only for a re-checked optimal design
// that is stable and robustly stable; 1 for an infeasible spec or a design that is not
// robust; 3 when the solvers failed (no design is reported then).
#include <CLI/CLI.hpp>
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
#include "tuning/tune.h"

namespace rgeso::app {

// Shared with cmd_compare.cpp: the tuner run on a config, with the progress line.
tuning::Result tune_config(const CommonOptions& o, const io::Config& cfg, tuning::Options& opt) {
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
  tuning::Result r = tuning::tune(cfg.loop, cfg.disturbances, *cfg.spec, start, opt);
  if (progress) std::fprintf(stderr, "\rglobal phase done: %d evaluations in %.2f s%40s\n", r.global_evaluations,
                             r.global_seconds, "");
  return r;
}

namespace {

int run_tune(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  tuning::Options opt = io::parse_tuning_options(cfg.tuning);
  const io::RobustSettings rs = io::parse_robust_settings(cfg.robust);
  const tuning::Result r = tune_config(o, cfg, opt);
  Outputs out;
  const std::string title = cfg.name.empty() ? o.config_path : cfg.name;
  if (!r.has_design) {
    // A solver failure is reported with its codes, never as a design.
    out.report["tool"] = io::tool_json();
    out.report["command"] = "tune";
    out.report["config"] = o.config_path;
    out.report["tuning"] = io::tuning_json(r, opt);
    out.markdown = "# " + title + ": tune\n\n" + io::tuning_markdown(r);
    say(o, "tuning " + tuning::to_string(r.status) + ": " + r.message + "\n");
    emit(o, out);
    return kInternal;
  }
  const ClosedLoop loop(cfg.loop, r.design);
  const LoopAnalysis& a = *r.analysis;
  out.report = io::analysis_report("tune", o.config_path, loop, a, r.constraints);
  out.report["tuning"] = io::tuning_json(r, opt);
  out.report["realisation"] = io::realisation_json(rgeso_realisation(loop));
  out.markdown = io::analysis_markdown(title + ": tuned design", loop, a, r.constraints) + "\n" + io::tuning_markdown(r);
  bool robust_ok = true;
  if (loop.has_resonance() && a.poles.stable) {
    const std::vector<Disturbance> ranges =
        rs.variation ? robust::with_variation(cfg.disturbances, *rs.variation) : cfg.disturbances;
    const robust::RobustResult rr = robust::check_family(loop, ranges, rs.options);
    out.report["robust"] = io::robust_json(rr);
    out.markdown += "\n" + io::robust_markdown(rr, {}, std::nullopt, std::nullopt);
    robust_ok = rr.verdict == robust::Verdict::robustly_stable;
  }
  add_bode_plots(out, loop, cfg, a.grid);
  say(o, "tuning " + tuning::to_string(r.status) + ": " + r.message + "\n" + io::analysis_summary(loop, a, r.constraints));
  emit(o, out);
  const bool ok = r.status == tuning::Status::optimal && a.poles.stable && all_satisfied(r.constraints) && robust_ok;
  return ok ? kOk : kRequirement;
}

}  // namespace

int run_compare(const CommonOptions& o);  // cmd_compare.cpp

}  // namespace rgeso::app

namespace rgeso::app {

void register_tune_compare(CLI::App& app, CommonOptions& common, int& rc) {
  auto add = [&](const char* name, const char* help, int (*run)(const CommonOptions&)) {
    auto* sub = app.add_subcommand(name, help);
    add_common_options(sub, common);
    sub->callback([&common, &rc, run] { rc = guarded([&] { return run(common); }); });
  };
  add("tune", "solve the tuning problem (52), then margins and the robust check of the result", &run_tune);
  add("compare", "GESO_1..4 of (62) against the RGESO (Tables 4, 6; Figs 6-8)", &run_compare);
}

}  // namespace rgeso::app
