// The robust-check outputs (docs/robust.md): the report key "robust", the Markdown
// summary, the CSV of value-set hull vertices and the SVG of the value sets (the paper's
// Figure 5 with a zoom on the closest approach). Strings only; the app writes the files.
// Units: rad/s, seconds; value-set coordinates are normalised by the nominal member
// (dimensionless); non-finite numbers are written as null.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "robust/plant_robustness.h"
#include "robust/robust_check.h"

namespace rgeso::io {

// The report key "robust": verdict, variation, certified_variation, min_margin,
// critical_frequency and the diagnostics of docs/robust.md.
json robust_json(const robust::RobustResult& r);
json plant_perturbation_json(const robust::PlantPerturbationResult& r);
json delay_json(const robust::DelayResult& r);

// Frequencies at which the value sets are drawn and tabulated: log-spaced over the
// certified grid's span plus a dense cluster around the critical frequency.
std::vector<double> value_set_plot_frequencies(const robust::RobustResult& r, int count = 120);

// CSV: frequency,kind,index,re,im,margin,tolerance with kind = hull (hull vertices in
// counter-clockwise order) or vertex (the 2^N vertex values), one block per frequency.
std::string value_set_csv(const std::vector<robust::ValueSetSample>& samples);

// SVG like Figure 5: left, the hulls at every sampled frequency (coloured by frequency)
// with the origin marked; right, a zoom on the origin at the closest approach.
std::string value_set_svg(const std::vector<robust::ValueSetSample>& samples, double critical_frequency,
                          const std::string& title);

// report.md section and the stdout summary.
std::string robust_markdown(const robust::RobustResult& r, const std::vector<robust::RobustResult>& sweep,
                            const std::optional<robust::PlantPerturbationResult>& mc,
                            const std::optional<robust::DelayResult>& delay);
std::string robust_summary(const robust::RobustResult& r, const std::vector<robust::RobustResult>& sweep,
                           const std::optional<robust::PlantPerturbationResult>& mc,
                           const std::optional<robust::DelayResult>& delay);

}  // namespace rgeso::io
