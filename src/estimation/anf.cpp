#include "estimation/anf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "algebra/errors.h"
#include "estimation/cascaded_anf.h"
#include "estimation/direct_anf.h"

namespace rgeso::estimation {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* field, const std::string& rule, double value) {
  if (!ok) throw InvalidArgument(field, rule + ", got " + format_value(value));
}

}  // namespace

Method method_from_string(const std::string& name) { return enum_value(kMethodNames, name, "anf.methods"); }


CascadedGradient cascaded_gradient_from_string(const std::string& name) {
  return enum_value(kCascadedGradientNames, name, "anf.cascaded_gradient");
}

void AnfOptions::validate() const {
  check_fields(*this, "anf");
  prefilter.validate(sample_time);
}

double fold_theta(double theta) {
  if (!std::isfinite(theta)) return std::numeric_limits<double>::quiet_NaN();
  double r = std::fmod(theta, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  if (r > kPi) r = 2.0 * kPi - r;
  return r;
}

FrequencyEstimator::FrequencyEstimator(const AnfOptions& options, const std::vector<double>& omega_initial,
                                       const FrequencyBounds& bounds)
    : sample_time_(options.sample_time) {
  options.validate();
  if (omega_initial.empty()) throw InvalidArgument("omega_initial", "needs at least one frequency");
  for (double w : omega_initial) require(std::isfinite(w), "omega_initial", "must be finite", w);
  if (options.supervision) {
    const std::size_t n = omega_initial.size();
    if (bounds.omega_min.size() != n || bounds.omega_max.size() != n)
      throw InvalidArgument("anf.bounds", "supervision needs one omega_min and one omega_max per notch (" +
                                          std::to_string(n) + ")");
    const double nyquist = kPi / options.sample_time;
    for (std::size_t i = 0; i < n; ++i) {
      require(std::isfinite(bounds.omega_min[i]) && bounds.omega_min[i] >= 0.0, "anf.bounds.omega_min",
              "must be finite and >= 0 rad/s", bounds.omega_min[i]);
      require(std::isfinite(bounds.omega_max[i]) && bounds.omega_max[i] >= bounds.omega_min[i], "anf.bounds.omega_max",
              "must be finite and >= omega_min", bounds.omega_max[i]);
      require(bounds.omega_max[i] <= nyquist, "anf.bounds.omega_max",
              "must be <= pi/dT = " + format_value(nyquist) + " rad/s", bounds.omega_max[i]);
    }
  }
  if (options.prefilter.enabled) prefilter_ = std::make_unique<BandPassPrefilter>(options.prefilter, sample_time_);
}

void FrequencyEstimator::update(double v) {
  ++samples_;
  step(prefilter_ ? prefilter_->filter(v) : v);
}

std::vector<double> FrequencyEstimator::frequencies() const {
  std::vector<double> w = theta();
  for (double& x : w) x = fold_theta(x) / sample_time_;
  return w;
}

std::vector<double> FrequencyEstimator::sorted_frequencies() const {
  std::vector<double> w = frequencies();
  // NaN (a diverged estimate) sorts last.
  std::sort(w.begin(), w.end(), [](double x, double y) {
    if (std::isnan(x)) return false;
    if (std::isnan(y)) return true;
    return x < y;
  });
  return w;
}

std::unique_ptr<FrequencyEstimator> make_estimator(Method method, const AnfOptions& options,
                                                   const std::vector<double>& omega_initial,
                                                   const FrequencyBounds& bounds) {
  switch (method) {
    case Method::rlm: return std::make_unique<RlmAnf>(options, omega_initial, bounds);
    case Method::sgn: return std::make_unique<SgnAnf>(options, omega_initial, bounds);
    case Method::cascaded_rpe: return std::make_unique<CascadedRpeAnf>(options, omega_initial, bounds);
  }
  throw InvalidArgument("method", "unknown method");
}

}  // namespace rgeso::estimation
