// One point of a gain table: the whole `tune` (problem (52) with every goal of the
// spec, the independent re-check, margins, the robust check of the result) or the
// analysis of a given design, on a parsed config; on the sampled-data loop when the
// config gives a sampling frequency. A point's result depends only on its problem (no state is carried from one
// point to the next), so sharded, threaded and serial runs agree (docs/batch.md).
// Units: rad/s, dB, seconds.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "implementation/options.h"
#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "robust/robust_check.h"
#include "table/options.h"
#include "tuning/options.h"
#include "tuning/tune.h"

namespace rgeso::table {

// What a point's config asks for.
struct PointProblem {
  Mode mode = Mode::tune;
  LoopStructure loop;
  std::vector<Disturbance> disturbances;
  std::optional<Spec> spec;              // required for tune
  std::vector<double> resonance_omegas;  // where the resonances of `design` sit
  std::optional<ObserverDesign> design;  // margins: the design analysed; tune: an extra start
  tuning::TuningOptions tuning;
  std::vector<Disturbance> robust_ranges;  // the family of the robust check
  robust::RobustOptions robust;
  // With a sampling frequency: the point on the sampled-data loop (docs/digital.md), as
  // `tune` and `export` do: tune mode tunes on it (the continuous tune, then the sampled
  // one with the config's controller gains), margins mode analyses the design on it; the
  // analysis and constraints are the sampled loop's, and no robust check (value sets are
  // continuous; a robust goal is refused).
  std::optional<implementation::ImplementationOptions> sampled;
};

// The verdict of a point, worst first when several apply.
enum class PointStatus {
  ok,             // every requirement holds
  failed,         // the tuner produced no design (codes in the tuning result)
  infeasible,     // the tuner found no design meeting the spec (least-violating one kept)
  unstable,       // the closed loop is unstable
  spec_violated,  // a constraint of the spec fails on re-check
  not_robust,     // robust check: not_robust
  inconclusive,   // robust check: inconclusive
};
std::string to_string(PointStatus s);

struct PointResult {
  Mode mode = Mode::tune;
  std::optional<tuning::Result> tuning;  // tune mode
  std::optional<ClosedLoop> loop;        // the design's closed loop (absent when failed)
  std::optional<LoopAnalysis> analysis;
  std::vector<ConstraintValue> constraints;
  std::optional<robust::RobustResult> robust;  // tune mode, stable loop with resonances
  PointStatus status = PointStatus::failed;
};

// Evaluates one point. Throws what the library throws (InvalidArgument for a bad
// problem, NumericalError when a result cannot be trusted).
PointResult evaluate_point(const PointProblem& p);

// The status of a result from its parts (exposed for tests).
PointStatus point_status(const PointResult& r);

}  // namespace rgeso::table
