#include "robust/value_set_plot.h"

#include <algorithm>
#include <cmath>

#include "lti/log_grid.h"

namespace rgeso::robust {

std::vector<double> value_set_plot_frequencies(const RobustResult& r, int count) {
  double lo = std::max(1.0, r.coverage.low_end), hi = std::min(1e5, r.coverage.high_start);
  if (!(hi > lo)) {
    lo = 1.0;
    hi = 1e4;
  }
  std::vector<double> v = log_space(lo, hi, count);
  if (r.critical_frequency > 0 && std::isfinite(r.critical_frequency))
    for (int i = -10; i <= 10; ++i) v.push_back(r.critical_frequency * (1.0 + 0.003 * i));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace rgeso::robust
