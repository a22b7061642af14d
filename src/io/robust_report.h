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

// The report key "robust" of one check: the library's declared keys (robust::RobustResult
// and the structs it holds, robust/robust_check.h; the table reads the scalar ones back
// from its point reports) and the keys computed here: the box's ranges (observer's
// Disturbance declares config keys) and the gaps of the cover (their count, the first 20).
struct RobustRangeResult {
  Disturbance range;
  template <class A>
  void visit(A& a) {
    a("frequency", range.frequency, "nominal w_i of the resonance", "rad/s");
    a("min", range.min, "lower end of its range in the box (53)", "rad/s");
    a("max", range.max, "upper end", "rad/s");
  }
};

struct CoverageResult {
  robust::Coverage coverage;
  std::size_t gap_count = 0;
  std::vector<std::vector<double>> gaps;
  template <class A>
  void visit(A& a) {
    a.flatten(coverage);
    a("gap_count", gap_count, "frequency intervals that could not be certified");
    a("gaps", gaps, "the first 20 of them as [from, to] pairs", "rad/s");
  }
};

struct RobustDetailsResult {
  std::vector<RobustRangeResult> ranges;
  CoverageResult coverage;
  std::vector<robust::UncoveredBand> uncovered;
  std::optional<robust::WorstCaseMember> worst_case;
  std::optional<robust::CounterExample> counter_example;
  template <class A>
  void visit(A& a) {
    a.list("ranges", ranges, "the family's box (53), one range per resonance");
    a.section("coverage", coverage, "the certified cover of [0, inf) (docs/robust.md)");
    a.list("uncovered", uncovered, "the frequency bands left uncovered");
    a("worst_case", worst_case, "the member closest to instability the check met (null: none)");
    a("counter_example", counter_example, "a member with a closed-loop pole in the closed right half-plane (null: none found)");
  }
};

// The report key "robust": the library's keys and the details above.
struct RobustReportResult {
  robust::RobustResult check;
  RobustDetailsResult details;
  template <class A>
  void visit(A& a) {
    a.flatten(check);
    a.flatten(details);
  }
};
RobustReportResult robust_report_result(const robust::RobustResult& r);
json robust_json(const robust::RobustResult& r);

// "plant_monte_carlo" and "delay": declared by the library (robust/plant_robustness.h).
json plant_perturbation_json(const robust::PlantPerturbationResult& r);
json delay_json(const robust::DelayResult& r);

// The report key "robust" of `robust-check`: the main check's report with "sweep" (when
// swept), "plant_monte_carlo" and "delay" (when run).
struct RobustRunExtras {
  std::optional<std::vector<RobustReportResult>> sweep;
  std::optional<robust::PlantPerturbationResult> plant_monte_carlo;
  std::optional<robust::DelayResult> delay;
  template <class A>
  void visit(A& a) {
    a.when("sweep", sweep, "the check at each F of robust.sweep, each a report of the keys above");
    a.when("plant_monte_carlo", plant_monte_carlo, "the plant Monte Carlo (robust.plant_perturbation)");
    a.when("delay", delay, "the input-delay tolerance (robust.delay)");
  }
};
// robust_json(run.result) with the run's extras written onto it.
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
