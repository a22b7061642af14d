// The export's and simulate's report keys, declared once (io/implementation_report.h,
// io/simulation_report.h) and written through io/result_fields.h: the keys a report
// leaves out or writes as null when a part did not run (a.when and a(...) on optional sections), the
// figures the builders derive, and the read-back. The shipped configs' reports are the
// same as before the declarations (tests/tools/report_snapshot.sh); these cases cover the
// parts the shipped configs do not reach (precision float, a failed --fs auto search, a
// run without the ANF or without the fixed run, the campaign's empty distributions).
#include <gtest/gtest.h>

#include <cmath>

#include "io/implementation_report.h"
#include "io/simulation_report.h"

namespace rgeso::io {
namespace {

bool has_row(const std::vector<ResultKeyRow>& rows, const std::string& key) {
  for (const ResultKeyRow& r : rows)
    if (r.key == key) return true;
  return false;
}

// An export with the parts set by hand: the builder's derived keys against their
// definitions (delay (K + f) T, the search's highest tried = its rate, the dB of the
// peaks, 1/||S||).
workflow::ExportRun hand_export() {
  workflow::ExportRun f;
  f.options.sampling_frequency_hz = 10000.0;
  f.controller.sample_time = 1e-4;
  f.controller.delay_samples = 2;
  f.controller.delay_fraction = 0.5;
  f.sampled.analysis.gdy_peak = {0.01, 300.0};
  f.sampled.analysis.sensitivity_peak = {2.0, 5000.0};
  f.continuous.gdy_peak = {0.1, 250.0};
  f.continuous.sensitivity_peak = {1.25, 4000.0};
  f.sampled.poles = {{0.5, 0.25}};
  f.sampled.spectral_radius = std::abs(cplx(0.5, 0.25));
  f.sampled.analysis.poles.spectral_abscissa = std::log(f.sampled.spectral_radius) / 1e-4;
  return f;
}

TEST(ImplementationResult, DerivedKeysAndTheAbsentParts) {
  const json j = implementation_json(hand_export());
  EXPECT_DOUBLE_EQ(j["delay_s"].get<double>(), 2.5e-4);
  EXPECT_DOUBLE_EQ(j["gdy_peak_db"].get<double>(), -40.0);
  EXPECT_DOUBLE_EQ(j["gdy_peak_frequency"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(j["modulus_margin"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["continuous"]["gdy_peak_db"].get<double>(), -20.0);
  EXPECT_DOUBLE_EQ(j["continuous"]["modulus_margin"].get<double>(), 0.8);
  EXPECT_EQ(j["closed_loop"]["poles"], json::array({json::array({0.5, 0.25})}));
  EXPECT_DOUBLE_EQ(j["closed_loop"]["spectral_abscissa_equivalent"].get<double>(),
                   std::log(std::hypot(0.5, 0.25)) / 1e-4);
  EXPECT_TRUE(j["continuous_rule_sampling_frequency_hz"].is_null());  // no gain crossing
  EXPECT_EQ(j["method"], "tustin");
  EXPECT_EQ(j["precision"], "double");
  // Without --fs auto, precision float or an anf section their keys are left out.
  for (const char* k : {"minimum_sampling_frequency_hz", "search", "rounded", "anf"}) EXPECT_FALSE(j.contains(k)) << k;
}

TEST(ImplementationResult, FailedSearchRoundedLoopAndAnf) {
  workflow::ExportRun f = hand_export();
  f.search = implementation::SearchResult{false, 2e5, 0.0, 210.0, 73};
  f.rounded = f.sampled;
  f.rounded_degradation.failed = {"stable"};
  f.shifts = {{1, 400.0, 400.01, 400.05}};
  implementation::AnfExport anf;
  anf.method = estimation::Method::cascaded_rpe;
  anf.options.sample_time = 1e-4;
  anf.omega_initial = {200.0, 400.0};
  f.anf = anf;
  const json j = implementation_json(f);
  EXPECT_TRUE(j.contains("minimum_sampling_frequency_hz"));
  EXPECT_TRUE(j["minimum_sampling_frequency_hz"].is_null());  // none found: null, not absent
  EXPECT_EQ(j["search"], json({{"found", false},
                               {"lower_bound_hz", 210.0},
                               {"highest_tried_hz", 2e5},
                               {"highest_failing_hz", 0.0},
                               {"evaluations", 73}}));
  EXPECT_EQ(j["rounded"]["requirements_failed"], json::array({"stable"}));
  EXPECT_EQ(j["rounded"]["section_centres"],
            json::array({{{"index", 1}, {"omega", 400.0}, {"centre_double", 400.01}, {"centre_float", 400.05}}}));
  EXPECT_EQ(j["rounded"]["closed_loop"], j["closed_loop"]);  // the same analysis given
  EXPECT_EQ(j["anf"]["method"], "cascaded_rpe");
  EXPECT_EQ(j["anf"]["notches"], 2);
  EXPECT_EQ(j["anf"]["files"], json::array({"anf.h", "anf.c", "anf.json", "anf_vectors.csv"}));

  f.search->found = true;
  f.search->sampling_frequency_hz = 4928.0;
  EXPECT_DOUBLE_EQ(implementation_json(f)["minimum_sampling_frequency_hz"].get<double>(), 4928.0);
}

TEST(ImplementationResult, ReadsBackWhatItWrote) {
  workflow::ExportRun f = hand_export();
  f.search = implementation::SearchResult{true, 4928.0, 4913.0, 210.0, 39};
  const json j = implementation_json(f);
  ImplementationResult back;
  read_result(j, "/implementation", back);
  ASSERT_TRUE(back.run.search.has_value());
  EXPECT_EQ(back.run.search->evaluations, 39);
  EXPECT_FALSE(back.rounded.has_value());  // absent key: left empty
  EXPECT_EQ(write_result(back), j);
}

SimulationResult hand_simulation(bool adaptive) {
  SimulationResult s;
  s.samples = 100;
  SimulationDisturbanceResult d{200.0, 1.0, {}, {}, {}};
  if (adaptive) {
    d.settling_time_s = std::optional<double>();  // adaptive but not settled: null
    d.final_estimate = 201.0;
    d.changes = std::vector<simulation::ChangeFigures>{{{1.0, 1.0, 180.0, 200.0, simulation::ChangeKind::step}, false, {}, {}, {}}};
    s.adaptive = SimulationRunResult{1e-3, -60.0, 0.5, 7, {201.0}, std::vector<std::optional<double>>{std::nullopt}};
    s.settled_before_window = false;
  }
  s.disturbances = {d};
  s.fixed = SimulationRunResult{2e-3, -54.0, 0.4, 0, {180.0}, {}};
  return s;
}

TEST(SimulationResult, RunsThatDidNotRunAreNullAndTheirKeysAbsent) {
  const json j = write_result(hand_simulation(false));
  EXPECT_TRUE(j["adaptive"].is_null());
  EXPECT_TRUE(j["settled_before_window"].is_null());
  EXPECT_TRUE(j["residual_ratio"].is_null());
  EXPECT_FALSE(j.contains("campaign"));
  EXPECT_EQ(j["disturbances"][0], json({{"final_true_frequency", 200.0}, {"change_time_s", 1.0}}));
  EXPECT_FALSE(j["fixed"].contains("settling_time_s"));
  EXPECT_EQ(j["fixed"]["set_frequency_calls"], 0);
  EXPECT_EQ(j["controller"], "rgeso");
}

TEST(SimulationResult, AdaptiveRunKeysAndReadBack) {
  const json j = write_result(hand_simulation(true));
  const json& d = j["disturbances"][0];
  EXPECT_TRUE(d.contains("settling_time_s"));
  EXPECT_TRUE(d["settling_time_s"].is_null());
  EXPECT_EQ(d["final_estimate"], 201.0);
  EXPECT_EQ(d["changes"][0]["kind"], "step");
  EXPECT_TRUE(d["changes"][0]["max_lag"].is_null());
  EXPECT_EQ(j["adaptive"]["settling_time_s"], json::array({nullptr}));
  EXPECT_EQ(j["settled_before_window"], false);
  SimulationResult back;
  read_result(j, "/simulation", back);
  ASSERT_TRUE(back.adaptive.has_value());
  ASSERT_TRUE(back.disturbances[0].changes.has_value());
  EXPECT_EQ(back.disturbances[0].changes->front().change.kind, simulation::ChangeKind::step);
  // The reader takes null as an empty optional, so a key that is null when present
  // ("number or null (or absent)") reads back as absent; everything else is the same.
  json expected = j;
  expected["disturbances"][0].erase("settling_time_s");
  EXPECT_EQ(write_result(back), expected);
}

// Oracle: an empty distribution has no min/median/p90/max (null), a full one its own.
TEST(SimulationResult, CampaignDistributions) {
  simulation::CampaignOptions o;
  simulation::CampaignResult r;
  simulation::CampaignLevel l;
  l.noise_std = 1e-5;
  l.runs = 2;
  l.settled = 1;
  l.step_settling_s = {1, 0.08, 0.08, 0.08, 0.08};
  r.levels = {l};
  const json c = write_result(campaign_result(o, r));
  EXPECT_EQ(c["runs_per_level"], o.runs);
  EXPECT_EQ(c["seed"], o.seed);
  const json& lv = c["levels"][0];
  EXPECT_EQ(lv["step_settling_s"], json({{"count", 1}, {"min", 0.08}, {"median", 0.08}, {"p90", 0.08}, {"max", 0.08}}));
  EXPECT_EQ(lv["ramp_max_lag"],
            json({{"count", 0}, {"min", nullptr}, {"median", nullptr}, {"p90", nullptr}, {"max", nullptr}}));
  SimulationResult s = hand_simulation(true);
  s.campaign = campaign_result(o, r);
  EXPECT_EQ(write_result(s)["campaign"], c);
}

// Landau's loop: f_s = 1/T, the window ends at the last sample, and settled before the
// window only when every change settled before its start.
TEST(BsfSimulationResult, SettledBeforeTheWindow) {
  BsfSimulationSetup s;
  s.options.duration_s = 2.0;
  simulation::BsfLoopResult r;
  r.sample_time = 1e-3;
  r.t = {0.0, 1.0, 2.0};
  r.window_start = 1.0;
  r.true_frequency = {{200.0, 200.0, 215.0}};
  r.adaptive.final_frequency = {214.9};
  r.adaptive.redesigns = 3;
  simulation::ChangeFigures c;
  c.change.time_s = 0.5;
  c.settled = true;
  c.settling_time_s = 0.4;
  r.changes = {{c}};
  json j = write_result(bsf_simulation_result(s, r));
  EXPECT_DOUBLE_EQ(j["sampling_frequency_hz"].get<double>(), 1000.0);
  EXPECT_EQ(j["window"], json({{"start_s", 1.0}, {"end_s", 2.0}}));
  EXPECT_EQ(j["samples"], 3);
  EXPECT_EQ(j["settled_before_window"], true);  // 0.5 + 0.4 <= 1.0
  EXPECT_EQ(j["adaptive"]["redesigns"], 3);
  EXPECT_FALSE(j["fixed"].contains("redesigns"));
  EXPECT_EQ(j["disturbances"][0]["final_estimate"], 214.9);
  r.changes[0][0].settling_time_s = 0.6;  // 0.5 + 0.6 > 1.0
  EXPECT_EQ(write_result(bsf_simulation_result(s, r))["settled_before_window"], false);
}

// The generated tables list the nested keys of the optional parts too.
TEST(ReportResults, DocsRowsIncludeTheOptionalParts) {
  const auto im = result_keys<ImplementationResult>("implementation");
  for (const char* k : {"implementation.search.found", "implementation.rounded.section_centres[i].centre_float",
                        "implementation.anf.files", "implementation.minimum_sampling_frequency_hz"})
    EXPECT_TRUE(has_row(im, k)) << k;
  const auto sim = result_keys<SimulationResult>("simulation");
  for (const char* k : {"simulation.adaptive.rms_residual", "simulation.disturbances[i].changes[i].kind",
                        "simulation.campaign.levels[i].ramp_max_lag.p90"})
    EXPECT_TRUE(has_row(sim, k)) << k;
}

}  // namespace
}  // namespace rgeso::io
