#include "estimation/prefilter.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "algebra/errors.h"

namespace rgeso::estimation {
namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

void PrefilterOptions::validate(double sample_time) const {
  if (!enabled) return;
  const double nyquist = kPi / sample_time;
  if (!std::isfinite(low) || low <= 0.0)
    throw InvalidArgument("anf.prefilter.low", "must be finite and > 0 rad/s, got " + format_value(low));
  if (!std::isfinite(high) || high <= low)
    throw InvalidArgument("anf.prefilter.high", "must be finite and > anf.prefilter.low, got " + format_value(high));
  if (high >= nyquist)
    throw InvalidArgument("anf.prefilter.high",
                          "must be below the Nyquist frequency pi/dT = " + format_value(nyquist) + " rad/s, got " + format_value(high));
}

double Biquad::filter(double x) {
  const double y = b[0] * x + s1;
  s1 = b[1] * x - a[1] * y + s2;
  s2 = b[2] * x - a[2] * y;
  return y;
}

double Biquad::gain(double omega, double sample_time) const {
  const std::complex<double> zi = std::polar(1.0, -omega * sample_time);  // z^-1
  const std::complex<double> num_v = b[0] + zi * (b[1] + zi * b[2]);
  const std::complex<double> den_v = a[0] + zi * (a[1] + zi * a[2]);
  return std::abs(num_v / den_v);
}

// Analog prototype 1/(s^2 + sqrt2 s + 1) (low-pass) or s^2/(...) (high-pass) with
// s = (1/K)(1 - z^-1)/(1 + z^-1), K = tan(omega_c dT / 2) (prewarping).
Biquad butterworth_lowpass(double cutoff, double sample_time) {
  const double k = std::tan(0.5 * cutoff * sample_time);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad q;
  q.b = {k * k * norm, 2.0 * k * k * norm, k * k * norm};
  q.a = {1.0, 2.0 * (k * k - 1.0) * norm, (1.0 - std::sqrt(2.0) * k + k * k) * norm};
  return q;
}

Biquad butterworth_highpass(double cutoff, double sample_time) {
  const double k = std::tan(0.5 * cutoff * sample_time);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad q;
  q.b = {norm, -2.0 * norm, norm};
  q.a = {1.0, 2.0 * (k * k - 1.0) * norm, (1.0 - std::sqrt(2.0) * k + k * k) * norm};
  return q;
}

BandPassPrefilter::BandPassPrefilter(const PrefilterOptions& options, double sample_time)
    : sample_time_(sample_time),
      highpass_(butterworth_highpass(options.low, sample_time)),
      lowpass_(butterworth_lowpass(options.high, sample_time)) {
  options.validate(sample_time);
}

double BandPassPrefilter::gain(double omega) const {
  return highpass_.gain(omega, sample_time_) * lowpass_.gain(omega, sample_time_);
}

}  // namespace rgeso::estimation
