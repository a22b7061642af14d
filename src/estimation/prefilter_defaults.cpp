#include "estimation/prefilter_defaults.h"

#include <algorithm>

namespace rgeso::estimation {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double default_prefilter_low(const FrequencyBounds& bounds) {
  return 0.5 * *std::min_element(bounds.omega_min.begin(), bounds.omega_min.end());
}

double default_prefilter_high(const FrequencyBounds& bounds, double sample_time) {
  const double nyquist = kPi / sample_time;
  return std::min(2.0 * *std::max_element(bounds.omega_max.begin(), bounds.omega_max.end()), 0.9 * nyquist);
}

}  // namespace rgeso::estimation
