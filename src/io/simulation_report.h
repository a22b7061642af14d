// The report of `rgeso-tune simulate` (docs/report.md, key `simulation`;
// docs/implementation.md, "The adaptive loop in simulation"): report.json keys, Markdown,
// the stdout summary, simulation.csv and the SVG plots (the paper's Figs. 9-11).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "io/command_setup.h"
#include "io/result_fields.h"
#include "simulation/bsf_loop.h"
#include "simulation/campaign.h"
#include "simulation/simulate.h"

namespace rgeso::io {

// The report key "simulation", declared once (io/result_fields.h): the rgeso loop's
// (SimulationResult, with the campaign) and Landau's BSF loop's (BsfSimulationResult);
// their key tables are generated into docs/implementation.md.

struct WindowResult {
  double start_s = 0.0, end_s = 0.0;

  template <class A>
  void visit(A& a) {
    a("start_s", start_s, "start of the attenuation window", "s");
    a("end_s", end_s, "its end (the end of the run)", "s");
  }
};

struct SimulationAnfResult {
  bool enabled = false;
  estimation::Method method = estimation::Method::rlm;
  bool supervision = false;
  std::optional<double> sample_time;

  template <class A>
  void visit(A& a) {
    a("enabled", enabled, "the ANF estimates the frequencies and the sections are retuned");
    a("method", method, "the estimator: rlm, sgn or cascaded_rpe (docs/anf.md)");
    a("supervision", supervision, "the estimates are clamped into the disturbances' [min, max] (46)");
    a("sample_time", sample_time, "the ANF's dT, a multiple of T (null when the ANF is off)", "s");
  }
};

struct SimulationDisturbanceResult {
  double final_true_frequency = 0.0, change_time_s = 0.0;
  std::optional<std::optional<double>> settling_time_s;
  std::optional<double> final_estimate;
  std::optional<std::vector<simulation::ChangeFigures>> changes;

  template <class A>
  void visit(A& a) {
    a("final_true_frequency", final_true_frequency, "the true w_i at the end", "rad/s");
    a("change_time_s", change_time_s, "the last change of w_i", "s");
    a.when("settling_time_s", settling_time_s,
           "adaptive run: from the last change until the frequency in use stays within the settling band (null: not "
           "settled)",
           "s");
    a.when("final_estimate", final_estimate, "adaptive run: the frequency in use at the end", "rad/s");
    a.when("changes", changes, "adaptive run: every change of w_i and how the run followed it");
  }
};

// One run of the loop: adaptive (with the ANF) or fixed (the design's frequencies).
struct SimulationRunResult {
  double rms_residual = 0.0, attenuation_db = 0.0, max_abs_u = 0.0;
  std::size_t set_frequency_calls = 0;
  std::vector<double> final_frequencies;
  std::optional<std::vector<std::optional<double>>> settling_time_s;

  template <class A>
  void visit(A& a) {
    a("rms_residual", rms_residual, "RMS of the residual y - y_r over the window (y_r: the response to r alone)", "y");
    a("attenuation_db", attenuation_db, "20 log10(RMS residual / RMS d) over the window", "dB");
    a("max_abs_u", max_abs_u, "max |u| over the run", "u");
    a("set_frequency_calls", set_frequency_calls, "retunes of the sections");
    a("final_frequencies", final_frequencies, "the frequencies in use at the end", "rad/s");
    a.when("settling_time_s", settling_time_s, "adaptive run: per disturbance, as disturbances[i].settling_time_s",
           "s");
  }
};

// simulate --campaign: seeded random steps and ramps per noise level (the campaign's
// options, then its levels: simulation::CampaignLevel).
struct CampaignSummaryResult {
  simulation::CampaignOptions options;
  std::vector<simulation::CampaignLevel> levels;

