// The report keys of `tune` and `compare`: `tuning`, `realisation` (Theorem 1
// (11)-(12)) and `comparison`, declared once (io/result_fields.h). Strings and JSON values
// only; the app writes the files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "comparison/comparison.h"
#include "comparison/geso.h"
#include "io/fields_json.h"
#include "io/json_reader.h"
#include "tuning/options.h"
#include "tuning/realisation.h"
#include "tuning/tune.h"

namespace rgeso::io {

// The report keys below are declared once (io/result_fields.h): report.json is written
// from these declarations and the key tables of docs/tuning.md from the same visit().


// One local attempt of `tuning.attempts`.
struct TuningAttemptResult {
  std::string origin;
  int candidate = -1;
  double start_omega_o = 0.0, start_merit = 0.0;
  std::optional<std::string> ipopt_status;
  std::optional<int> ipopt_code;
  bool converged = false;
  int iterations = 0, evaluations = 0, exchange_rounds = 0, hinf_points = 0;
  bool verified = false;
  double violation = 0.0;
  std::optional<double> omega_o;
  std::optional<std::string> error;

  template <class A>
  void visit(A& a) {
    a("origin", origin, "where the start came from: config, structured, continuation, global, role, robust, ... (docs/tuning.md, \"Report keys\")");
    a("candidate", candidate, "global: the candidate's index; role: the permuted attempt's; else -1");
    a("start_omega_o", start_omega_o, "w_o of the starting point", "rad/s");
    a("start_merit", start_merit, "the global phase's merit of the start");
    a("ipopt_status", ipopt_status, "Ipopt's status of the last round (null: Ipopt did not run)");
    a("ipopt_code", ipopt_code, "its ApplicationReturnStatus code (null: Ipopt did not run)");
    a("converged", converged, "Solve_Succeeded or Solved_To_Acceptable_Level");
    a("iterations", iterations, "Ipopt iterations over all rounds");
    a("evaluations", evaluations, "closed-loop evaluations over all rounds (peak searches included)");
    a("exchange_rounds", exchange_rounds, "local solves made (1: no frequency had to be added)");
    a("hinf_points", hinf_points, "size of the final H-inf frequency set");
    a("verified", verified, "the re-check on the real margins: every constraint of (52) holds");
    a("violation", violation, "the re-check's sum of violations (dB; rad/s for stability)");
    a("omega_o", omega_o, "w_o of the attempt's design (null: no design)", "rad/s");
    a.when("error", error, "the exception text when the attempt threw");
  }
};

// `tuning.global`: the NLopt phase.
struct GlobalPhaseResult {
  std::string status;
  int code = 0, evaluations = 0;
  double seconds = 0.0;

  template <class A>
  void visit(A& a) {
    a("status", status, "NLopt's result name");
    a("code", code, "its nlopt::result code");
    a("evaluations", evaluations, "merit evaluations of the global phase");
    a("seconds", seconds, "its wall time", "s");
  }
};

// Report key `tuning`: status, message, solver, effort, the global phase and every
// local attempt with its Ipopt code; the robust goal's rounds when it ran.
struct TuningResult {
  tuning::Status status = tuning::Status::failed;
  std::string message, solver = "ipopt", global_solver;
  int iterations = 0, evaluations = 0;
  double seconds = 0.0;
  int starts_tried = 0, best_attempt = -1;
  std::vector<std::optional<int>> solver_codes;
  unsigned seed = 0;
  double omega_o_max = 0.0;
  GlobalPhaseResult global;
  std::vector<TuningAttemptResult> attempts;
  std::optional<int> robust_rounds, robust_members;
  std::optional<std::string> robust_verdict;

  template <class A>
  void visit(A& a) {
    a("status", status, "optimal, feasible, infeasible, budget_ended or failed (docs/tuning.md, \"Statuses and exit codes\")");
    a("message", message, "one line: what the tuner found");
    a("solver", solver, "the local solver: ipopt");
    a("global_solver", global_solver, "the global phase: nlopt <tuning.global_algorithm> + LD_SLSQP");
    a("iterations", iterations, "Ipopt iterations, all attempts");
    a("evaluations", evaluations, "closed-loop evaluations, global and local");
    a("seconds", seconds, "wall time of the tune", "s");
    a("starts_tried", starts_tried, "Ipopt starts");
    a("best_attempt", best_attempt, "index of the reported attempt in attempts (-1: none)");
    a("solver_codes", solver_codes, "each attempt's Ipopt code (null: Ipopt did not run)");
    a("seed", seed, "tuning.seed, the NLopt random seed");
    a("omega_o_max", omega_o_max, "upper end of the w_o box searched", "rad/s");
    a.section("global", global, "the global phase");
    a.list("attempts", attempts, "every local attempt, in the order run");
    a.when("robust_rounds", robust_rounds, "robust goal: certificates computed (1: the first design was certified)");
    a.when("robust_members", robust_members, "robust goal: critical members added as constraints");
    a.when("robust_verdict", robust_verdict, "robust goal: the last certificate's verdict");
  }
};
TuningResult tuning_result(const tuning::Result& r, const tuning::TuningOptions& o);

// Report key `realisation`: Theorem 1's (11)-(12); matrices as lists of rows.
struct RealisationResult {
  int n = 0, plant_states = 0, disturbance_states = 0, resonances = 0, input_derivative = 0;
  std::vector<double> alpha, beta;
  std::vector<std::vector<double>> A_z, B_1z, B_2z, C_z, D_1z, A_M, B_1M, B_2M, L_M;

