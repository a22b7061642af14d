// The robust-check outputs (docs/robust.md): the report key "robust", the Markdown
// summary and the CSV of value-set hull vertices (the SVG of the value sets is in
// io/plots.h, the frequencies they are sampled at in robust/value_set_plot.h). Strings
// only; the app writes the files.
// Units: rad/s, seconds; value-set coordinates are normalised by the nominal member
// (dimensionless); non-finite numbers are written as null.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "robust/plant_robustness.h"
#include "robust/robust_check.h"
#include "workflow/robust_run.h"

namespace rgeso::io {

// The scalar keys of "robust", declared once (io/result_fields.h): written by
// robust_json, read back by the table from its point reports.
struct RobustSummaryResult {
  robust::Verdict verdict = robust::Verdict::inconclusive;
  std::string reason;
  double variation = 0.0;
  std::optional<double> certified_variation;
  int certified_variation_probes = 0;
  double min_margin = 0.0, critical_frequency = 0.0, tolerance = 0.0, min_angular_gap_rad = 0.0,
         angular_gap_frequency = 0.0;
  bool plain_hull_sufficient = false, invariant_degree = false, nominal_stable = false;
  double nominal_spectral_abscissa = 0.0;
  std::size_t members_checked = 0;
  bool budget_ended = false;
  double seconds = 0.0;

  template <class A>
  void visit(A& a) {
    a("verdict", verdict, "robustly_stable, inconclusive or not_robust");
    a("reason", reason, "one sentence: why this verdict");
    a("variation", variation, "the F of the box (53), or the largest relative half-width of its ranges");
    a("certified_variation", certified_variation, "the largest certified F (null unless requested or none)");
    a("certified_variation_probes", certified_variation_probes, "checks the search for it ran");
    a("min_margin", min_margin, "the plain hull test (57) on the whole box: smallest signed margin of the origin");
    a("critical_frequency", critical_frequency, "where", "rad/s");
    a("tolerance", tolerance, "the hull tolerance there");
    a("min_angular_gap_rad", min_angular_gap_rad, "smallest largest angular gap of the vertex values (> pi: excluded)", "rad");
    a("angular_gap_frequency", angular_gap_frequency, "where", "rad/s");
    a("plain_hull_sufficient", plain_hull_sufficient, "every sampled full-box hull excludes the origin");
    a("invariant_degree", invariant_degree, "(56): every member has the nominal degree and leading coefficient");
    a("nominal_stable", nominal_stable, "the nominal member is stable");
    a("nominal_spectral_abscissa", nominal_spectral_abscissa, "its max Re p", "rad/s");
    a("members_checked", members_checked, "pole computations of members");
    a("budget_ended", budget_ended, "the time budget ended before the check was complete");
    a("seconds", seconds, "wall time", "s");
  }
};
RobustSummaryResult robust_summary_result(const robust::RobustResult& r);

// The rest of "robust": the family's box, the certified cover of [0, inf), the uncovered
// bands, the worst-case member and the counter-example (docs/robust.md).
struct RobustRangeResult {
  double frequency = 0.0, min = 0.0, max = 0.0;
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "nominal w_i of the resonance", "rad/s");
    a("min", min, "lower end of its range in the box (53)", "rad/s");
    a("max", max, "upper end", "rad/s");
  }
};

struct CoverageResult {
  bool certified = false;
  double low_end = 0.0, high_start = 0.0;
  std::size_t intervals = 0, tests = 0;
  int box_splits = 0, max_depth = 0;
  std::size_t gap_count = 0;
  std::vector<std::vector<double>> gaps;
  std::size_t factor_intervals = 0, joint_intervals = 0;
  template <class A>
  void visit(A& a) {
    a("certified", certified, "the whole of [0, inf) is covered: zero exclusion holds at every frequency");
    a("low_end", low_end, "[0, low_end] certified by the constant terms", "rad/s");
    a("high_start", high_start, "[high_start, inf) certified by the leading terms (null: not reached)", "rad/s");
    a("intervals", intervals, "certified (frequency interval, box) pieces in between");
    a("tests", tests, "(frequency interval, box) tests performed");
    a("box_splits", box_splits, "box bisections used");
    a("max_depth", max_depth, "deepest bisection of one box");
    a("gap_count", gap_count, "frequency intervals that could not be certified");
    a("gaps", gaps, "the first 20 of them as [from, to] pairs", "rad/s");
    a("factor_intervals", factor_intervals, "of intervals: certified by the factor bound");
    a("joint_intervals", joint_intervals, "of intervals: certified by the joint bound (the rest by the vertex hull)");
  }
};