  template <class A>
  void visit(A& a) {
    a("runs_per_level", options.runs, "random patterns per noise level");
    a("seed", options.seed, "the pattern generator's seed");
    a("step_fraction", options.step_fraction, "|to - from| at most this fraction of the nominal frequency");
    a("ramp_rate", options.ramp_rate, "the ramps' slope", "rad/s per s");
    a("hold_s", options.hold_s, "time before the change and after it ends", "s");
    a.list("levels", levels, "one per noise level");
  }
};
CampaignSummaryResult campaign_result(const simulation::CampaignOptions& o, const simulation::CampaignResult& r);

struct SimulationResult {
  simulation::LoopController controller = simulation::LoopController::rgeso;
  double sampling_frequency_hz = 0.0;
  implementation::DiscretisationMethod method = implementation::DiscretisationMethod::tustin;
  int delay_samples = 0;
  implementation::Compensation compensation = implementation::Compensation::none;
  double duration_s = 0.0;
  std::size_t samples = 0;
  simulation::PlantMode plant = simulation::PlantMode::zoh;
  int substeps = 1;
  SimulationAnfResult anf;
  double settling_tolerance = 0.0;
  WindowResult window;
  double rms_disturbance = 0.0;
  std::vector<SimulationDisturbanceResult> disturbances;
  std::optional<SimulationRunResult> adaptive, fixed;
  std::optional<double> residual_ratio, residual_ratio_db;
  std::optional<bool> settled_before_window;
  std::optional<CampaignSummaryResult> campaign;

  template <class A>
  void visit(A& a) {
    a("controller", controller, "rgeso: the discrete controller of the implementation section");
    a("sampling_frequency_hz", sampling_frequency_hz, "f_s = 1/T", "Hz");
    a("method", method, "the discretisation: tustin or zoh");
    a("delay_samples", delay_samples, "K, the computation delay's whole samples");
    a("compensation", compensation, "none or predictor (docs/implementation.md)");
    a("duration_s", duration_s, "simulated time", "s");
    a("samples", samples, "controller samples simulated");
    a("plant", plant, "zoh (exact ZOH at T) or continuous (sub-steps)");
    a("substeps", substeps, "plant sub-steps per sample (1 for zoh)");
    a.section("anf", anf, "the ANF of estimation");
    a("settling_tolerance", settling_tolerance, "the settling band: |w_in_use - w| <= tolerance w");
    a.section("window", window, "the attenuation window");
    a("rms_disturbance", rms_disturbance, "RMS of d at the plant input over the window");
    a.list("disturbances", disturbances, "one per disturbance of the config");
    a("adaptive", adaptive, "the run with the ANF (null when not run)");
    a("fixed", fixed, "the run at the design's frequencies throughout (null when not run)");
    a("residual_ratio", residual_ratio, "RMS residual adaptive / fixed (null unless both ran)");
    a("residual_ratio_db", residual_ratio_db, "20 log10 of it", "dB");
    a("settled_before_window", settled_before_window,
      "every estimate settled before the window and every change settled (null without the adaptive run)");
    a.when("campaign", campaign, "the tracking campaign (with --campaign)");
  }
};
// Without the campaign (commands add it).
SimulationResult simulation_result(const SimulationSetup& s, const simulation::Result& r);
std::string simulation_markdown(const SimulationSetup& s, const simulation::Result& r);
std::string simulation_summary(const simulation::Result& r);

// simulation.csv: t, r, d, then per run (adaptive, fixed) y, u, d_hat, residual and per
// disturbance the true frequency and the frequency in use; every `every`-th sample.
std::string simulation_csv(const simulation::Result& r, std::size_t every);

// The tracking campaign (simulate --campaign; report key simulation.campaign:
// campaign_result above): its Markdown section and campaign.csv (one row per run).
std::string campaign_markdown(const simulation::CampaignResult& r);
std::string campaign_csv(const simulation::CampaignResult& r);

// simulation.controller: bsf: the report key simulation, its Markdown and simulation.csv
// (t, d, w_true_i, y/u of both runs, w_adaptive_i).
struct BsfAnfResult {
  estimation::Method method = estimation::Method::rlm;
  bool supervision = false;
  double sample_time = 0.0;
  simulation::BsfRedesign redesign = simulation::BsfRedesign::adaptive;
  double redesign_threshold = 0.0;