  template <class A>
  void visit(A& a) {
    a("n", n, "plant order n");
    a("plant_states", plant_states, "n_o, the plant states the observer estimates");
    a("disturbance_states", disturbance_states, "m");
    a("resonances", resonances, "N");
    a("input_derivative", input_derivative, "d: the observer reads v = y^(d)");
    a("alpha", alpha, "alpha_0 .. alpha_{m+2N-1} of (16)");
    a("beta", beta, "beta_1 .. beta_{nz} of (16)");
    a("A_z", A_z, "(11): Z' = A_z Z + B_1z v + B_2z u, f_hat = C_z Z + D_1z v (rows)");
    a("B_1z", B_1z, "(11), rows");
    a("B_2z", B_2z, "(11), rows");
    a("C_z", C_z, "(11), rows");
    a("D_1z", D_1z, "(11), rows");
    a("A_M", A_M, "(12) on the chain of n_o states: the shift (rows; empty when n_o = 0)");
    a("B_1M", B_1M, "(12): b0 e_last (rows)");
    a("B_2M", B_2M, "(12): e_last (rows)");
    a("L_M", L_M, "(12): (l_1 .. l_{n_o}) (rows)");
  }
};
RealisationResult realisation_result(const RgesoRealisation& r);

// `comparison[].margins`: the margins of L (Margins) with the disk margin.
struct CompareMarginsResult {
  Margins margins;
  DiskMargin disk_margin;

  template <class A>
  void visit(A& a) {
    a.flatten(margins);
    a.section("disk_margin", disk_margin, "the symmetric disk margin (docs/margins.md)");
  }
};

// `comparison[].noise.gain_db[]`: |G_n^u| at one frequency.
struct NoiseGainResult {
  double frequency = 0.0, gain_db = 0.0;

  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "w", "rad/s");
    a("gain_db", gain_db, "|G_n^u(jw)|", "dB");
  }
};

// `comparison[].noise`: the control effort's response to measurement noise (Fig. 8).
struct NoiseResult {
  std::vector<NoiseGainResult> gain_db;
  double peak_db = 0.0, peak_frequency = 0.0, band_max = 0.0, derivative_gain_db = 0.0;

  template <class A>
  void visit(A& a) {
    a.list("gain_db", gain_db, "|G_n^u| at 1e3, 1e4, 1e5 rad/s");
    a("peak_db", peak_db, "max |G_n^u| over (0, band_max]", "dB");
    a("peak_frequency", peak_frequency, "where", "rad/s");
    a("band_max", band_max, "upper end of the band of the peak", "rad/s");
    a("derivative_gain_db", derivative_gain_db, "20 log10 lim |G_n^u(jw)| / w", "dB");
  }
};

// One observer of `comparison` (GESO_1..4, RGESO; Tables 4, 6, Figs 6-8).
struct ComparisonEntryResult {
  std::string observer;
  ObserverType type = ObserverType::rgeso;
  int plant_states = 0, disturbance_states = 0;
  double omega_o = 0.0;
  CompareMarginsResult margins;
  bool stable = false;
  double spectral_abscissa = 0.0, gdy_peak_db = 0.0, gdy_at_compare_db = 0.0, gry_bandwidth = 0.0;
  NoiseResult noise;

  template <class A>
  void visit(A& a) {
    a("observer", observer, "GESO_1 .. GESO_4 or RGESO");
    a("type", type, "geso or rgeso");
    a("plant_states", plant_states, "n_o");
    a("disturbance_states", disturbance_states, "m");
    a("omega_o", omega_o, "w_o (the GESOs': from (66))", "rad/s");
    a.section("margins", margins, "margins at the plant input: the analysis report's margins without the modulus margin and |S| peak");
    a("stable", stable, "every closed-loop pole in Re p < 0");
    a("spectral_abscissa", spectral_abscissa, "max Re p", "rad/s");
    a("gdy_peak_db", gdy_peak_db, "||G_d^y||_inf", "dB");
    a("gdy_at_compare_db", gdy_at_compare_db, "|G_d^y| at comparison_frequency", "dB");
    a("gry_bandwidth", gry_bandwidth, "first w with |G_r^y| = |G_r^y(0)| - 3 dB (Fig. 7)", "rad/s");
    a.section("noise", noise, "|G_n^u|, the noise-to-input response (Fig. 8)");
  }
};
std::vector<ComparisonEntryResult> comparison_results(const comparison::CompareResult& c);

