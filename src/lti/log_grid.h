// Logarithmically spaced frequency grids (rad/s, or any positive quantity).
#pragma once

#include <vector>

namespace rgeso {

// n >= 2 points lo (1 + ...) hi with a constant ratio (hi/lo)^(1/(n-1)); the ends are
// exactly lo and hi. Needs 0 < lo <= hi.
std::vector<double> log_space(double lo, double hi, int n);

// log_space with at least `per_decade` points per decade: n = max(2, ceil(log10(hi/lo)
// per_decade) + 1).
std::vector<double> log_grid(double lo, double hi, int per_decade);

}  // namespace rgeso
