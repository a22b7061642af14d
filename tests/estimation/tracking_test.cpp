// Tracking by the direct ANF (docs/anf.md, "Tracking"). Oracles: the known frequency of a
// noiseless sine; the linearised time constant of a recursive least-squares fit with
// forgetting lambda (the weight left on the data before a step decays as lambda^n, so the
// error falls to a fraction f of the step after n = ln f / ln lambda samples); the scale
// invariance of a dimensionless damping (the same estimates for amplitudes 1 and 1e-3);
// and the supervision (46) leaving a bound when the truth is inside.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/anf.h"
#include "estimation/direct_anf.h"

namespace rgeso::estimation {
namespace {

constexpr double kDt = 1e-3;

AnfOptions steady(double lambda, double gamma) {
  AnfOptions o;
  o.sample_time = kDt;
  o.lambda_0 = o.lambda_inf = lambda;
  o.gamma_0 = o.gamma_inf = gamma;
  o.p_0 = 1e-3;
  return o;
}

// Samples after k0 until the error stays within `fraction` of the step dw.
struct StepRun {
  double before = 0.0;       // estimate just before the step
  int samples_to[2] = {-1, -1};  // to 10 % and 1 % of the step, staying there
};

// P has the units of 1 / psi^2: p_0 is scaled by 1 / amplitude^2 so that only delta's
// scale differs between amplitudes.
StepRun step_run(Method m, AnfOptions o, double w, double dw, double amplitude = 1.0) {
  o.p_0 /= amplitude * amplitude;
  auto est = make_estimator(m, o, {w * 1.02});
  const int k0 = 4000, n = 8000;
  const double fr[2] = {0.1, 0.01};
  StepRun r;
  double phi = 0.0;
  for (int k = 0; k < n; ++k) {
    const double wk = k < k0 ? w : w + dw;
    phi += wk * kDt;
    est->update(amplitude * std::sin(phi));
    if (k == k0 - 1) r.before = est->frequencies()[0];
    if (k < k0) continue;
    const double err = std::abs(est->frequencies()[0] - w - dw) / std::abs(dw);
    for (int j = 0; j < 2; ++j) {
      if (err > fr[j]) r.samples_to[j] = -1;
      else if (r.samples_to[j] < 0) r.samples_to[j] = k - k0 + 1;
    }
  }
  return r;
}

TEST(Tracking, NoiselessSineGivesTheFrequencyTo1e6) {
  // A pure sine at 237 rad/s, the estimate started 2 % above: after 4 s the estimate
  // equals 237 to 1e-6 relative (RLM, SGN).
  for (Method m : {Method::rlm, Method::sgn}) {
    const StepRun r = step_run(m, steady(0.99, 0.9), 237.0, 1.0);
    EXPECT_NEAR(r.before / 237.0, 1.0, 1e-6) << to_string(m);
  }
}

TEST(Tracking, StepSettlingFollowsTheLinearisedTimeConstant) {
  // SGN on one sine, a 1 % frequency step: the error falls to 10 % and to 1 % of the step
  // after about ln(0.1) / ln(lambda) and ln(0.01) / ln(lambda) samples. The notch filter's
  // own memory 1 / (1 - gamma) = 10 samples is short beside 1 / (1 - lambda) = 50-100, so
  // the prediction holds to 25 % (measured 0.82-0.95 of it).
  for (double lambda : {0.99, 0.98}) {
    const StepRun r = step_run(Method::sgn, steady(lambda, 0.9), 200.0, 2.0);
    for (int j = 0; j < 2; ++j) {
      const double predicted = std::log(j == 0 ? 0.1 : 0.01) / std::log(lambda);
      ASSERT_GT(r.samples_to[j], 0) << lambda;
      EXPECT_NEAR(r.samples_to[j] / predicted, 1.0, 0.25) << "lambda " << lambda << " fraction " << j << ": measured "
                                                          << r.samples_to[j] << " predicted " << predicted;
    }
  }
}

TEST(Tracking, NormalisedDeltaIsScaleFree) {
  // RLM with delta relative to the regressor's power: a sine of amplitude 1e-3 is tracked
  // as one of amplitude 1 (the same settling to 10 %); with the paper's absolute delta
  // this run does not reach 1 % of the step at either amplitude (delta's random walk,
  // docs/anf.md; printed).
  AnfOptions o = steady(0.98, 0.9);
  o.delta_normalised = true;
  o.delta_max = 1.0;
  const StepRun big = step_run(Method::rlm, o, 200.0, 4.0, 1.0);
  const StepRun small = step_run(Method::rlm, o, 200.0, 4.0, 1e-3);
  ASSERT_GT(big.samples_to[1], 0);
  ASSERT_GT(small.samples_to[1], 0);
  // Not to the sample: the delta rule's threshold decisions flip on rounding differences.
  EXPECT_NEAR(small.samples_to[1], big.samples_to[1], 0.1 * big.samples_to[1]);
  o.delta_normalised = false;
  o.delta_max = INFINITY;
  const StepRun big_abs = step_run(Method::rlm, o, 200.0, 4.0, 1.0);
  const StepRun small_abs = step_run(Method::rlm, o, 200.0, 4.0, 1e-3);
  std::printf("absolute delta: samples to 1 %% of the step %d (amplitude 1), %d (amplitude 1e-3; -1: never)\n",
              big_abs.samples_to[1], small_abs.samples_to[1]);
  // Bounded: no slower than the same run of SGN by more than a factor 2 (delta <= 1 at
  // most halves the Gauss-Newton gain).
  const StepRun sgn = step_run(Method::sgn, steady(0.98, 0.9), 200.0, 4.0);
  EXPECT_LT(big.samples_to[1], 2 * sgn.samples_to[1]);
}

TEST(Tracking, SupervisionCannotPinAnEstimateAtABound) {
  // Started at the upper bound of [180, 220] with the truth at 190 inside: the clamp (46)
  // acts on theta only, so the estimate leaves the bound and converges.
  for (Method m : {Method::rlm, Method::sgn}) {
    AnfOptions o = steady(0.98, 0.9);
    o.supervision = true;
    auto est = make_estimator(m, o, {220.0}, FrequencyBounds{{180.0}, {220.0}});
    for (int k = 0; k < 3000; ++k) est->update(std::sin(190.0 * k * kDt));
    EXPECT_NEAR(est->frequencies()[0], 190.0, 190.0 * 1e-6) << to_string(m);
  }
}

}  // namespace
}  // namespace rgeso::estimation
