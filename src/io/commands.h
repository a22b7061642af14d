// The runs of the commands on a parsed config, each as one function that returns what
// the command writes: report.json, report.md, the other files and the stdout summary,
// with the verdict the exit code comes from. The CLI (apps/rgeso-tune) writes them; the
// Python module (apps/python) returns the report; both call these functions, so a
// report is built in one place. The flags of the CLI become the typed options the
// functions take. Strings and JSON only: no files, no argv.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "implementation/options.h"
#include "io/bsf_config.h"
#include "io/config.h"
#include "io/dob_config.h"
#include "io/command_setup.h"
#include "robust/robust_check.h"
#include "simulation/campaign.h"
#include "tuning/tune.h"
#include "workflow/robust_run.h"

namespace rgeso::io {

// What a run concluded (the CLI's exit codes 0, 1 and 3, docs/report.md).
enum class Verdict {
  ok,           // every requirement holds
  requirement,  // the design fails a requirement (infeasible, unstable, not robust, ...)
  failure,      // the solvers produced no design (a report says why)
};

struct CommandOutput {
  json report;                               // report.json
  std::string markdown;                      // report.md ("" = none)
  std::map<std::string, std::string> files;  // other files (name -> contents)
  std::string summary;                       // the text for people (stdout)
  Verdict verdict = Verdict::ok;
  // Data beside the report for front ends that return arrays (the Python module):
  // `responses` of margins and tune (frequency_response_json), `series` of simulate
  // (simulation_series_json). Not written by the CLI.
  json data = json::object();
};

// "<config name, or the config path without one>: <what>" (the title of report.md).
std::string report_title(const Config& cfg, const std::string& config_path, const std::string& what);

// The analysis outputs of margins, tune and compare: the analysis report keys, report.md
// titled report_title(cfg, config_path, what), the Bode plots and the summary.
CommandOutput analysis_output(const std::string& command, const std::string& config_path, const Config& cfg,
                              const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& cs,
                              const std::string& what);

// G_d^y, G_r^y, G_n^u and L on the analysis grid: frequency (rad/s) and per response
// <name>_db and <name>_deg (gdy, gry, gnu, loop).
json frequency_response_json(const ClosedLoop& loop, const LoopAnalysis& a);

// `margins`: the analysis of the config's design (ConfigError at /design without one).
CommandOutput margins_output(const Config& cfg, const std::string& config_path);

// What a tune run reports on the way and how it can be ended early.
struct TuneHooks {
  std::function<void(const tuning::Progress&)> progress;  // the global phase's progress (may be empty)
  std::function<void(const tuning::Result&)> tuned;       // after each run of the tuner (may be empty)
  std::function<bool()> stop;                             // tuning::TuningOptions::stop (may be empty)
};

// The tuner on the config's spec (ConfigError at /spec without one), started from the
// config's design when it has one; robust_options: those of the robust goal's
// certificate (spec.robust_variation). Sets opt.progress and opt.stop from the hooks.
tuning::Result tune_config(const Config& cfg, tuning::TuningOptions& opt, const robust::RobustOptions& robust_options,
                           const TuneHooks& hooks);

// The report of a tuner run that produced no design (verdict failure; requirement when
// the time budget ended first).
CommandOutput tuning_failure_output(const std::string& command, const std::string& config_path, const Config& cfg,
                                    const tuning::Result& r, const tuning::TuningOptions& opt);

// `compare` (docs/tuning.md "Comparison", docs/compare.md): the RGESO of the config's
// design (or, without one, the tuned design) against GESO_1..4 of (62), or with `methods`
// ("rgeso,geso,bsf,dob") one method-neutral row per method. ConfigError at /spec without
// a spec, at /observer/type for a geso, at /bsf or /dob for a method without its section.
CommandOutput compare_output(const Config& cfg, const std::string& config_path,
                             const std::optional<std::string>& methods, const TuneHooks& hooks = {});

// `tune` (docs/tuning.md): solve (52), re-check, margins, robust check of the result; with
// a sampling frequency (fs: "HZ" or "auto" as the --fs flag, or the implementation
// section's sampling_frequency_hz) on the sampled-data loop (docs/digital.md).
CommandOutput tune_output(const Config& cfg, const std::string& config_path, const std::string& fs,
                          const TuneHooks& hooks = {});

// `robust-check` (docs/robust.md) with the options given (the config's robust section
// with the CLI's flags laid over it).
CommandOutput robust_check_output(const Config& cfg, const std::string& config_path,
                                  const workflow::RobustRunOptions& options);

// `export` (docs/implementation.md) with the implementation options given (the config's
// section with the CLI's flags laid over it, validated).
CommandOutput export_output(const Config& cfg, const std::string& config_path,
                            const implementation::ImplementationOptions& options);

// `simulate` (docs/implementation.md): the rgeso loop, or Landau's BSF loop with
// simulation.controller bsf; campaign: the tracking campaign too (rgeso only).
CommandOutput simulate_output(const Config& cfg, const std::string& config_path,
                              const std::optional<simulation::CampaignOptions>& campaign);

// The time series of a simulation (every sample): t, r, d, w_true (one row per
// disturbance) and per run (adaptive, fixed) y, u, d_hat, residual, w (one row per
// resonance).
json simulation_series_json(const simulation::Result& r);

// `bsf` (docs/bsf.md).
CommandOutput bsf_output(const BsfSetup& setup, const std::string& config_path);

// `dob` (docs/dob.md).
CommandOutput dob_output(const DobConfig& cfg, const std::string& config_path);

// The report of table point `index` (DIR/points/<index>.json, docs/batch.md): the point
// evaluated, or, when its evaluation threw, the error report. single_threaded_robust:
// the robust check on one thread (the results do not depend on it).
json table_point_output(const TablePlan& plan, const std::vector<PointConfig>& configs, std::size_t index,
                        const std::string& config_path, bool single_threaded_robust);

}  // namespace rgeso::io
