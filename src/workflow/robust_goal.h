// The spec's robust goal (docs/tuning.md, "Robust goal"): the box of disturbance
// frequencies it certifies and the certificate tuning::tune calls on each candidate.
// Frequencies in rad/s.
#pragma once

#include <vector>

#include "observer/loop.h"
#include "observer/spec.h"
#include "robust/robust_check.h"
#include "tuning/tune.h"

namespace rgeso::workflow {

// The box of the spec's robust goal: the disturbances' ranges (spec.robust_variation =
// "ranges") or +-F about their frequencies (spec.robust_variation = F).
std::vector<Disturbance> robust_goal_box(const Spec& spec, const std::vector<Disturbance>& disturbances);

// The robust goal's certificate for tuning::tune: robust::check_family over `box` with
// `options` (without the certified-variation bisection); the critical member is the
// check's worst-case member.
tuning::Certifier robust_goal_certifier(const std::vector<Disturbance>& box, const robust::RobustOptions& options);

// The certifier of `spec` (empty when the spec has no robust goal).
tuning::Certifier certifier_of(const Spec& spec, const std::vector<Disturbance>& disturbances,
                               const robust::RobustOptions& options);

}  // namespace rgeso::workflow
