// The export as `rgeso-tune export` runs it (docs/implementation.md): the continuous
// analysis, the sampling frequency (given, checked against the Nyquist bound, or the
// lowest passing one found), the discrete controller with its sampled-data analysis
// beside the continuous one, and with precision float the loop with rounded
// coefficients. No files: the generated code and the report are io's and the app's.
// Units: Hz for sampling frequencies, rad/s, seconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "implementation/anf_export.h"
#include "implementation/controller.h"
#include "implementation/export.h"
#include "implementation/options.h"
#include "implementation/sampled_data.h"
#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"

namespace rgeso::workflow {

// Everything one export found.
struct ExportRun {
  implementation::ImplementationOptions options;  // sampling_frequency_hz filled in
  LoopAnalysis continuous;
  std::vector<ConstraintValue> continuous_constraints;
  implementation::DiscreteController controller;
  implementation::SampledAnalysis sampled;
  implementation::Degradation degradation;
  std::optional<implementation::SearchResult> search;      // --fs auto
  std::optional<implementation::SampledAnalysis> rounded;  // precision float: coefficients rounded
  implementation::Degradation rounded_degradation;
  std::vector<implementation::SectionShift> shifts;  // precision float
  std::vector<std::string> warnings;                 // filled by the caller (io::float_warnings, ...)
  implementation::SectionForm section_form = implementation::SectionForm::direct;  // resolved (auto decided)
  std::optional<implementation::AnfExport> anf;  // the ANF exported beside the controller (caller's)

  // The sampled loop (and the rounded one) keep what the continuous loop meets, and
  // --fs auto found a rate.
  bool ok() const;
};

// `options` as validated (sampling_frequency_hz absent: --fs auto). `spec` may be null
// (no constraints); `resonance_frequencies` are where the design's resonances sit.
// Throws InvalidArgument("implementation.sampling_frequency_hz") when a given f_s puts
// the Nyquist frequency at or below the highest disturbance, resonance or constraint
// frequency.
ExportRun run_export(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances, const Spec* spec,
                     const std::vector<double>& resonance_frequencies, implementation::ImplementationOptions options);

}  // namespace rgeso::workflow
