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

// The report key "robust": verdict, variation, certified_variation, min_margin,
// critical_frequency and the diagnostics of docs/robust.md.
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
