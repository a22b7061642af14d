// The robust check as `robust-check` runs it (docs/robust.md): the value-set check of the
// disturbance-frequency family, the optional sweep of the variation, the plant Monte
// Carlo and the delay tolerance, from the options of the config's "robust" section.
// Frequencies in rad/s, delays in seconds.
#pragma once

#include <optional>
#include <vector>

#include "algebra/fields.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "robust/plant_robustness.h"
#include "robust/robust_check.h"

namespace rgeso::workflow {

// `sweep`: {"from": F1, "to": F2, "step": S}, also check every F1 + k S <= F2.
struct SweepRange {
  double from = 0.0, to = 0.0, step = 0.0;
  template <class Archive>
  void visit(Archive& a) {
    a("from", from, "first F", "1", in_right_open(0, 1).required());
    a("to", to, "last F, at least from", "1", in_right_open(0, 1).required());
    a("step", step, "step of F (at most 1000 points)", "1", above(0).required());
  }
};

// What the "robust" section sets (every key optional; docs/robust.md).
struct RobustRunOptions {
  std::optional<double> variation;        // F: ranges f_i (1 -+ F) instead of min/max
  std::optional<SweepRange> sweep_range;  // as given in the config
  std::vector<double> sweep;              // the F values to check (config or --sweep)
  robust::RobustOptions options;
  std::optional<robust::PlantPerturbationOptions> perturbation;
  bool delay = true;
  robust::DelayOptions delay_options;

  template <class Archive>
  void visit(Archive& a) {
    a("variation", variation, "ranges f_i (1 -+ F) instead of the disturbances' min/max", "1", in_right_open(0, 1));
    a.section("sweep", sweep_range, "also check every F = from + k step <= to (report key robust.sweep)");
    a.flatten(options);
    a.section("plant_perturbation", perturbation, "plant Monte Carlo (Section 6.3)");
    a("delay", delay, "delay tolerance vs delay margin");
    a.flatten(delay_options);
  }
};

// The family the robust check covers: the ranges f_i (1 -+ F) when `variation` holds F,
// else the disturbances' own min/max.
std::vector<Disturbance> robust_ranges(const std::vector<Disturbance>& disturbances,
                                       const std::optional<double>& variation);

struct RobustRun {
  std::vector<Disturbance> ranges;  // the family of `result`
  robust::RobustResult result;
  std::vector<robust::RobustResult> sweep;  // one per options.sweep entry, in order
  std::optional<robust::PlantPerturbationResult> monte_carlo;
  std::optional<robust::DelayResult> delay;
  // robustly_stable, and every perturbed plant stable when the Monte Carlo ran.
  bool ok() const;
};

// The whole check. The sweep's entries skip the certified-variation bisection and carry
// the main check's certified variation (the same number for every entry).
RobustRun run_robust(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                     const RobustRunOptions& options);

// The robust check of a tuned design (`tune`, gain-table points): over the robust goal's
// box when `spec` has one, else over robust_ranges(disturbances, variation).
robust::RobustResult check_tuned_design(const ClosedLoop& loop, const Spec* spec,
                                        const std::vector<Disturbance>& disturbances,
                                        const std::optional<double>& variation, const robust::RobustOptions& options);

}  // namespace rgeso::workflow
