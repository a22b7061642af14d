#include "lti/log_grid.h"

#include <algorithm>
#include <cmath>

namespace rgeso {

std::vector<double> log_space(double lo, double hi, int n) {
  n = std::max(2, n);
  std::vector<double> g;
  g.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  g.front() = lo;
  g.back() = hi;
  return g;
}

std::vector<double> log_grid(double lo, double hi, int per_decade) {
  return log_space(lo, hi, static_cast<int>(std::ceil(std::log10(hi / lo) * per_decade)) + 1);
}

}  // namespace rgeso
