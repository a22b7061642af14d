// The `tune` run as library code (docs/tuning.md, docs/digital.md): the tuner on the
// continuous loop, then, on an rgeso loop, the robust check of the tuned design (the
// tuner gets kTunerShare of tuning.max_seconds, the check the rest, so the budget bounds
// the whole run); or, with a sampling frequency, the solve on the sampled-data loop
// seeded by the continuous design (a given rate, or the search for the lowest one).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "digital/sampled_tune.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "robust/robust_check.h"
#include "tuning/options.h"
#include "tuning/tune.h"
#include "workflow/export_run.h"
#include "workflow/robust_run.h"

namespace rgeso::workflow {

// Share of tuning.max_seconds the tuner may spend when the robust check of its result
// follows.
inline constexpr double kTunerShare = 0.8;

struct TuneRequest {
  LoopStructure loop;
  std::vector<Disturbance> disturbances;
  Spec spec;
  std::optional<ObserverDesign> start;  // an extra start (the config's design)
  tuning::TuningOptions tuning;         // progress and stop hooks included
  RobustRunOptions robust;              // the robust goal's certificate and the tuned design's check
  // On the sampled-data loop: the implementation options with the rate (nullopt with
  // auto_rate: the search for the lowest rate).
  std::optional<implementation::ImplementationOptions> sampled;
  bool auto_rate = false;
  std::function<void(const tuning::Result&)> on_tuned;  // after each tuner run (may be empty)
};

struct TuneRun {
  tuning::Result continuous;                    // the tuner on the continuous loop
  std::optional<robust::RobustResult> robust;   // continuous: the tuned design's robust check
  std::optional<digital::SampledResult> sampled;  // with a rate: the design on the sampled loop
  std::optional<digital::RateSearch> search;      // auto rate: the search (sampled is its best)
  bool on_sampled_loop = false;

  // A design that meets every requirement: continuous, verified (budget_ended and feasible
  // count), stable, every constraint met and the robust check certified where it ran;
  // sampled, the sampled design verified and, with a search, a passing rate found.
  bool ok() const;
};

// The tuner alone on the request's spec from its start, with request.tuning and the robust
// goal's certificate from request.robust.options; calls on_tuned.
tuning::Result run_tuner(const TuneRequest& request);

// The tuner (its budget shared as above), then the steps above. InvalidArgument for a spec the sampled-data loop
// cannot take (digital::check_sampled_spec).
TuneRun run_tune(TuneRequest request);

// The sampled design as export sees it: the continuous and sampled analyses side by side.
ExportRun export_view(const digital::SampledResult& r, implementation::ImplementationOptions options);

}  // namespace rgeso::workflow