  template <class A>
  void visit(A& a) {
    a("method", method, "the estimator: rlm, sgn or cascaded_rpe (docs/anf.md)");
    a("supervision", supervision, "the estimates are clamped into the disturbances' [min, max] (46)");
    a("sample_time", sample_time, "its sample time, the plant's", "s");
    a("redesign", redesign, "when the YK redesign runs: adaptive or self_tuning");
    a("redesign_threshold", redesign_threshold, "self_tuning: the relative move of an estimate that redesigns");
  }
};

struct BsfDisturbanceResult {
  double final_true_frequency = 0.0, final_estimate = 0.0;
  std::vector<simulation::ChangeFigures> changes;

  template <class A>
  void visit(A& a) {
    a("final_true_frequency", final_true_frequency, "the true w_i at the end", "rad/s");
    a("final_estimate", final_estimate, "the BSF frequency in use at the end", "rad/s");
    a.list("changes", changes, "every change of w_i and how the adaptive run followed it");
  }
};

struct BsfRunResult {
  double attenuation_db = 0.0;
  std::vector<double> final_frequencies;
  std::optional<std::size_t> redesigns;
  std::optional<double> redesign_time_us;

  template <class A>
  void visit(A& a) {
    a("attenuation_db", attenuation_db, "as attenuation_definition, over the window", "dB");
    a("final_frequencies", final_frequencies, "the BSF frequencies in use at the end", "rad/s");
    a.when("redesigns", redesigns, "adaptive run: YK redesigns");
    a.when("redesign_time_us", redesign_time_us, "adaptive run: mean wall time of one YK redesign", "us");
  }
};

struct BsfSimulationResult {
  simulation::LoopController controller = simulation::LoopController::bsf;
  double sampling_frequency_hz = 0.0, duration_s = 0.0;
  std::size_t samples = 0;
  BsfAnfResult anf;
  double settling_tolerance = 0.0;
  WindowResult window;
  std::string attenuation_definition;
  std::vector<BsfDisturbanceResult> disturbances;
  BsfRunResult adaptive, fixed;
  bool settled_before_window = false;

  template <class A>
  void visit(A& a) {
    a("controller", controller, "bsf: Landau's indirect adaptive BSF loop on the bsf section's design");
    a("sampling_frequency_hz", sampling_frequency_hz, "the plant's f_s", "Hz");
    a("duration_s", duration_s, "simulated time", "s");
    a("samples", samples, "samples simulated");
    a.section("anf", anf, "the ANF and the redesign");
    a("settling_tolerance", settling_tolerance, "the settling band: |w_in_use - w| <= tolerance w");
    a.section("window", window, "the attenuation window");
    a("attenuation_definition", attenuation_definition, "how attenuation_db is computed");
    a.list("disturbances", disturbances, "one per disturbance of the config");
    a.section("adaptive", adaptive, "the run with the ANF and the YK redesign");
    a.section("fixed", fixed, "the BSF at the config's frequencies throughout");
    a("settled_before_window", settled_before_window, "every change settled before the window");
  }
};
BsfSimulationResult bsf_simulation_result(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r);
std::string bsf_simulation_markdown(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r);
std::string bsf_simulation_csv(const simulation::BsfLoopResult& r);

// The rows of simulation.csv: every sample up to kCsvRows rows, else every k-th.
inline constexpr std::size_t kCsvRows = 20001;
std::size_t csv_stride(const simulation::Result& r);

// sim_output.svg (y), sim_input.svg (u), sim_frequencies.svg (in use against true),
// sim_residual.svg, sim_disturbance.svg (d and the estimate d_hat).
std::map<std::string, std::string> simulation_plots(const simulation::Result& r);

}  // namespace rgeso::io
