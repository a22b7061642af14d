// The `compare` run as library code (docs/compare.md, docs/tuning.md "Comparison"): the
// RGESO against GESO_1..4 of (62) with the bandwidths of (66), or, with a list of
// methods, one method-neutral row per method (rgeso, geso, bsf, dob); in both, the
// RGESO's own analysis and its constraints.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "comparison/comparison.h"
#include "comparison/geso.h"
#include "observer/analysis.h"
#include "observer/spec.h"

namespace rgeso::workflow {

struct CompareRequest {
  // The RGESO (structure, design), its disturbances and spec; the bsf and dob inputs of
  // the methods that need them.
  comparison::Context context;
  std::vector<double> resonance_frequencies;        // where the spec's S_i, P_i sit
  std::optional<std::vector<std::string>> methods;  // nullopt: GESO_1..4 against the RGESO
};

struct CompareRun {
  LoopAnalysis analysis;                     // the RGESO loop's
  std::vector<ConstraintValue> constraints;  // the spec's, on the RGESO
  std::vector<comparison::Row> rows;         // with methods
  std::vector<double> band_fractions;        // with methods: the P_i bands
  std::optional<comparison::CompareResult> observers;  // without methods

  // The RGESO meets its spec and every compared loop is stable.
  bool ok() const;
};

CompareRun run_compare(const CompareRequest& request);

// "rgeso,bsf" -> {rgeso, bsf} (spaces ignored); InvalidArgument("methods") for an empty name.
std::vector<std::string> split_methods(const std::string& list);

}  // namespace rgeso::workflow
