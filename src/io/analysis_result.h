// The analysis report of margins, tune, compare and the table's points, declared once
// (io/result_fields.h): `design`, `closed_loop`, `margins` (with the modulus and disk
// margins), `hinf`, `warnings`, `constraints`, `spec_met`. report.json is written from
// these declarations, the table reads its point reports back through them, and the
// report-key table of docs/report.md is generated from them (checked by io_tests).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lti/frequency_response.h"
#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"

namespace rgeso::io {

struct DesignResult {
  ObserverType observer = ObserverType::rgeso;
  double omega_o = 0.0;
  std::vector<double> zeta_n, zeta_d, resonance_frequencies, resonant_peak_db, controller_gains, observer_gains;
  StateFeedback state_feedback = StateFeedback::measured;
  ReferencePath reference = ReferencePath::derivatives;
  int plant_states = 0, disturbance_states = 0;

  template <class A>
  void visit(A& a) {
    a("observer", observer, "geso or rgeso");
    a("omega_o", omega_o, "w_o, the observer's bandwidth", "rad/s");
    a("zeta_n", zeta_n, "zeta_n of (7), one per resonance", "rad/s");
    a("zeta_d", zeta_d, "zeta_d of (7), one per resonance", "rad/s");
    a("resonance_frequencies", resonance_frequencies, "w_i of the resonances", "rad/s");
    a("resonant_peak_db", resonant_peak_db, "20 log10 k_ir, k_ir = zeta_n / zeta_d of (8)", "dB");
    a("controller_gains", controller_gains, "k_1..k_n of (19)");
    a("observer_gains", observer_gains, "l_1..l_{n_o+m}");
    a("state_feedback", state_feedback, "where (19) takes x_hat from (docs/model.md)");
    a("reference", reference, "the reference path (docs/model.md)");
    a("plant_states", plant_states, "n_o");
    a("disturbance_states", disturbance_states, "m");
  }
};
DesignResult design_result(const ClosedLoop& loop);

// margins: the crossings and margins of L = C_F G_p (Margins), the modulus margin and the
// disk margin.
struct MarginsResult {
  Margins margins;
  double modulus_margin = 0.0, sensitivity_peak_db = 0.0, sensitivity_peak_frequency = 0.0;
  DiskMargin disk_margin;

  template <class A>
  void visit(A& a) {
    a.flatten(margins);
    a("modulus_margin", modulus_margin, "min|1 + L(jw)| = 1/||S||_inf, S = 1/(1 + L) at the plant input");
    a("sensitivity_peak_db", sensitivity_peak_db, "||S||_inf", "dB");
    a("sensitivity_peak_frequency", sensitivity_peak_frequency, "where |S| peaks (null: the limit at infinity)", "rad/s");
    a.section("disk_margin", disk_margin, "the symmetric disk margin (docs/margins.md)");
  }
};

struct HinfResult {
  double gdy_peak_db = 0.0, frequency = 0.0;
  template <class A>
  void visit(A& a) {
    a("gdy_peak_db", gdy_peak_db, "||G_d^y||_inf", "dB");
    a("frequency", frequency, "where it peaks (null: the limit at infinity)", "rad/s");
  }
};

// One constraint of (52) or goal of the spec (docs/tuning.md, "Goals").
struct ConstraintResult {
  ConstraintKind name = ConstraintKind::attenuation;
  std::optional<int> index;
  std::optional<double> frequency;
  std::optional<double> value_db, limit_db, value, limit;
  bool satisfied = false, active = false;
  double violation = 0.0;

  template <class A>
  void visit(A& a) {
    a("name", name, "attenuation, band_low, band_high, hinf, omega_min, stability; phase_margin, gain_margin, "
                    "modulus_margin, delay_margin, disk_margin, robust");
    a.when("index", index, "the disturbance, 0-based (per-disturbance constraints)");
    a.when("frequency", frequency, "where it is evaluated (constraints at a frequency)", "rad/s");
    a.when("value_db", value_db, "the value of a gain constraint (null when infinite)", "dB");
    a.when("limit_db", limit_db, "its limit", "dB");
    a.when("value", value, "the value of the other constraints (null when infinite, e.g. no phase crossing)");
    a.when("limit", limit, "its limit");
    a("satisfied", satisfied, "value within the limit");
    a("active", active, "at its limit at the solution");
    a("violation", violation, "how far past the limit (0 when satisfied)");
  }
};
std::vector<ConstraintResult> constraint_results(const std::vector<ConstraintValue>& cs);

struct AnalysisResult {
  DesignResult design;
  ClosedLoopPoles closed_loop;
  MarginsResult margins;
  HinfResult hinf;
  std::vector<std::string> warnings;
  std::vector<ConstraintResult> constraints;
  bool spec_met = false;

  template <class A>
  void visit(A& a) {
    a.section("design", design, "the analysed design");
    a.section("closed_loop", closed_loop, "the closed loop's poles");
    a.section("margins", margins, "margins at the plant input (docs/margins.md)");
    a.section("hinf", hinf, "the peak of the input-disturbance response G_d^y");
    a("warnings", warnings, "loop-shaping rules of thumb the design breaks (informative, not requirements)");
    a.list("constraints", constraints, "one per constraint of (52) and goal of the spec");
    a("spec_met", spec_met, "every constraint satisfied");
  }
};
AnalysisResult analysis_result(const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& cs);

}  // namespace rgeso::io
