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


// The keys of a local solve (tuning::LocalSolve, continuous or sampled) that io computes:
// w_o of its design and the error when it threw.
struct LocalSolveKeys {
  std::optional<double> omega_o;
  std::optional<std::string> error;
  LocalSolveKeys() = default;
  explicit LocalSolveKeys(const tuning::LocalSolve& s);

  template <class A>
  void visit(A& a) {
    a("omega_o", omega_o, "w_o of the attempt's design (null: no design)", "rad/s");
    a.when("error", error, "the exception text when the attempt threw");
  }
};

// One local attempt of `tuning.attempts`: tuning::Attempt's keys, its Ipopt status and
// code (null when Ipopt did not run) and the computed ones.
struct TuningAttemptResult {
  tuning::Attempt attempt;
  std::optional<std::string> ipopt_status;
  std::optional<int> ipopt_code;
  LocalSolveKeys solve;
  TuningAttemptResult() = default;
  explicit TuningAttemptResult(const tuning::Attempt& a);

  template <class A>
  void visit(A& a) {
    a.flatten(attempt);
    a("ipopt_status", ipopt_status, "Ipopt's status of the last round (null: Ipopt did not run)");
    a("ipopt_code", ipopt_code, "its ApplicationReturnStatus code (null: Ipopt did not run)");
    a.flatten(solve);
  }
};

// `tuning.global`: the NLopt phase (tuning::Result's global_* members).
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

// Report key `tuning`: tuning::Result's keys with the solvers, the options' seed, the
// global phase and every local attempt with its Ipopt code; the robust goal's rounds
// when it ran.
struct TuningResult {
  tuning::Result result;
  std::string solver = "ipopt", global_solver;
  std::vector<std::optional<int>> solver_codes;
  unsigned seed = 0;
  GlobalPhaseResult global;
  std::vector<TuningAttemptResult> attempts;
  std::optional<int> robust_rounds, robust_members;
  std::optional<std::string> robust_verdict;
  TuningResult() = default;
  TuningResult(const tuning::Result& r, const tuning::TuningOptions& o);

  template <class A>
  void visit(A& a) {
    a.flatten(result);
    a("solver", solver, "the local solver: ipopt");
    a("global_solver", global_solver, "the global phase: nlopt <tuning.global_algorithm> + LD_SLSQP");
    a("solver_codes", solver_codes, "each attempt's Ipopt code (null: Ipopt did not run)");
    a("seed", seed, "tuning.seed, the NLopt random seed");
    a.section("global", global, "the global phase");
    a.list("attempts", attempts, "every local attempt, in the order run");
    a.when("robust_rounds", robust_rounds, "robust goal: certificates computed (1: the first design was certified)");
    a.when("robust_members", robust_members, "robust goal: critical members added as constraints");
    a.when("robust_verdict", robust_verdict, "robust goal: the last certificate's verdict");
  }
};

// Report key `realisation`: Theorem 1's (11)-(12), RgesoRealisation's keys with the
// matrices as lists of rows.
struct RealisationResult {
  RgesoRealisation realisation;
  std::vector<std::vector<double>> A_z, B_1z, B_2z, C_z, D_1z, A_M, B_1M, B_2M, L_M;
  RealisationResult() = default;
  explicit RealisationResult(const RgesoRealisation& r);

  template <class A>
  void visit(A& a) {
    a.flatten(realisation);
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

// One observer of `comparison` (GESO_1..4, RGESO; Tables 4, 6, Figs 6-8):
// comparison::Comparison's keys with the margins and ||G_d^y||_inf in dB.
struct ComparisonEntryResult {
  comparison::Comparison entry;
  CompareMarginsResult margins;
  double gdy_peak_db = 0.0;
  ComparisonEntryResult() = default;
  explicit ComparisonEntryResult(const comparison::Comparison& e);

  template <class A>
  void visit(A& a) {
    a.flatten(entry);
    a.section("margins", margins, "margins at the plant input: the analysis report's margins without the modulus margin and |S| peak");
    a("gdy_peak_db", gdy_peak_db, "||G_d^y||_inf", "dB");
  }
};

// Report key `tuning` (TuningResult through its declaration).
json tuning_json(const tuning::Result& r, const tuning::TuningOptions& o);

// Report key `realisation`: A_z, B_1z, B_2z, C_z, D_1z, alpha, beta, A_M, B_1M, B_2M, L_M
// (matrices as lists of rows), and the observer input y^(d).
json realisation_json(const RgesoRealisation& r);

// Report key `comparison`: one object per observer (GESO_1..4, RGESO).
json comparison_json(const comparison::CompareResult& c);

// The key `compare --methods` writes beside `comparison` (its rows are comparison::Row,
// the keys where plain compare compares comparison::CompareResult's).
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
