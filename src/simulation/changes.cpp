#include "simulation/changes.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"

namespace rgeso::simulation {

std::vector<Change> schedule_changes(const DisturbanceSignal& s, double start_frequency) {
  std::vector<Change> out;
  const std::vector<double>& f = s.frequencies;
  if (f.empty()) return out;
  const bool linear = s.interpolation == Interpolation::linear;
  const bool ramp_at_0 = linear && f.size() > 1 && f[1] != f[0];
  if (f[0] != start_frequency && !ramp_at_0) out.push_back({0.0, 0.0, start_frequency, f[0], ChangeKind::step});
  for (std::size_t i = 1; i < f.size(); ++i) {
    if (f[i] == f[i - 1]) continue;
    if (linear) {
      out.push_back({s.times[i - 1], s.times[i], f[i - 1], f[i], ChangeKind::ramp});
    } else {
      out.push_back({s.times[i], s.times[i], f[i - 1], f[i], ChangeKind::step});
    }
  }
  return out;
}

namespace {

double rms_ratio_db(const std::vector<double>& e, const std::vector<double>& d, std::size_t a, std::size_t b) {
  double se = 0.0, sd = 0.0;
  for (std::size_t k = a; k < b; ++k) {
    se += e[k] * e[k];
    sd += d[k] * d[k];
  }
  return sd > 0.0 ? 10.0 * std::log10(se / sd) : std::nan("");
}

}  // namespace

std::vector<ChangeFigures> measure_changes(const std::vector<Change>& changes, const std::vector<double>& t,
                                           const std::vector<double>& true_frequency,
                                           const std::vector<double>& in_use, const std::vector<double>& residual,
                                           const std::vector<double>& disturbance, double tolerance) {
  const std::size_t n = t.size();
  if (true_frequency.size() != n || in_use.size() != n || residual.size() != n || disturbance.size() != n)
    throw InvalidArgument("traces", "t, true frequency, frequency in use, residual and disturbance need one value per sample");
  auto first_at = [&](double time) {
    return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin());
  };
  auto error = [&](std::size_t k) { return std::abs(in_use[k] - true_frequency[k]) / true_frequency[k]; };
  std::vector<ChangeFigures> out;
  for (std::size_t c = 0; c < changes.size(); ++c) {
    ChangeFigures fig;
    fig.change = changes[c];
    const std::size_t a = first_at(changes[c].time_s);
    const std::size_t b = c + 1 < changes.size() ? first_at(changes[c + 1].time_s) : n;  // [a, b)
    if (changes[c].kind == ChangeKind::ramp) {
      const std::size_t e = std::min(b, first_at(changes[c].end_s) + 1);
      double lag = 0.0;
      for (std::size_t k = a; k < e; ++k) lag = std::max(lag, error(k));
      if (e > a) fig.max_lag = lag;
    }
    // NaN in use is outside the band (the comparison is false).
    auto in_band = [&](std::size_t k) { return error(k) <= tolerance; };
    if (b > a && in_band(b - 1)) {
      std::size_t k = b - 1;
      while (k > a && in_band(k - 1)) --k;
      fig.settled = true;
      fig.settling_time_s = std::max(0.0, t[k] - changes[c].time_s);
      fig.attenuation_db = rms_ratio_db(residual, disturbance, k, b);
    }
    out.push_back(fig);
  }
  return out;
}

}  // namespace rgeso::simulation
