// Noise-free convergence of the three estimators (issue 5): started within 20 % of the true
// frequencies, constant lambda = 0.99 and gamma = 0.95, one and three sinusoids, final
// relative error below 0.1 %. Oracle: the known frequencies of the test signal.
//
// P(0) is not part of that specification. With P(0) = 1000 I (Table 1) the first samples,
// while the filters' zero initial state is still decaying, give Newton-sized jumps that
// throw the estimates far outside the 20 % neighbourhood (docs/anf.md, "Noise-free
// convergence", has the table over P(0)); these tests use P(0) = 1e-3 I so that they test
// the local convergence the specification is about.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algebra/errors.h"
#include "estimation/anf.h"
#include "estimation/cascaded_anf.h"
#include "estimation/prefilter.h"

namespace rgeso::estimation {
namespace {

constexpr double kTolerance = 1e-3;  // 0.1 % (issue 5)

double final_relative_error(Method method, const std::vector<double>& omega, double start_factor,
                            AnfOptions o = AnfOptions{}, std::size_t samples = 10000) {
  o.lambda_0 = o.lambda_inf = 0.99;
  o.gamma_0 = o.gamma_inf = 0.95;
  o.p_0 = 1e-3;
  std::vector<double> w0;
  w0.reserve(omega.size());
  for (double w : omega) w0.push_back(start_factor * w);
  auto est = make_estimator(method, o, w0);
  for (std::size_t k = 0; k < samples; ++k) {
    double v = 0.0;
    for (double w : omega) v += std::sin(w * static_cast<double>(k) * o.sample_time);
    est->update(v);
  }
  const auto f = est->sorted_frequencies();
  double worst = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) worst = std::max(worst, std::abs(f[i] - omega[i]) / omega[i]);
  return std::isfinite(worst) ? worst : INFINITY;
}

class NoiseFree : public ::testing::TestWithParam<Method> {};

TEST_P(NoiseFree, OneSinusoidFromTwentyPercentAboveAndBelow) {
  for (double start : {1.2, 0.8})
    EXPECT_LT(final_relative_error(GetParam(), {200.0}, start), kTolerance) << "start factor " << start;
}

TEST_P(NoiseFree, ThreeSinusoidsOfSection61FromTwentyPercentAboveAndBelow) {
  // Section 6.1 signal: m_i = 1, omega_i = 200 i rad/s.
  for (double start : {1.2, 0.8})
    EXPECT_LT(final_relative_error(GetParam(), {200.0, 400.0, 600.0}, start), kTolerance) << "start factor " << start;
}

INSTANTIATE_TEST_SUITE_P(AllMethods, NoiseFree,
                         ::testing::Values(Method::rlm, Method::sgn, Method::cascaded_rpe),
                         [](const ::testing::TestParamInfo<Method>& param_info) { return to_string(param_info.param); });

TEST(NoiseFree, ThreeSinusoidsWithPrefilter) {
  // The band-pass (Section 4) changes amplitudes and phases, not frequencies.
  AnfOptions o;
  o.prefilter.enabled = true;
  o.prefilter.low = 100.0;
  o.prefilter.high = 1200.0;
  EXPECT_LT(final_relative_error(Method::sgn, {200.0, 400.0, 600.0}, 1.2, o), kTolerance);
}

TEST(NoiseFree, PrintedCascadedGradientDoesNotConverge) {
  // The closed form printed in A(36) is not -d eps / d a (docs/anf.md); taken literally it
  // drifts away from a single sinusoid that the exact gradient locks onto.
  AnfOptions o;
  o.cascaded_gradient = CascadedGradient::printed;
  EXPECT_GT(final_relative_error(Method::cascaded_rpe, {200.0}, 1.2, o), 0.05);
  EXPECT_LT(final_relative_error(Method::cascaded_rpe, {200.0}, 1.2), kTolerance);
}

TEST(Prefilter, ButterworthSectionsAreMinus3dBAtCutoffAndBlockDcAndNyquist) {
  const double dt = 1e-3, pi = 3.14159265358979323846;
  const Biquad lp = butterworth_lowpass(1200.0, dt), hp = butterworth_highpass(100.0, dt);
  EXPECT_NEAR(lp.gain(1200.0, dt), 1.0 / std::sqrt(2.0), 1e-12);  // prewarped bilinear: exact at cut-off
  EXPECT_NEAR(hp.gain(100.0, dt), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(lp.gain(0.0, dt), 1.0, 1e-12);
  EXPECT_NEAR(hp.gain(pi / dt, dt), 1.0, 1e-12);
  EXPECT_LT(hp.gain(0.0, dt), 1e-12);
  EXPECT_LT(lp.gain(pi / dt, dt), 1e-12);
  // The time-domain filter has that gain: steady-state amplitude of a 400 rad/s sinusoid.
  PrefilterOptions po{true, 100.0, 1200.0};
  BandPassPrefilter bp(po, dt);
  double peak = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double y = bp.filter(std::sin(400.0 * k * dt));
    if (k > 15000) peak = std::max(peak, std::abs(y));
  }
  EXPECT_NEAR(peak, bp.gain(400.0), 2e-3);  // sampled peak of a 0.4 rad/sample sinusoid
}

TEST(Prefilter, RejectsBadEdges) {
  PrefilterOptions po{true, 500.0, 400.0};
  EXPECT_THROW(po.validate(1e-3), InvalidArgument);
  po = PrefilterOptions{true, 100.0, 4000.0};  // above pi/dT = 3141.6
  EXPECT_THROW(po.validate(1e-3), InvalidArgument);
  po = PrefilterOptions{false, 500.0, 400.0};  // not checked when disabled
  EXPECT_NO_THROW(po.validate(1e-3));
}

}  // namespace
}  // namespace rgeso::estimation
