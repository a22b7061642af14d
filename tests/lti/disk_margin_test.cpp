// The symmetric disk margin alpha = 1/||S - 1/2||_inf (docs/margins.md): closed forms
// for L = k/(s (s + 1)) and L = k/s, an independent dense-grid maximum for
// K/(s + 1)^3, the gain interval and phase of alpha, and the invariant that the disk's
// gain interval lies inside the classical gain margin.
#include <gtest/gtest.h>

#include <cmath>

#include "lti/frequency_response.h"
#include "lti/log_grid.h"
#include "test_util.h"

namespace rgeso {
namespace {

using test::Close;

Response sensitivity_of(std::function<cplx(cplx)> L) {
  return [L](double w) { return 1.0 / (1.0 + L(cplx(0.0, w))); };
}

// L = k/(s (s + 1)): S - 1/2 = (s^2 + s - k)/(2 (s^2 + s + k)), and with u = w^2,
// |S - 1/2|^2 = ((u + k)^2 + u)/(4 ((u - k)^2 + u)), whose derivative vanishes at u = k
// only: the peak is sqrt(4k + 1)/2 at w = sqrt(k), so alpha = 2/sqrt(4k + 1).
TEST(DiskMargin, SecondOrderLoopHasTheClosedForm) {
  for (double k : {0.3, 2.0, 10.0, 250.0}) {
    const Response S = sensitivity_of([k](cplx s) { return k / (s * (s + 1.0)); });
    const DiskMargin d = disk_margin(S, log_space(1e-3 * std::sqrt(k), 1e3 * std::sqrt(k), 301), 0.5);
    EXPECT_TRUE(Close(d.alpha, 2.0 / std::sqrt(4 * k + 1), 1e-10)) << "k = " << k;
    EXPECT_TRUE(Close(d.frequency, std::sqrt(k), 1e-6)) << "k = " << k;  // a flat maximum: 1e-6 in w is 1e-12 in value
    const double h = 0.5 * d.alpha;
    EXPECT_TRUE(Close(d.gain_high_db, 20 * std::log10((1 + h) / (1 - h)), 1e-12));
    EXPECT_TRUE(Close(d.gain_low_db, -d.gain_high_db, 1e-12));
    EXPECT_TRUE(Close(d.phase_deg, 2 * std::atan(h) * 180 / 3.14159265358979323846, 1e-12));
  }
}

// L = k/s: S - 1/2 = (s - k)/(2 (s + k)) is all-pass, |S - 1/2| = 1/2 at every w, so
// alpha = 2: the disk holds every positive gain (infinite interval), phase 90 deg.
TEST(DiskMargin, IntegratorLoopReachesAlphaTwo) {
  const Response S = sensitivity_of([](cplx s) { return 5.0 / s; });
  const DiskMargin d = disk_margin(S, log_space(1e-2, 1e3, 200), 0.5);
  EXPECT_TRUE(Close(d.alpha, 2.0, 1e-12));
  EXPECT_TRUE(std::isinf(d.gain_high_db) && d.gain_high_db > 0);
  EXPECT_TRUE(std::isinf(d.gain_low_db) && d.gain_low_db < 0);
  EXPECT_TRUE(Close(d.phase_deg, 90.0, 1e-12));
}

// K/(s + 1)^3: the refined peak against an independent brute-force maximum of |S - 1/2|
// on 200,000 log-spaced points (the brute force can only be lower, by its grid's
// curvature error), and the disk's gain interval inside the gain margin 20 log10(8/K)
// (the disk covers the real gains in it, so the loop tolerates them: the upper end of
// the interval cannot exceed the gain that destabilises).
TEST(DiskMargin, ThirdOrderLoopAgainstADenseGrid) {
  for (double K : {0.5, 2.0, 6.0}) {
    auto L = [K](cplx s) { return K / ((s + 1.0) * (s + 1.0) * (s + 1.0)); };
    const Response S = sensitivity_of(L);
    const DiskMargin d = disk_margin(S, log_space(1e-3, 1e3, 301), 0.5);
    double brute = 0.5;
    const int n = 200000;
    for (int i = 0; i <= n; ++i) {
      const double w = std::pow(10.0, -3.0 + 6.0 * i / n);
      brute = std::max(brute, std::abs(S(w) - 0.5));
    }
    EXPECT_LE(brute, 1.0 / d.alpha * (1 + 1e-12)) << "K = " << K;
    // The grid's step is 1.6e-4 relative in w; near K = 6 (GM 2.5 dB) the peak is sharp
    // enough that the grid's maximum is ~2e-8 below the top.
    EXPECT_TRUE(Close(1.0 / d.alpha, brute, 1e-6)) << "K = " << K;
    EXPECT_LE(d.gain_high_db, 20 * std::log10(8.0 / K) + 1e-9) << "K = " << K;
  }
}

TEST(DiskMargin, FromAlphaEdgeCases) {
  const DiskMargin none = disk_margin_from_alpha(0.0, 0.0);
  EXPECT_EQ(none.gain_low_db, 0.0);
  EXPECT_EQ(none.gain_high_db, 0.0);
  EXPECT_EQ(none.phase_deg, 0.0);
  const DiskMargin big = disk_margin_from_alpha(3.0, 1.0);
  EXPECT_TRUE(std::isinf(big.gain_high_db));
  EXPECT_TRUE(Close(big.phase_deg, 2 * std::atan(1.5) * 180 / 3.14159265358979323846, 1e-12));
}

}  // namespace
}  // namespace rgeso
