// The report of `rgeso-tune anf` (docs/anf.md): the report JSON (key "anf"), a Markdown
// summary, CSV tables and, among the files, the SVG plots of the traced estimates
// (Fig. 11-like, drawn by io/plots.h). Strings only; the app writes the files. Units:
// rad/s, s, dB as in docs/anf.md; non-finite numbers are written as null.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "estimation/monte_carlo.h"
#include "io/json_reader.h"

namespace rgeso::io {

// The report key "anf", declared once (io/result_fields.h).
// The ANF parameters of Table 1 the campaign ran with.
struct AnfParametersResult {
  double lambda_0 = 0.0, lambda_r = 0.0, lambda_inf = 0.0, gamma_0 = 0.0, gamma_r = 0.0, gamma_inf = 0.0, p_0 = 0.0,
         delta_0 = 0.0, epsilon = 0.0, kappa = 0.0, delta_max = 0.0;
  estimation::CascadedGradient cascaded_gradient = estimation::CascadedGradient::exact;
  struct Prefilter {
    bool enabled = false;
    std::optional<double> low, high;
    template <class A>
    void visit(A& a) {
      a("enabled", enabled, "the band-pass before the ANF is on");
      a.when("low", low, "its high-pass cut-off (when enabled)", "rad/s");
      a.when("high", high, "its low-pass cut-off (when enabled)", "rad/s");
    }
  } prefilter;
  template <class A>
  void visit(A& a) {
    a("lambda_0", lambda_0, "forgetting factor lambda(0), (28) and (45)");
    a("lambda_r", lambda_r, "time constant of the lambda transient (45)");
    a("lambda_inf", lambda_inf, "steady forgetting factor lambda(inf) (45)");
    a("gamma_0", gamma_0, "notch pole radius gamma(0), (23) and (45)");
    a("gamma_r", gamma_r, "time constant of the gamma transient (45)");
    a("gamma_inf", gamma_inf, "steady pole radius gamma(inf) (45)");
    a("p_0", p_0, "P(0) = p_0 I (39)");
    a("delta_0", delta_0, "LM damping delta(0) (41), RLM only");
    a("epsilon", epsilon, "threshold of the delta rule (44)");
    a("kappa", kappa, "factor of the delta rule (44)");
    a("delta_max", delta_max, "upper bound on delta (deviation; null: no bound)");
    a("cascaded_gradient", cascaded_gradient, "A(36): exact or printed");
    a.section("prefilter", prefilter, "the optional band-pass (Section 4)");
  }
};

// A supervised case with a run that did not converge: only the keys that name it and count
// its runs (estimation::visit_case).
struct AnfCaseResult {
  estimation::ConvergenceResult c{};
  template <class A>
  void visit(A& a) {
    estimation::visit_case(a, c);
  }
};

struct AnfRequirementResult {
  std::string name = "supervised_runs_all_converge";
  bool satisfied = false;
  std::vector<AnfCaseResult> failed_cases;
  template <class A>
  void visit(A& a) {
    a("name", name, "supervised_runs_all_converge");
    a("satisfied", satisfied, "every supervised run converged (exit 1 otherwise)");
    a.list("failed_cases", failed_cases, "the supervised cases with a run that did not converge");
  }
};

struct AnfResult {
  double sample_time = 0.0;
  std::size_t samples = 0, runs = 0;
  std::uint64_t seed = 0;
  unsigned threads = 1;
  std::vector<double> frequencies, omega_min, omega_max;
  double initial_fraction = 0.0, tolerance = 0.0;
  AnfParametersResult parameters;
  std::vector<estimation::ConvergenceResult> results;
  std::vector<estimation::TrackingResult> tracking;
  AnfRequirementResult requirement;
  template <class A>
  void visit(A& a) {
    a("sample_time", sample_time, "dT", "s");
    a("samples", samples, "samples per run");
    a("runs", runs, "runs per case");
    a("seed", seed, "master seed");
    a("threads", threads, "threads actually used");
    a("frequencies", frequencies, "the true omega_i*", "rad/s");
    a("omega_min", omega_min, "supervision lower bounds omega_i^- (46)", "rad/s");
    a("omega_max", omega_max, "supervision upper bounds omega_i^+ (46)", "rad/s");
    a("initial_fraction", initial_fraction, "theta(0) = initial_fraction theta*");
    a("tolerance", tolerance, "convergence: every final relative error below it");
    a.section("parameters", parameters, "the ANF parameters (Table 1)");
    a.list("results", results, "convergence counts, one row of Table 2 per case");
    a.list("tracking", tracking, "tracking of ramping frequencies, Table 3");
    a.section("requirement", requirement, "the requirement (estimation/requirement.h)");
  }
};
AnfResult anf_result(const estimation::CampaignOptions& options, const estimation::CampaignResult& result);

// The value of the report key "anf": write_result of anf_result.
json anf_json(const estimation::CampaignOptions& options, const estimation::CampaignResult& result);

// report.md body and the stdout summary.
std::string anf_markdown(const std::string& title, const estimation::CampaignOptions& options,
                         const estimation::CampaignResult& result);
std::string anf_summary(const estimation::CampaignResult& result);

// Extra output files: anf_results.csv (Table 2), anf_tracking.csv (Table 3),
// anf_traces.csv (estimates over time, one run per method) and the plots
// anf_trace_<method>.svg (io/plots.h).
std::map<std::string, std::string> anf_files(const estimation::CampaignResult& result);

// anf_traces.csv alone.
std::string anf_traces_csv(const estimation::CampaignResult& result);

}  // namespace rgeso::io
