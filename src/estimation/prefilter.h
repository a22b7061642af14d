// Optional band-pass prefilter in front of the ANF (RGESO paper, Section 4: "a band-pass
// filter is added before the disturbance estimation enters the ANF to eliminate the
// effects of the wide-band components"). The paper does not specify the filter; this
// one is a second-order Butterworth high-pass at `low` in series with a second-order
// Butterworth low-pass at `high`, both discretised by the bilinear transform with
// prewarping at their cut-off, so each section is exactly -3 dB at its cut-off.
// Conventions: see estimation/anf.h (rad/s, dT in s, ascending powers of z^-1).
#pragma once

#include <array>

#include "algebra/fields.h"

namespace rgeso::estimation {

struct PrefilterOptions {
  bool enabled = false;  // apply the band-pass before the ANF
  double low = 0.0;      // rad/s; high-pass cut-off, 0 < low < high (0 in a config: from the ranges)
  double high = 0.0;     // rad/s; low-pass cut-off, high < pi/dT (0 in a config: from the ranges)

  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "band-pass before the ANF");
    a("low", low, "high-pass cut-off; 0: half the lowest range bound", "rad/s", at_least(0).note("0 = from the ranges"));
    a("high", high, "low-pass cut-off; 0: min(twice the highest range bound, 0.9 pi/dT)", "rad/s",
      at_least(0).note("0 = from the ranges"));
  }

  // Only when enabled: 0 < low < high < pi/dT; throws InvalidArgument("anf.prefilter.<key>", ...).
  void validate(double sample_time) const;
};

// One second-order section b(z^-1)/a(z^-1), a[0] = 1, direct form II transposed.
struct Biquad {
  std::array<double, 3> b{1.0, 0.0, 0.0};  // numerator, ascending powers of z^-1
  std::array<double, 3> a{1.0, 0.0, 0.0};  // denominator, a[0] = 1
  double s1 = 0.0, s2 = 0.0;               // state

  double filter(double x);
  // |b(e^{-jw dT})/a(e^{-jw dT})| at omega [rad/s].
  double gain(double omega, double sample_time) const;
};

// Butterworth second-order sections (bilinear, prewarped at the cut-off).
Biquad butterworth_lowpass(double cutoff, double sample_time);
Biquad butterworth_highpass(double cutoff, double sample_time);

class BandPassPrefilter {
 public:
  BandPassPrefilter(const PrefilterOptions& options, double sample_time);
  double filter(double x) { return lowpass_.filter(highpass_.filter(x)); }
  // Steady-state gain at omega [rad/s].
  double gain(double omega) const;

 private:
  double sample_time_;
  Biquad highpass_;
  Biquad lowpass_;
};

}  // namespace rgeso::estimation
