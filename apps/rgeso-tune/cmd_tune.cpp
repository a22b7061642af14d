// `rgeso-tune tune CONFIG` (and `rgeso-tune CONFIG`): solve (52), re-check, margins,
// robust check of the result (docs/tuning.md). Exit 0 only for a re-checked optimal
// design that is stable and robustly stable; 1 for an infeasible spec or a design that
// is not robust; 3 when the solvers failed (no design is reported then).
#include <chrono>
#include <cstdio>
#include <memory>
#include <unistd.h>

#include "algebra/errors.h"
#include "app.h"
#include "commands.h"
#include "digital/sampled_tune.h"
#include "implementation/codegen.h"
#include "implementation/export.h"
#include "io/digital_report.h"
#include "io/implementation_config.h"
#include "io/implementation_report.h"
#include "io/plots.h"
#include "io/report.h"
#include "io/robust_config.h"
#include "io/robust_report.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"
#include "tuning/realisation.h"
#include "workflow/export_run.h"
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

// The implementation section with --fs laid over it; nullopt: tune in continuous time
// (no rate given). `auto_rate` is set for --fs auto.
std::optional<implementation::ImplementationOptions> sampled_options(const io::Config& cfg, const std::string& fs,
                                                                     bool& auto_rate) {
  std::optional<std::optional<double>> fs_flag;
  if (!fs.empty()) fs_flag = io::parse_sampling_frequency(fs);
  implementation::ImplementationOptions opt = io::parse_implementation_options(cfg.implementation);
  if (fs_flag) opt.sampling_frequency_hz = *fs_flag;
  auto_rate = fs_flag && !fs_flag->has_value();
  if (!auto_rate && !opt.sampling_frequency_hz) return std::nullopt;
  opt.validate();
  return opt;
}

// The sampled design as the export sees it: the continuous and sampled analyses side by
// side (report key `implementation`).
workflow::ExportRun export_view(const digital::SampledResult& r, implementation::ImplementationOptions opt) {
  workflow::ExportRun run;
  opt.sampling_frequency_hz = r.sampling_frequency_hz;
  run.options = opt;
  run.continuous = r.continuous;
  run.continuous_constraints = r.continuous_constraints;
  run.controller = r.controller;
  run.sampled = r.sampled;
  run.degradation = implementation::compare(r.continuous, r.continuous_constraints, r.sampled);
  run.section_form = implementation::resolve_section_form(run.controller, opt.precision, opt.section_form);
  return run;
}

int report_sampled(const CommonOptions& o, const io::Config& cfg, const tuning::Result& c,
                   const tuning::TuningOptions& opt, const implementation::ImplementationOptions& io_opt,
                   const digital::SampledResult& r, const digital::RateSearch* search) {
  if (!r.has_design) {
    Outputs out;
    out.report = report_header(o, "tune");
    out.report["tuning"] = io::tuning_json(c, opt);
    out.report["tuning"]["domain"] = "sampled";
    out.report["tuning"]["sampled"] = io::sampled_tuning_json(r);
    if (search) out.report["tuning"]["sampling_frequency_search"] = io::rate_search_json(*search);
    out.markdown = "# " + report_title(cfg, o, "tune") + "\n\n" + io::sampled_tuning_markdown(r, search);
    say(o, io::sampled_tuning_summary(r, search));
    emit(o, out);
    return kInternal;
  }
  const ClosedLoop loop(cfg.loop, r.design);
  Outputs out = analysis_outputs(o, "tune", cfg, loop, r.sampled.analysis, r.sampled.constraints,
                                 "design tuned on the sampled-data loop");
  out.report["tuning"] = io::tuning_json(c, opt);
  out.report["tuning"]["domain"] = "sampled";
  out.report["tuning"]["sampled"] = io::sampled_tuning_json(r);
  const workflow::ExportRun view = export_view(r, io_opt);
  out.report["implementation"] = io::implementation_json(view);
  // The analysis plots of the continuous loop (its own margins on its own L) and the
  // sampled loop's beside it, as export writes them.
  out.files = io::analysis_plots(loop, cfg, r.continuous);
  out.files.merge(io::sampled_plots(loop, cfg, view));
  if (search) {
    out.report["tuning"]["sampling_frequency_search"] = io::rate_search_json(*search);
    out.report["implementation"]["minimum_sampling_frequency_hz"] =
        search->found ? io::json(search->minimum_sampling_frequency_hz) : io::json(nullptr);
  }
  out.report["realisation"] = io::realisation_json(rgeso_realisation(loop));
  out.markdown += "\n" + io::sampled_tuning_markdown(r, search) + "\n" + io::tuning_markdown(c);
  say(o, io::tuning_summary(c) + io::sampled_tuning_summary(r, search) +
             io::analysis_summary(loop, r.sampled.analysis, r.sampled.constraints));
  emit(o, out);
  return r.verified() && (!search || search->found) ? kOk : kRequirement;
}

// tune with a rate (implementation.sampling_frequency_hz or --fs): the continuous tune
// seeds the solve on the sampled loop (docs/digital.md).
int run_sampled(const CommonOptions& o, const io::Config& cfg, tuning::TuningOptions& opt,
                const implementation::ImplementationOptions& io_opt, bool auto_rate) {
  if (cfg.spec && cfg.spec->has_robust_goal())
    throw io::ConfigError("/spec/robust_variation",
                          "is not supported when tuning on the sampled loop (a sampling frequency is given): the "
                          "value-set certificate is of the continuous loop");
  const tuning::Result c = tune_config(o, cfg, opt, {});
  if (!c.has_design) return report_tuning_failure(o, "tune", cfg, c, opt);
  if (!auto_rate) {
    const digital::SampledResult r =
        digital::tune_sampled(cfg.loop, cfg.disturbances, *cfg.spec, io_opt, c, opt);
    return report_sampled(o, cfg, c, opt, io_opt, r, nullptr);
  }
  const digital::RateSearch s =
      digital::minimum_tuned_sampling_frequency(cfg.loop, cfg.disturbances, *cfg.spec, io_opt, c, opt);
  return report_sampled(o, cfg, c, opt, io_opt, s.best, &s);
}

int run_tune(const CommonOptions& o, const std::string& fs) {
  const auto t0 = std::chrono::steady_clock::now();
  const io::Config cfg = load_config(o.config_path);
  tuning::TuningOptions opt = io::parse_tuning_options(cfg.tuning);
  bool auto_rate = false;
  if (const auto io_opt = sampled_options(cfg, fs, auto_rate)) return run_sampled(o, cfg, opt, *io_opt, auto_rate);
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
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto fs = std::make_shared<std::string>();
    sub.add_option("--fs", *fs,
                   "tune on the sampled-data loop at this sampling frequency (Hz), or auto: the lowest rate with a "
                   "design meeting the spec");
    return [fs, &common]() -> int {
      io::Origins flags;
      if (!fs->empty()) flags["implementation.sampling_frequency_hz"] = "--fs";
      return guarded([&] { return run_tune(common, *fs); }, flags);
    };
  };
  return {"tune", "solve the tuning problem (52), then margins and the robust check of the result", setup};
}

}  // namespace rgeso::app
