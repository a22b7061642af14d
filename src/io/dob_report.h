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

// The report key "dob", declared once (io/result_fields.h). Matrices are lists of rows.
using MatrixRows = std::vector<std::vector<double>>;

struct DobModelResult {
  std::vector<double> omega;
  double tau = 0.0;
  std::vector<double> alpha;
  int order = 0;
  MatrixRows A_delta, B_delta;
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the harmonics of the disturbance model", "rad/s");
    a("tau", tau, "tau of the generator's denominator Delta(tau s)", "s");
    a("alpha", alpha, "alpha_0 .. alpha_{p-1}");
    a("order", order, "p = 2 N + 1");
    a("A_delta", A_delta, "A_delta of (7a), p x p");
    a("B_delta", B_delta, "B_delta of (7a), p x 1");
  }
};

struct DobObserverResult {
  MatrixRows A, B, C, D;
  template <class A_>
  void visit(A_& a) {
    a("A", A, "(15): x_o' = A x_o + B [u; y]");
    a("B", B, "B of (15)");
    a("C", C, "[d_hat; eta_hat; delta] = C x_o + D [u; y]");
    a("D", D, "D of (15)");
  }
};

struct DobControllerGainsResult {
  MatrixRows K;
  double k0 = 0.0;
  int tracked_output = 0;
  template <class A>
  void visit(A& a) {
    a("K", K, "the state-feedback gain of the nominal control (37)");
    a("k0", k0, "the integrator gain");
    a("tracked_output", tracked_output, "the output that tracks the reference, 0-based");
  }
};

struct DobClosedLoopResult {
  bool stable = false;
  double spectral_abscissa = 0.0;
  std::vector<cplx> poles;
  template <class A>
  void visit(A& a) {
    a("stable", stable, "every pole with Re p < -1e-9 max(1, |p|)");
    a("spectral_abscissa", spectral_abscissa, "max Re p", "rad/s");
    a("poles", poles, "the closed-loop poles", "rad/s");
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

struct DobLoopResult {
  dob::Method method = dob::Method::prop;
  DobControllerGainsResult controller_gains;
  int observer_order = 0, controller_order = 0;
  DobClosedLoopResult closed_loop;
  Margins margins;
  DobGdyResult gdy;
  template <class A>
  void visit(A& a) {
    a("method", method, "the observer-based controller analysed (prop, pio, fm_obs)");
    a.section("controller_gains", controller_gains, "the nominal control (37)");
    a("observer_order", observer_order, "the observer's order");
    a("controller_order", controller_order, "observer + the integrator of (37)");
    a.section("closed_loop", closed_loop, "the compensated loop's poles");
    a.section("margins", margins, "margins of L at the plant input (docs/margins.md)");
    a.section("gdy", gdy, "the input-disturbance response G_d^y: d -> y_t");
  }
};

struct DobRunResult {
  dob::Method method = dob::Method::prop;
  int observer_order = 0;
  bool stable = false;
  double peak_error = 0.0, rms_error = 0.0, peak_velocity_error = 0.0, rms_velocity_error = 0.0;
  std::vector<double> harmonic_residual;
  template <class A>
  void visit(A& a) {
    a("method", method, "the controller simulated (prop, pio, fm_obs)");
    a("observer_order", observer_order, "its observer's order");
    a("stable", stable, "the closed loop with the true plant is stable");
    a("peak_error", peak_error, "max |y_t - reference| after the disturbance starts");
    a("rms_error", rms_error, "its RMS");
    a("peak_velocity_error", peak_velocity_error, "max velocity-estimate error (null without velocity rows)");
    a("rms_velocity_error", rms_velocity_error, "its RMS");
    a("harmonic_residual", harmonic_residual, "|e| at each omega_k (null when no whole period fits)");
  }
};

struct DobSimulationResult {
  double step = 0.0, true_b_ratio = 0.0;
  std::vector<DobRunResult> runs;
  template <class A>
  void visit(A& a) {
    a("step", step, "the integration step", "s");
    a("true_b_ratio", true_b_ratio, "b / b_hat of the true plant (null when the Markov parameters differ in k)");
    a.list("runs", runs, "one per controller");
  }
};

struct DobResult {
  MatrixRows U, V, Q, R, S;
  int rank = 0, order = 0, full_order = 0, reduced_order = 0;
  bool lower_than_reduced = false, condition_19 = false, condition_17 = false;
  double residual_17a = 0.0, residual_17b = 0.0, R_target = 0.0;
  bool R_target_reached = false;
  std::vector<cplx> R_eigenvalues;
  std::optional<std::vector<double>> b_ratio_range;
  std::optional<std::string> b_ratio_not_applicable;
  DobModelResult model;
  MatrixRows F_pinv, N_c;
  DobObserverResult observer;
  std::optional<DobLoopResult> loop;
  std::optional<DobSimulationResult> simulation;
  template <class A>
  void visit(A& a) {
    a("U", U, "2 x w, rows U_1, U_2 of (13)");
    a("V", V, "n x w, eta = V^T x");
    a("Q", Q, "Q of (15), w x l");
    a("R", R, "R of (15), w x w");
    a("S", S, "S of (15), w x l");
    a("rank", rank, "w, the rank of (13)");
    a("order", order, "the observer's order p + w");
    a("full_order", full_order, "n + p, the full-order extended observer's (Remark 3)");
    a("reduced_order", reduced_order, "n - l + p, the reduced-order one's");
    a("lower_than_reduced", lower_than_reduced, "w < n - l (Proposition 1)");
    a("condition_19", condition_19, "Remark 2 / (19): (17a) is solvable");
    a("condition_17", condition_17, "(17a) and (17b) solvable together");
    a("residual_17a", residual_17a, "residual of (17a), relative to the data's size");
    a("residual_17b", residual_17b, "residual of (17b), relative");
    a("R_target", R_target, "the requested R = R_target I_w");
    a("R_target_reached", R_target_reached, "R reached the target");
    a("R_eigenvalues", R_eigenvalues, "eigenvalues of R");
    a("b_ratio_range", b_ratio_range, "the admissible b / b_hat interval (28) as [lo, hi] (hi null: unbounded; null: "
                                      "Section 3.2 does not apply)");
    a.when("b_ratio_not_applicable", b_ratio_not_applicable, "why (28) does not apply (when b_ratio_range is null)");
    a.section("model", model, "the harmonic disturbance model (7)");
    a("F_pinv", F_pinv, "F^+ of (8), a row");
    a("N_c", N_c, "N_c of (11)");
    a.section("observer", observer, "the observer (15) as a state space, x_o = [xi; z] (p + w states)");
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
