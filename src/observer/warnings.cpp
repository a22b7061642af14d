#include "observer/warnings.h"

#include <cmath>
#include <cstdio>

namespace rgeso {

namespace {
std::string fixed(double x, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
}  // namespace

std::vector<std::string> robustness_warnings(const LoopAnalysis& a) {
  std::vector<std::string> w;
  const Margins& m = a.margins;
  // A negative phase margin is worse than a small positive one: the test is signed.
  if (m.phase_margin_deg && *m.phase_margin_deg < kWarnPhaseMarginDeg)
    w.push_back("phase margin " + fixed(*m.phase_margin_deg, "%.2f") + " deg is below 30 deg");
  const double mm = 1.0 / a.sensitivity_peak.gain;
  if (mm < kWarnModulusMargin)
    w.push_back("modulus margin min|1 + L| = " + fixed(mm, "%.3f") + " (||S||_inf = " +
                fixed(20 * std::log10(a.sensitivity_peak.gain), "%.1f") + " dB at " +
                fixed(a.sensitivity_peak.frequency, "%.0f") + " rad/s) is below 0.5: the loop is close to instability");
  return w;
}

}  // namespace rgeso
