// The report of `rgeso-tune dob` (docs/dob.md, docs/report.md): the report key "dob"
// (the design, the b / b_hat interval, the loop analysis and the simulation when the
// config asks for them), the Markdown, the stdout summary and the extra files (the
// simulated traces as CSV, theta(t) of Figs 4 and 6 and G_d^y as SVG, io/plots.h).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dob/design.h"
#include "dob/loop_analysis.h"
#include "dob/robustness.h"
#include "dob/time_response.h"
#include "io/json_reader.h"
#include "io/matrix_rows.h"
#include "lti/frequency_response.h"

namespace rgeso::io {

struct DobOutcome {
  dob::DobDesign design;
  std::optional<dob::BRatioRange> b_ratio;  // null when Section 3.2 does not apply:
  std::string b_ratio_reason;               // why
  std::optional<dob::DobLoopAnalysis> loop;
  std::optional<dob::TimeResponse> simulation;
  double disturbance_start = 0.0;
  double reference = 0.0;
};

// The report key "dob", declared once (io/result_fields.h). Matrices are lists of rows
// (io/matrix_rows.h).

// The harmonic model with its matrices as rows.
struct DobModelResult {
  dob::HarmonicModel model;
  MatrixRows A_delta, B_delta;
  template <class A>
  void visit(A& a) {
    a.flatten(model);
    a("A_delta", A_delta, "A_delta of (7a), p x p");
    a("B_delta", B_delta, "B_delta of (7a), p x 1");
  }
};

// The nominal gains with K as rows.
struct DobControllerGainsResult {
  dob::NominalGains gains;
  MatrixRows K;
  template <class A>
  void visit(A& a) {
    a("K", K, "the state-feedback gain of the nominal control (37)");
    a.flatten(gains);
  }
};

struct DobHarmonicGainResult {
  double frequency = 0.0, value_db = 0.0;
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "omega_k", "rad/s");
    a("value_db", value_db, "|G_d^y(j omega_k)| (null: -inf, a perfect internal model)", "dB");
  }
};

struct DobGdyResult {
  double peak_db = 0.0, peak_frequency = 0.0, dc_db = 0.0;
  std::vector<DobHarmonicGainResult> at_harmonics;
  template <class A>
  void visit(A& a) {
    a("peak_db", peak_db, "sup_w |G_d^y(j w)|", "dB");
    a("peak_frequency", peak_frequency, "where", "rad/s");
    a("dc_db", dc_db, "|G_d^y(0)|", "dB");
    a.list("at_harmonics", at_harmonics, "|G_d^y| at each harmonic of the model");
  }
};

// The loop analysis with the keys io computes: K as rows, G_d^y in dB.
struct DobLoopResult {
  dob::DobLoopAnalysis analysis;
  DobControllerGainsResult controller_gains;
  DobGdyResult gdy;
  template <class A>
  void visit(A& a) {
    a("method", analysis.method, "the observer-based controller analysed (prop, pio, fm_obs)");
    a.section("controller_gains", controller_gains, "the nominal control (37)");
    a("observer_order", analysis.observer_order, "the observer's order");
    a("controller_order", analysis.controller_order, "observer + the integrator of (37)");
    a.section("closed_loop", analysis, "the compensated loop's poles");
    a.section("margins", analysis.margins, "margins of L at the plant input (docs/margins.md)");
    a.section("gdy", gdy, "the input-disturbance response G_d^y: d -> y_t");
  }
};

// The design with its matrices as rows, the b / b_hat interval, the loop and the
// simulation.
struct DobResult {
  MatrixRows U, V, Q, R, S;
  dob::DobDesign design;
  std::optional<std::vector<double>> b_ratio_range;
  std::optional<std::string> b_ratio_not_applicable;
  DobModelResult model;
  MatrixRows F_pinv, N_c;
  StateSpaceRows observer;
  std::optional<DobLoopResult> loop;
  std::optional<dob::TimeResponse> simulation;
  template <class A>
  void visit(A& a) {
    a("U", U, "2 x w, rows U_1, U_2 of (13)");
    a("V", V, "n x w, eta = V^T x");
    a("Q", Q, "Q of (15), w x l");
    a("R", R, "R of (15), w x w");
    a("S", S, "S of (15), w x l");
    a.flatten(design);
    a("b_ratio_range", b_ratio_range, "the admissible b / b_hat interval (28) as [lo, hi] (hi null: unbounded; null: "
                                      "Section 3.2 does not apply)");
    a.when("b_ratio_not_applicable", b_ratio_not_applicable, "why (28) does not apply (when b_ratio_range is null)");
    a.section("model", model, "the harmonic disturbance model (7)");
    a("F_pinv", F_pinv, "F^+ of (8), a row");
    a("N_c", N_c, "N_c of (11)");
    a.section("observer", observer,
              "the observer (15) as a state space, x_o' = A x_o + B [u; y], [d_hat; eta_hat; delta] = C x_o + D "
              "[u; y], x_o = [xi; z] (p + w states)");
    a.when("loop", loop, "the compensated loop's analysis (when the config asks for it)");
    a.when("simulation", simulation, "the simulated time responses (when the config asks for them)");
  }
};
DobResult dob_result(const DobOutcome& o);

json dob_json(const DobOutcome& o);
std::string dob_markdown(const std::string& title, const DobOutcome& o);
std::string dob_summary(const DobOutcome& o);
// dob_traces.csv, dob_theta.svg (Fig. 4), dob_theta_zoom.svg (Fig. 6), bode_gdy_dob.svg.
std::map<std::string, std::string> dob_files(const DobOutcome& o);

}  // namespace rgeso::io
