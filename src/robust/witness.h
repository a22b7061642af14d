// The witness search of the robust check (docs/robust.md, "Budget rule"): a local
// search for a member of the family with a closed-loop pole in the closed right
// half-plane. It proves nothing; it turns an uncovered band into `not_robust` when the
// band holds an unstable member. Frequencies in rad/s.
#pragma once

#include <functional>
#include <vector>

#include "observer/loop.h"
#include "robust/value_set.h"

namespace rgeso::robust {

// A member's resonance frequencies -> its spectral abscissa (max Re of its poles).
using Abscissa = std::function<double(const std::vector<double>&)>;

// H = -1 solved for t_k with the other resonances at w (H is Moebius in t_k): the w_k
// whose member has Gc(jv) closest to zero, w_k^2 = v (Re t + v), clipped to [lo, hi].
double closest_along(const ClosedLoop& loop, const std::vector<double>& w, std::size_t k, double v, double lo, double hi);

// Maximises the spectral abscissa over `box` from `start` (and, per resonance, the
// member closest_along at frequency v, when v > 0): coordinate sweeps of a 9-point
// scan and golden-section refinement. Stops at the first member with abscissa >= 0 and
// returns it; else returns the best member found.
std::vector<double> search_unstable(const ClosedLoop& loop, const FrequencyBox& box, double v, std::vector<double> start,
                                    const Abscissa& abscissa);

}  // namespace rgeso::robust