// One row of `compare --methods`' `comparison` (docs/compare.md).
struct MethodRowResult {
  std::string method, family, time_domain, output_response, input_response;
  std::vector<double> output_db, input_db, output_band_db, input_band_db, band_fraction;
  double worst_amplification_db = 0.0, worst_amplification_frequency = 0.0, top_frequency = 0.0, modulus_margin = 0.0;
  std::optional<double> gain_margin_db, phase_margin_deg, delay_margin_s;
  int controller_order = 0, redesign_system_size = 0;
  std::string redesign;
  bool stable = false;

  template <class A>
  void visit(A& a) {
    a("method", method, "RGESO, GESO_1..4, BSF or DOB");
    a("family", family, "the methods() entry that made the row: rgeso, geso, bsf or dob");
    a("time_domain", time_domain, "continuous or discrete");
    a("output_response", output_response, "what the output-disturbance response is (S; S_yp of the RST loop)");
    a("input_response", input_response, "what the input-disturbance response is (G_d^y; G S_yp of the RST loop)");
    a("output_db", output_db, "the output response at each w_i", "dB");
    a("input_db", input_db, "the input response at each w_i", "dB");
    a("output_band_db", output_band_db, "its worst (largest) over each band w_i (1 -+ gamma_i)", "dB");
    a("input_band_db", input_band_db, "the input response's worst over each band", "dB");
    a("band_fraction", band_fraction, "gamma_i, the bands' half-widths relative to w_i");
    a("worst_amplification_db", worst_amplification_db, "max of the output response outside the bands, up to top_frequency", "dB");
    a("worst_amplification_frequency", worst_amplification_frequency, "where", "rad/s");
    a("top_frequency", top_frequency, "top of that search: Nyquist (discrete) or 100 max w_i", "rad/s");
    a("modulus_margin", modulus_margin, "1 / ||S||_inf");
    a("gain_margin_db", gain_margin_db, "gain margin (null: none)", "dB");
    a("phase_margin_deg", phase_margin_deg, "phase margin (null: none)", "deg");
    a("delay_margin_s", delay_margin_s, "delay margin (null: none)", "s");
    a("controller_order", controller_order, "the controller's order");
    a("redesign_system_size", redesign_system_size, "unknowns of the linear system solved when one w_i moves (0: none)");
    a("redesign", redesign, "what a redesign for a moved w_i costs");
    a("stable", stable, "the closed loop is stable");
  }
};
MethodRowResult method_row_result(const comparison::Row& r, const std::vector<double>& band_fractions);

// Report key `tuning` (tuning_result through its declaration).
json tuning_json(const tuning::Result& r, const tuning::TuningOptions& o);

// Report key `realisation`: A_z, B_1z, B_2z, C_z, D_1z, alpha, beta, A_M, B_1M, B_2M, L_M
// (matrices as lists of rows), and the observer input y^(d).
json realisation_json(const RgesoRealisation& r);

// Report key `comparison`: one object per observer (GESO_1..4, RGESO).
json comparison_json(const comparison::CompareResult& c);

// The keys `compare` writes beside `comparison`: where the observers are compared
// (plain compare), and the method names as given (compare --methods).
struct ComparisonPointResult {
  double comparison_frequency = 0.0, comparison_limit_db = 0.0;
  template <class A>
  void visit(A& a) {
    a("comparison_frequency", comparison_frequency, "where the observers' G_d^y are compared", "rad/s");
    a("comparison_limit_db", comparison_limit_db, "the attenuation they are held to there", "dB");
  }
};
struct MethodNamesResult {
  std::vector<std::string> methods;
  template <class A>
  void visit(A& a) {
    a("methods", methods, "the method names as given (compare --methods)");
  }
};

// What the tuner's message says beyond its status: tuning::Result::message without a
// leading "<status>: " (the message names the status itself, and people should read
// it once).
std::string tuning_outcome(const tuning::Result& r);

// The stdout line "tuning <status>: <outcome>\n".
std::string tuning_summary(const tuning::Result& r);

// Markdown sections for report.md ("Status: **<status>**: <outcome>.").
std::string tuning_markdown(const tuning::Result& r);
std::string comparison_markdown(const comparison::CompareResult& c);

// The stdout table of `compare`: one line per observer (omega_o, GM, PM, t_m, W_c,
// f_s, |G_n^u| at 1e4 rad/s).
std::string comparison_summary(const comparison::CompareResult& c);

}  // namespace rgeso::io