struct UncoveredBandResult {
  double from = 0.0, to = 0.0;
  std::vector<robust::GapCause> causes;
  template <class A>
  void visit(A& a) {
    a("from", from, "adjacent uncovered gaps merged into one band: its lower end", "rad/s");
    a("to", to, "its upper end", "rad/s");
    a("causes", causes, "every cause met in it: constant_term, leading_terms, test_budget, split_budget, box_depth, "
                        "resolution, unstable_member, time_budget (docs/robust.md, \"Budget rule\")");
  }
};

struct WorstCaseResult {
  std::vector<double> omega;
  double frequency = 0.0, spectral_abscissa = 0.0;
  std::string source;
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the member's resonance frequencies", "rad/s");
    a("frequency", frequency, "|Im| of its rightmost pole (counter-example) or the critical frequency", "rad/s");
    a("spectral_abscissa", spectral_abscissa, "max Re of its closed-loop poles", "rad/s");
    a("source", source, "counter_example or critical_vertex");
  }
};

struct CounterExampleResult {
  std::vector<double> omega;
  std::string source;
  double spectral_abscissa = 0.0;
  std::vector<cplx> poles;
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the unstable member's resonance frequencies", "rad/s");
    a("source", source, "where it was found: nominal, vertex, random or search");
    a("spectral_abscissa", spectral_abscissa, "max Re of its closed-loop poles (>= 0)", "rad/s");
    a("poles", poles, "its closed-loop poles", "rad/s");
  }
};

struct RobustDetailsResult {
  std::vector<RobustRangeResult> ranges;
  CoverageResult coverage;
  std::vector<UncoveredBandResult> uncovered;
  std::optional<WorstCaseResult> worst_case;
  std::optional<CounterExampleResult> counter_example;
  template <class A>
  void visit(A& a) {
    a.list("ranges", ranges, "the family's box (53), one range per resonance");
    a.section("coverage", coverage, "the certified cover of [0, inf) (docs/robust.md)");
    a.list("uncovered", uncovered, "the frequency bands left uncovered");
    a("worst_case", worst_case, "the member closest to instability the check met (null: none)");
    a("counter_example", counter_example, "a member with a closed-loop pole in the closed right half-plane (null: none found)");
  }
};
RobustDetailsResult robust_details_result(const robust::RobustResult& r);

// The report key "robust": the summary and the details above.
struct RobustReportResult {
  RobustSummaryResult summary;
  RobustDetailsResult details;
  template <class A>
  void visit(A& a) {
    a.flatten(summary);
    a.flatten(details);
  }
};
RobustReportResult robust_report_result(const robust::RobustResult& r);
json robust_json(const robust::RobustResult& r);

// "plant_monte_carlo": closed loops with the plant's coefficients perturbed.
struct PerturbedPlantResult {
  std::vector<double> num, den;
  double spectral_abscissa = 0.0;
  std::string order = "ascending";
  template <class A>
  void visit(A& a) {
    a("num", num, "the perturbed plant's numerator coefficients");
    a("den", den, "its denominator coefficients");
    a("spectral_abscissa", spectral_abscissa, "max Re of the closed loop's poles", "rad/s");
    a("order", order, "the coefficients' order: ascending powers of s");
  }
};

