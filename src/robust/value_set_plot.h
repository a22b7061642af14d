// Where the value sets of a robust check are drawn and tabulated (value_sets.svg,
// value_sets.csv): log-spaced over the span the check certified frequency by frequency,
// [max(1, low_end), min(1e5, high_start)] rad/s, plus 21 frequencies within +-3 % of the
// critical frequency, where the origin comes closest to a hull.
#pragma once

#include <vector>

#include "robust/robust_check.h"

namespace rgeso::robust {

// `count` log-spaced frequencies (rad/s) plus the cluster, sorted, without duplicates.
// When the certified span is empty, [1, 1e4] rad/s.
std::vector<double> value_set_plot_frequencies(const RobustResult& r, int count = 120);

}  // namespace rgeso::robust
