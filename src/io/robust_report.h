// The robust-check outputs (docs/robust.md): the report key "robust", the Markdown
// summary and the CSV of value-set hull vertices (the SVG of the value sets is in
// io/plots.h, the frequencies they are sampled at in robust/value_set_plot.h). Strings
// only; the app writes the files.
// Units: rad/s, seconds; value-set coordinates are normalised by the nominal member
// (dimensionless); non-finite numbers are written as null.
#pragma once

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

// The report key "robust": the summary above with the ranges, coverage, uncovered bands,
// worst case and counter-example of docs/robust.md.
json robust_json(const robust::RobustResult& r);
json plant_perturbation_json(const robust::PlantPerturbationResult& r);
json delay_json(const robust::DelayResult& r);
// The report key "robust" of `robust-check`: robust_json of the main check with "sweep"
// (when swept), "plant_monte_carlo" and "delay" (when run).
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
