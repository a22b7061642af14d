#include "io/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>

#include "bsf/analysis.h"
#include "digital/sampled_tune.h"
#include "dob/loop_analysis.h"
#include "dob/robustness.h"
#include "dob/time_response.h"
#include "implementation/anf_export.h"
#include "implementation/codegen.h"
#include "implementation/export.h"
#include "io/anf_config.h"
#include "io/bsf_report.h"
#include "io/digital_report.h"
#include "io/dob_report.h"
#include "io/implementation_config.h"
#include "io/implementation_report.h"
#include "io/plots.h"
#include "io/report.h"
#include "io/robust_config.h"
#include "io/result_fields.h"
#include "io/robust_report.h"
#include "io/command_setup.h"
#include "io/simulation_report.h"
#include "io/table_report.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"
#include "robust/value_set_plot.h"
#include "table/point.h"
#include "tuning/realisation.h"
#include "workflow/compare_run.h"
#include "workflow/export_run.h"
#include "workflow/robust_goal.h"
#include "workflow/tune_run.h"

namespace rgeso::io {

std::string report_title(const Config& cfg, const std::string& config_path, const std::string& what) {
  return (cfg.name.empty() ? config_path : cfg.name) + ": " + what;
}

CommandOutput analysis_output(const std::string& command, const std::string& config_path, const Config& cfg,
                              const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& cs,
                              const std::string& what) {
  CommandOutput out;
  out.report = analysis_report(command, config_path, loop, a, cs);
  out.markdown = analysis_markdown(report_title(cfg, config_path, what), loop, a, cs);
  out.files = analysis_plots(loop, cfg, a);
  out.summary = analysis_summary(loop, a, cs);
  out.data["responses"] = frequency_response_json(loop, a);
  return out;
}

json frequency_response_json(const ClosedLoop& loop, const LoopAnalysis& a) {
  json j;
  j["frequency"] = a.grid;
  auto add = [&](const std::string& name, cplx (ClosedLoop::*g)(double) const) {
    std::vector<double> db, deg;
    for (double w : a.grid) {
      const cplx v = (loop.*g)(w);
      db.push_back(20.0 * std::log10(std::abs(v)));
      deg.push_back(std::arg(v) * 180.0 / M_PI);
    }
    j[name + "_db"] = db;
    j[name + "_deg"] = deg;
  };
  add("gdy", &ClosedLoop::gdy);
  add("gry", &ClosedLoop::gry);
  add("gnu", &ClosedLoop::gnu);
  add("loop", &ClosedLoop::loop);
  return j;
}

CommandOutput margins_output(const Config& cfg, const std::string& config_path) {
  const ClosedLoop loop = cfg.closed_loop_of_design();
  const LoopAnalysis a = analyse(loop);
  std::vector<ConstraintValue> cs;
  if (cfg.spec) cs = evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
  CommandOutput out = analysis_output("margins", config_path, cfg, loop, a, cs, "margins");
  out.verdict = a.poles.stable && all_satisfied(cs) ? Verdict::ok : Verdict::requirement;
  return out;
}

namespace {

// The tune request of the config (ConfigError at /spec without a spec): its structure,
// disturbances, spec, design as a start, the tuning options `opt` with the hooks, the
// robust options.
workflow::TuneRequest tune_request(const Config& cfg, const tuning::TuningOptions& opt, const TuneHooks& hooks) {
  if (!cfg.spec) throw ConfigError("/spec", "tune needs a spec (the constraints of (52))");
  workflow::TuneRequest q;
  q.loop = cfg.loop;
  q.disturbances = cfg.disturbances;
  q.spec = *cfg.spec;
  if (cfg.design) q.start = cfg.closed_loop(*cfg.design).design();
  q.tuning = opt;
  if (hooks.progress) q.tuning.progress = hooks.progress;
  if (hooks.stop) q.tuning.stop = hooks.stop;
  q.robust = cfg.robust;
  q.on_tuned = hooks.tuned;
  return q;
}

}  // namespace

tuning::Result tune_config(const Config& cfg, tuning::TuningOptions& opt, const robust::RobustOptions& robust_options,
                           const TuneHooks& hooks) {
  workflow::TuneRequest q = tune_request(cfg, opt, hooks);
  opt = q.tuning;
  q.robust.options = robust_options;
  return workflow::run_tuner(q);
}

CommandOutput tuning_failure_output(const std::string& command, const std::string& config_path, const Config& cfg,
                                    const tuning::Result& r, const tuning::TuningOptions& opt) {
  CommandOutput out;
  out.report = report_header(command, config_path);
  out.report["tuning"] = tuning_json(r, opt);
  out.markdown = "# " + report_title(cfg, config_path, command) + "\n\n" + tuning_markdown(r);
  out.summary = tuning_summary(r);
  // No design because the time budget ended first is an unmet requirement, not a failure.
  out.verdict = r.status == tuning::Status::budget_ended ? Verdict::requirement : Verdict::failure;
  return out;
}

namespace {

// The implementation section with fs laid over it; nullopt: tune in continuous time
// (no rate given). `auto_rate` is set for fs auto.
std::optional<implementation::ImplementationOptions> sampled_options(const Config& cfg, const std::string& fs,
                                                                     bool& auto_rate) {
  std::optional<std::optional<double>> fs_flag;
  if (!fs.empty()) fs_flag = parse_sampling_frequency(fs);
  implementation::ImplementationOptions opt = cfg.implementation;
  if (fs_flag) opt.sampling_frequency_hz = *fs_flag;
  auto_rate = fs_flag && !fs_flag->has_value();
  if (!auto_rate && !opt.sampling_frequency_hz) return std::nullopt;
  opt.validate();
  return opt;
}

CommandOutput sampled_output(const Config& cfg, const std::string& config_path, const tuning::Result& c,
                             const tuning::TuningOptions& opt, const implementation::ImplementationOptions& io_opt,
                             const digital::SampledResult& r, const digital::RateSearch* search) {
  if (!r.has_design) {
    CommandOutput out;
    out.report = report_header("tune", config_path);
    out.report["tuning"] = sampled_tuning_keys(c, opt, r, search);
    out.markdown = "# " + report_title(cfg, config_path, "tune") + "\n\n" + sampled_tuning_markdown(r, search);
    out.summary = sampled_tuning_summary(r, search);
    out.verdict = Verdict::failure;
    return out;
  }
  LoopStructure st = cfg.loop;
  st.k = r.controller_gains;  // the config's, or tuned with the design (tuning.sampled_gains)
  const ClosedLoop loop(st, r.design);
  CommandOutput out = analysis_output("tune", config_path, cfg, loop, r.sampled.analysis, r.sampled.constraints,
                                      r.gains_tuned ? "design and controller gains tuned on the sampled-data loop"
                                                    : "design tuned on the sampled-data loop");
  out.report["tuning"] = sampled_tuning_keys(c, opt, r, search);
  const workflow::ExportRun view = workflow::export_view(r, io_opt);
  out.report["implementation"] = implementation_json(view);
  // The analysis plots of the continuous loop (its own margins on its own L) and the
  // sampled loop's beside it, as export writes them.
  out.files = analysis_plots(loop, cfg, r.continuous);
  out.files.merge(sampled_plots(loop, cfg, view));
  if (search) out.report["implementation"].update(write_result(rate_search_summary_result(*search)));
  out.report["realisation"] = realisation_json(rgeso_realisation(loop));
  out.markdown += "\n" + sampled_tuning_markdown(r, search) + "\n" + tuning_markdown(c);
  out.summary = tuning_summary(c) + sampled_tuning_summary(r, search) +
                analysis_summary(loop, r.sampled.analysis, r.sampled.constraints);
  out.verdict = r.verified() && (!search || search->found) ? Verdict::ok : Verdict::requirement;
  return out;
}

}  // namespace

CommandOutput tune_output(const Config& cfg, const std::string& config_path, const std::string& fs,
                          const TuneHooks& hooks) {
  bool auto_rate = false;
  const auto sampled = sampled_options(cfg, fs, auto_rate);
  workflow::TuneRequest q = tune_request(cfg, cfg.tuning, hooks);
  q.sampled = sampled;
  q.auto_rate = auto_rate;
  const workflow::TuneRun run = workflow::run_tune(q);
  const tuning::Result& r = run.continuous;
  if (!r.has_design) return tuning_failure_output("tune", config_path, cfg, r, q.tuning);
  if (run.on_sampled_loop)
    return sampled_output(cfg, config_path, r, q.tuning, *q.sampled, *run.sampled, run.search ? &*run.search : nullptr);
  const ClosedLoop loop(cfg.loop, r.design);
  const LoopAnalysis& a = *r.analysis;
  CommandOutput out = analysis_output("tune", config_path, cfg, loop, a, r.constraints, "tuned design");
  out.report["tuning"] = tuning_json(r, q.tuning);
  out.report["realisation"] = realisation_json(rgeso_realisation(loop));
  out.markdown += "\n" + tuning_markdown(r);
  if (run.robust) {
    out.report["robust"] = robust_json(*run.robust);
    out.markdown += "\n" + robust_markdown(*run.robust, {}, std::nullopt, std::nullopt);
  }
  out.summary = tuning_summary(r) + analysis_summary(loop, a, r.constraints);
  out.verdict = run.ok() ? Verdict::ok : Verdict::requirement;
  return out;
}

namespace {

// The comparison context of the config: the RGESO, and the bsf and dob inputs of the
// methods that need them (bad input named by its config key; no low-order DOB for the
// plant: exit 2 at /dob).
comparison::Context compare_context(const Config& cfg, const ObserverDesign& design,
                                    const std::optional<std::vector<std::string>>& names) {
  comparison::Context ctx{cfg.loop, design, cfg.disturbances, *cfg.spec, {}, {}, {}, {}};
  auto wants = [&](const char* m) { return names && std::find(names->begin(), names->end(), m) != names->end(); };
  if (wants("bsf")) {
    const BsfSetup& s = cfg.bsf_section();
    (void)design_of(s);
    ctx.bsf_plant = s.plant;
    ctx.bsf_options = s.options;
  }
  if (wants("dob")) {
    const CompareDobSetup& s = cfg.dob_section();
    check_compare_dob(s);
    ctx.dob_plant = s.plant;
    ctx.dob_options = s.options;
  }
  return ctx;
}

// The report, Markdown, files and summary of a compare run.
void add_compare_outputs(const Config& cfg, const ClosedLoop& rgeso, const workflow::CompareRun& run,
                         const std::optional<std::vector<std::string>>& names, CommandOutput& out) {
  if (names) {
    out.report.update(write_result(MethodNamesResult{*names}));
    out.report["comparison"] = method_rows_json(run.rows);
    out.markdown += "\n" + method_rows_markdown(run.rows, cfg.disturbances, run.band_fractions);
    out.files.merge(method_plots(run.rows, cfg.disturbances));
    out.summary = method_rows_summary(run.rows);
    return;
  }
  const comparison::CompareResult& c = *run.observers;
  out.report["comparison"] = comparison_json(c);
  out.report.update(write_result(c));
  out.report["realisation"] = realisation_json(rgeso_realisation(rgeso));
  out.markdown += "\n" + comparison_markdown(c);
  out.files.merge(comparison_plots(c, cfg));
  out.summary = comparison_summary(c);
}

}  // namespace

CommandOutput compare_output(const Config& cfg, const std::string& config_path,
                             const std::optional<std::string>& methods, const TuneHooks& hooks) {
  if (!cfg.spec) throw ConfigError("/spec", "compare needs a spec (S_i of (66))");
  if (cfg.loop.observer != ObserverType::rgeso)
    throw ConfigError("/observer/type", "compare needs an rgeso observer (the GESOs are built from it)");
  ObserverDesign design;
  std::optional<tuning::Result> tuned;
  tuning::TuningOptions opt = cfg.tuning;
  if (cfg.design) {
    design = cfg.closed_loop_of_design().design();
  } else {
    tuned = tune_config(cfg, opt, {}, hooks);
    if (!tuned->has_design) return tuning_failure_output("compare", config_path, cfg, *tuned, opt);
    design = tuned->design;
  }
  std::optional<std::vector<std::string>> names;
  if (methods) names = workflow::split_methods(*methods);
  const workflow::CompareRun run =
      workflow::run_compare({compare_context(cfg, design, names), cfg.resonance_frequencies(), names});
  const ClosedLoop rgeso(cfg.loop, design);
  CommandOutput out = analysis_output("compare", config_path, cfg, rgeso, run.analysis, run.constraints,
                                      names ? "compare --methods " + *methods : "compare (RGESO)");
  add_compare_outputs(cfg, rgeso, run, names, out);
  if (tuned) {
    out.report["tuning"] = tuning_json(*tuned, opt);
    if (!names) out.markdown += "\n" + tuning_markdown(*tuned);
  }
  out.verdict = run.ok() ? Verdict::ok : Verdict::requirement;
  return out;
}

CommandOutput robust_check_output(const Config& cfg, const std::string& config_path,
                                  const workflow::RobustRunOptions& options) {
  const ClosedLoop loop = cfg.closed_loop_of_design();
  const workflow::RobustRun run = workflow::run_robust(loop, cfg.disturbances, options);
  const LoopAnalysis a = analyse(loop);
  const robust::RobustResult& r = run.result;
  CommandOutput out;
  out.report = report_header("robust-check", config_path);
  out.report["design"] = design_json(loop);
  out.report["closed_loop"] = closed_loop_json(a.poles);
  out.report["margins"] = margins_json(a.margins);
  out.report["margins"]["disk_margin"] = disk_margin_json(a.disk_margin);
  out.report["robust"] = robust_run_json(run);
  out.markdown = "# " + report_title(cfg, config_path, "robust check") + "\n\n" +
                 robust_markdown(r, run.sweep, run.monte_carlo, run.delay);
  const auto samples = robust::value_set_samples(loop, run.ranges, robust::value_set_plot_frequencies(r),
                                                 options.options.error_safety);
  out.files["value_sets.csv"] = value_set_csv(samples);
  out.files["value_sets.svg"] = value_set_svg(
      samples, r.critical_frequency,
      report_title(cfg, config_path, "value sets, variation +-" + format_number(100.0 * r.variation, "%.3g") + " %"));
  out.summary = robust_summary(run.result, run.sweep, run.monte_carlo, run.delay);
  out.verdict = run.ok() ? Verdict::ok : Verdict::requirement;
  return out;
}

namespace {

// The ANF exported beside the controller (the config's anf section read at the
// controller's sample time), and the export's warnings.
void add_anf_and_warnings(const Config& cfg, workflow::ExportRun& run) {
  using implementation::Precision;
  run.warnings = float_warnings(run);
  if (const auto a = cfg.anf_at_sample_time(run.controller.sample_time)) run.anf = implementation::anf_export(*a);
  if (run.anf && run.options.precision == Precision::single_precision &&
      run.anf->method != estimation::Method::cascaded_rpe)
    run.warnings.push_back("the direct ANF (" + estimation::to_string(run.anf->method) +
                           ") in float is not reliable: measured on the VCM's ANF test signal at 5 kHz, its float run "
                           "leaves the double estimates (rlm: NaN; with delta_normalised finite but apart, NaN on "
                           "vcm_simulate.json at 20 kHz); keep precision double for it or use cascaded_rpe "
                           "(docs/implementation.md)");
}

void add_export_files(const Config& cfg, const ClosedLoop& loop, const workflow::ExportRun& run, CommandOutput& out) {
  using namespace implementation;
  const DiscreteController& c = run.controller;
  const GeneratedCode code = generate_code(c, run.options.precision, run.section_form);
  out.files["controller.h"] = code.header;
  out.files["controller.c"] = code.source;
  out.files["controller.m"] = code.octave;
  out.files["controller.json"] = controller_json(c, run.options.precision, run.section_form).dump(2) + "\n";
  out.files["test_vectors.csv"] = test_vectors_csv(test_vectors(c), c.q);
  out.files.merge(sampled_plots(loop, cfg, run));
  if (run.anf) {
    const GeneratedAnf anf = generate_anf_code(*run.anf, run.options.precision);
    out.files["anf.h"] = anf.header;
    out.files["anf.c"] = anf.source;
    out.files["anf.json"] = anf_json(*run.anf, run.options.precision).dump(2) + "\n";
    out.files["anf_vectors.csv"] = anf_vectors_csv(implementation::anf_vectors(*run.anf));
  }
}

}  // namespace

CommandOutput export_output(const Config& cfg, const std::string& config_path,
                            const implementation::ImplementationOptions& options) {
  // The anf section was checked by parse_config (it is resolved again at the controller's sample time).
  const ClosedLoop loop = cfg.closed_loop_of_design();
  workflow::ExportRun run = workflow::run_export(loop, cfg.disturbances, cfg.spec ? &*cfg.spec : nullptr,
                                                 cfg.resonance_frequencies(), options);
  add_anf_and_warnings(cfg, run);
  CommandOutput out;
  out.report = report_header("export", config_path);
  out.report["design"] = design_json(loop);
  out.report["implementation"] = implementation_json(run);
  out.markdown = "# " + report_title(cfg, config_path, "discrete controller export") + "\n\n" + implementation_markdown(run);
  add_export_files(cfg, loop, run, out);
  out.summary = implementation_summary(run);
  out.verdict = run.ok() ? Verdict::ok : Verdict::requirement;
  return out;
}

namespace {

// simulation.controller: bsf.
CommandOutput simulate_bsf(const Config& cfg, const std::string& config_path) {
  const BsfSimulationSetup s = bsf_simulation_setup(cfg);
  const simulation::BsfLoopResult r =
      simulation::simulate_bsf(s.bsf.plant, s.bsf.options, cfg.disturbances, s.options, s.anf);
  CommandOutput out;
  out.report = report_header("simulate", config_path);
  out.report["simulation"] = write_result(bsf_simulation_result(s, r));
  out.markdown = "# " + report_title(cfg, config_path, "Landau's indirect adaptive BSF loop in simulation") + "\n\n" +
                 bsf_simulation_markdown(s, r);
  out.files["simulation.csv"] = bsf_simulation_csv(r);
  out.summary = "simulated " + std::to_string(r.t.size()) + " samples (bsf); adaptive attenuation " +
                format_number(r.adaptive.attenuation_db, "%.2f") + " dB, fixed BSF " +
                format_number(r.fixed.attenuation_db, "%.2f") + " dB, " + std::to_string(r.adaptive.redesigns) +
                " redesigns\n";
  return out;
}

}  // namespace

json simulation_series_json(const simulation::Result& r) {
  json j;
  j["t"] = r.t;
  j["r"] = r.r;
  j["d"] = r.disturbance;
  j["w_true"] = r.true_frequency;
  auto run = [&](const char* name, const simulation::Run& x) {
    j[name] = {{"y", x.y}, {"u", x.u}, {"d_hat", x.disturbance_estimate}, {"residual", x.residual}, {"w", x.frequency}};
  };
  if (r.adaptive) run("adaptive", *r.adaptive);
  if (r.fixed) run("fixed", *r.fixed);
  return j;
}

CommandOutput simulate_output(const Config& cfg, const std::string& config_path,
                              const std::optional<simulation::CampaignOptions>& campaign) {
  if (cfg.simulation && cfg.simulation->controller == simulation::LoopController::bsf) {
    if (campaign) throw ConfigError("/simulation/controller", "--campaign runs the rgeso controller only");
    return simulate_bsf(cfg, config_path);
  }
  const SimulationSetup s = simulation_setup(cfg);
  std::optional<simulation::CampaignResult> camp;
  if (campaign) camp = simulation::campaign(s.loop, s.controller, cfg.disturbances, s.options, s.anf, *campaign);
  const simulation::Result r = simulation::simulate(s.loop, s.controller, cfg.disturbances, s.options, s.anf);
  CommandOutput out;
  out.report = report_header("simulate", config_path);
  out.report["design"] = design_json(s.loop);
  SimulationResult sim = simulation_result(s, r);
  if (camp) sim.campaign = campaign_result(*campaign, *camp);
  out.report["simulation"] = write_result(sim);
  out.markdown = "# " + report_title(cfg, config_path, "the adaptive loop in simulation") + "\n\n" + simulation_markdown(s, r);
  out.files = simulation_plots(r);
  out.files["simulation.csv"] = simulation_csv(r, csv_stride(r));
  if (camp) {
    out.markdown += campaign_markdown(*camp);
    out.files["campaign.csv"] = campaign_csv(*camp);
  }
  out.summary = simulation_summary(r);
  out.data["series"] = simulation_series_json(r);
  return out;
}

CommandOutput bsf_output(const BsfSetup& setup, const std::string& config_path) {
  // YK and direct are one unique minimal solution: they agree to rounding times the
  // conditioning of the two Sylvester systems; more than this is reported as a failure.
  constexpr double kAgreement = 1e-6;
  const bsf::Design d = design_of(setup);
  const bsf::Analysis a = bsf::analyse(d, d.direct);
  CommandOutput out;
  out.report = report_header("bsf", config_path);
  out.report["bsf"] = bsf_json(d, a);
  const std::string title = (setup.name.empty() ? config_path : setup.name) + ": band-stop-filter design";
  out.markdown = bsf_markdown(title, d, a);
  out.files = bsf_plots(d, a);
  out.summary = bsf_summary(d, a);
  double scale = 0.0;
  for (const Polynomial* p : {&d.direct.r, &d.direct.s})
    for (double c : p->coefficients()) scale = std::max(scale, std::abs(c));
  const bool agree = d.yk_direct_difference <= kAgreement * scale;
  out.verdict = a.poles.stable && agree ? Verdict::ok : Verdict::requirement;
  return out;
}

CommandOutput dob_output(const DobConfig& cfg, const std::string& config_path) {
  DobOutcome r;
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
  CommandOutput out;
  out.report = report_header("dob", config_path);
  out.report["dob"] = dob_json(r);
  out.markdown = dob_markdown((cfg.name.empty() ? config_path : cfg.name) + ": low-order DOB", r);
  out.files = dob_files(r);
  out.summary = dob_summary(r);
  bool ok = !r.loop || r.loop->stable;
  if (r.simulation)
    for (const auto& run : r.simulation->runs)
      if (run.method == dob::Method::prop && !run.stable) ok = false;
  out.verdict = ok ? Verdict::ok : Verdict::requirement;
  return out;
}

json table_point_output(const TablePlan& plan, const std::vector<PointConfig>& configs, std::size_t index,
                        const std::string& config_path, bool single_threaded_robust) {
  try {
    table::PointProblem p = point_problem(plan, configs[index]);
    if (single_threaded_robust) p.robust.jobs = 1;  // J workers already use the cores; results do not depend on it
    return point_report(plan, index, config_path, configs[index], table::evaluate_point(p));
  } catch (const std::exception& e) {
    return point_error_report(plan, index, config_path, e.what());
  }
}

}  // namespace rgeso::io