struct PlantPerturbationReport {
  double fraction = 0.0;
  int samples = 0, corners = 0;
  std::uint64_t seed = 0;
  int stable = 0, unstable = 0;
  bool all_stable = false;
  double worst_spectral_abscissa = 0.0;
  std::optional<PerturbedPlantResult> first_unstable;
  template <class A>
  void visit(A& a) {
    a("fraction", fraction, "each coefficient perturbed within +-fraction of its value");
    a("samples", samples, "random plants evaluated");
    a("corners", corners, "extreme coefficient combinations evaluated");
    a("seed", seed, "seed of the random plants");
    a("stable", stable, "stable closed loops among samples + corners");
    a("unstable", unstable, "unstable ones");
    a("all_stable", all_stable, "no unstable closed loop");
    a("worst_spectral_abscissa", worst_spectral_abscissa, "largest max Re p over every evaluated plant", "rad/s");
    a("first_unstable", first_unstable, "the first unstable plant met (null: none)");
  }
};
PlantPerturbationReport plant_perturbation_report(const robust::PlantPerturbationResult& r);
json plant_perturbation_json(const robust::PlantPerturbationResult& r);

// "delay": the input delay the loop tolerates.
struct DelayReport {
  std::optional<double> delay_margin_s, delay_tolerance_s, ratio;
  bool stable_below_margin = false, unstable_above_margin = false;
  int pade_order = 0;
  template <class A>
  void visit(A& a) {
    a("delay_margin_s", delay_margin_s, "t_m = min_k PM_k / W_k of L (null: none)", "s");
    a("delay_tolerance_s", delay_tolerance_s, "largest tau with a stable delayed loop (Pade + bisection)", "s");
    a("ratio", ratio, "delay_tolerance_s / delay_margin_s (null unless both and t_m > 0)");
    a("stable_below_margin", stable_below_margin, "the delayed loop is stable at tau = 0.98 t_m");
    a("unstable_above_margin", unstable_above_margin, "the delayed loop is unstable at tau = 1.02 t_m");
    a("pade_order", pade_order, "order of the Pade approximation of e^{-s tau}");
  }
};
DelayReport delay_report(const robust::DelayResult& r);
json delay_json(const robust::DelayResult& r);

// The report key "robust" of `robust-check`: the main check's report with "sweep" (when
// swept), "plant_monte_carlo" and "delay" (when run).
struct RobustRunExtras {
  std::optional<std::vector<RobustReportResult>> sweep;
  std::optional<PlantPerturbationReport> plant_monte_carlo;
  std::optional<DelayReport> delay;
  template <class A>
  void visit(A& a) {
    a.when("sweep", sweep, "the check at each F of robust.sweep, each a report of the keys above");
    a.when("plant_monte_carlo", plant_monte_carlo, "the plant Monte Carlo (robust.plant_perturbation)");
    a.when("delay", delay, "the input-delay tolerance (robust.delay)");
  }
};
struct RobustRunResult {
  RobustReportResult check;
  RobustRunExtras extras;
  template <class A>
  void visit(A& a) {
    a.flatten(check);
    a.flatten(extras);
  }
};
RobustRunResult robust_run_result(const workflow::RobustRun& run);
json robust_run_json(const workflow::RobustRun& run);

// CSV: frequency,kind,index,re,im,margin,tolerance with kind = hull (hull vertices in
// counter-clockwise order) or vertex (the 2^N vertex values), one block per frequency.
std::string value_set_csv(const std::vector<robust::ValueSetSample>& samples);

// report.md section and the stdout summary.
std::string robust_markdown(const robust::RobustResult& r, const std::vector<robust::RobustResult>& sweep,
                            const std::optional<robust::PlantPerturbationResult>& mc,
                            const std::optional<robust::DelayResult>& delay);
std::string robust_summary(const robust::RobustResult& r, const std::vector<robust::RobustResult>& sweep,
                           const std::optional<robust::PlantPerturbationResult>& mc,
                           const std::optional<robust::DelayResult>& delay);

}  // namespace rgeso::io
