// Tuning on the sampled-data loop: a verified design checked through a sampled-data
// model built in this test (own companion-form plant, own ZOH, own delay line, the
// assembled controller's transfer and its own closed-loop matrix), an honest infeasible
// at a rate too low for the spec, and the rate search's bracket.
#include "digital/sampled_tune.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

#include "vcm_fixture.h"

namespace rgeso::digital {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The VCM's margins spec (configs/vcm_tune_margins.json): (52) plus PM >= 30 deg,
// |GM| >= 6 dB, modulus margin >= 0.5.
Spec margins_spec() {
  Spec s = test::vcm_spec();
  s.phase_margin_min_deg = 30;
  s.gain_margin_min_db = 6;
  s.modulus_margin_min = 0.5;
  return s;
}

// A budget no run here comes near (the verdicts must not depend on the machine's speed).
tuning::TuningOptions options() {
  tuning::TuningOptions o;
  o.max_iterations = 400;
  o.max_seconds = 3600;
  return o;
}

const tuning::Result& continuous() {
  static const tuning::Result r =
      tuning::tune(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), std::nullopt, options());
  return r;
}

implementation::ImplementationOptions at(double fs, int delay) {
  implementation::ImplementationOptions o;
  o.sampling_frequency_hz = fs;
  o.delay_samples = delay;
  return o;
}

// The VCM plant b0 / (s^2 + p1 s + p2) in the state (y, y') over a time h: E = e^{A h},
// G = int_0^h e^{A s} ds B, both from expm([[A, B], [0, 0]] h).
void vcm_zoh(double h, Eigen::Matrix2d& E, Eigen::Vector2d& G) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = h;
  M(1, 0) = -test::kP2 * h;
  M(1, 1) = -test::kP1 * h;
  M(1, 2) = test::kB0 * h;
  const Eigen::Matrix3d X = M.exp();
  E = X.topLeftCorner<2, 2>();
  G = X.topRightCorner<2, 1>();
}

// The VCM with y, y' measured, ZOH over T.
struct OwnVcm {
  Eigen::Matrix2d Ad;
  Eigen::Vector2d Bd;
  explicit OwnVcm(double T) { vcm_zoh(T, Ad, Bd); }
  // y^(j) / u at z (state x = (y, y')).
  cplx at(cplx z, int j) const {
    const Eigen::Matrix2cd A = z * Eigen::Matrix2cd::Identity() - Ad.cast<cplx>();
    return A.fullPivLu().solve(Bd.cast<cplx>())(j);
  }
};

// The VCM driven by the held input delayed by a fraction f of a sample more: over
// [kT, kT + fT) the previous sample's value, then the new one; x[k+1] = Phi x[k] +
// G0 v[k] + G1 v[k-1] with G0 = int_0^{(1-f)T} e^{As} ds B, G1 = e^{A(1-f)T} int_0^{fT}
// e^{As} ds B (both by expm here), y^(j)/v = e_j (zI - Phi)^-1 (G0 + G1 z^-1).
struct OwnFractionalVcm {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d G0, G1;
  OwnFractionalVcm(double T, double f) {
    Eigen::Matrix2d Ea, Eb;
    Eigen::Vector2d Ga, Gb;
    vcm_zoh(f * T, Ea, Ga);
    vcm_zoh((1 - f) * T, Eb, Gb);
    Phi = Eb * Ea;
    G0 = Gb;
    G1 = Eb * Ga;
  }
  cplx at(cplx z, int j) const {
    const Eigen::Matrix2cd A = z * Eigen::Matrix2cd::Identity() - Phi.cast<cplx>();
    const Eigen::Vector2cd g = G0.cast<cplx>() + G1.cast<cplx>() / z;
    return A.fullPivLu().solve(g)(j);
  }
};

template <class Plant>
cplx own_loop(const implementation::DiscreteController& c, const Plant& p, double w) {
  const cplx z = std::polar(1.0, w * c.sample_time);
  cplx L = 0.0;
  for (int j = 0; j < c.q; ++j) L += c.assembled.transfer(z, 1 + j, 0) * p.at(z, j);
  return -L * std::pow(z, -c.delay_samples);
}

// Largest |z| of the closed loop: controller (x_c), plant (x_p), delay line u[k-1..k-K].
double own_spectral_radius(const implementation::DiscreteController& c, const OwnVcm& p) {
  const DiscreteStateSpace& k = c.assembled;
  const int K = c.delay_samples;
  const Eigen::Index nc = k.A.rows(), n = nc + 2 + K;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  // u[k] = Cc xc + Dy (y, y') with (y, y') = xp (r = 0); the plant gets u[k-K].
  const Eigen::MatrixXd Dy = k.D.rightCols(2), By = k.B.rightCols(2);
  M.topLeftCorner(nc, nc) = k.A;
  M.block(0, nc, nc, 2) = By;
  M.block(nc, nc, 2, 2) = p.Ad;
  M.block(nc, nc + 2 + K - 1, 2, 1) = p.Bd;
  M.block(nc + 2, 0, 1, nc) = k.C;
  M.block(nc + 2, nc, 1, 2) = Dy;
  for (int j = 1; j < K; ++j) M(nc + 2 + j, nc + 2 + j - 1) = 1.0;
  return M.eigenvalues().cwiseAbs().maxCoeff();
}

// S_i, ||G_d^y|| up to Nyquist, the modulus and phase margins and |z| < 1 of a verified
// design on the model built here.
void expect_meets_on_own_model(const SampledResult& r) {
  const implementation::DiscreteController& c = r.controller;
  const OwnVcm p(c.sample_time);
  EXPECT_LT(own_spectral_radius(c, p), 1.0);
  const Spec s = margins_spec();
  for (std::size_t i = 0; i < 3; ++i) {
    const double w = r.design.resonances[i].omega;
    const cplx L = own_loop(c, p, w);
    const double gdy = 20 * std::log10(std::abs(p.at(std::polar(1.0, w * c.sample_time), 0) / (1.0 + L)));
    EXPECT_LE(gdy, s.attenuation_db[i] + 0.01) << i;
  }
  // Dense scan up to Nyquist: ||G_d^y||, min |1 + L|, and PM at every sign change of |L| - 1.
  const double wn = kPi / c.sample_time;
  double hinf = -HUGE_VAL, mm = HUGE_VAL, pm = HUGE_VAL, prev = 0.0;
  cplx prevL = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double w = 10.0 * std::pow(wn / 10.0, k / 200000.0);
    const cplx L = own_loop(c, p, w);
    hinf = std::max(hinf, 20 * std::log10(std::abs(p.at(std::polar(1.0, w * c.sample_time), 0) / (1.0 + L))));
    mm = std::min(mm, std::abs(1.0 + L));
    const double d = std::abs(L) - 1.0;
    if (k > 0 && d * prev <= 0) {
      const double a = std::arg(-0.5 * (L + prevL)) * 180 / kPi;  // PM = 180 + arg L
      pm = std::min(pm, std::abs(a));
    }
    prev = d;
    prevL = L;
  }
  EXPECT_LE(hinf, *s.hinf_db + 0.01);
  EXPECT_GE(mm, *s.modulus_margin_min - 1e-3);
  EXPECT_GE(pm, *s.phase_margin_min_deg - 0.05);
}

TEST(SampledTune, VcmAt50kHzMeetsTheSpecOnAnIndependentSampledModel) {
  ASSERT_TRUE(continuous().has_design);
  const SampledResult r = tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), at(50000, 1),
                                       continuous(), options());
  ASSERT_TRUE(r.verified()) << r.message;
  EXPECT_FALSE(r.gains_tuned);  // the config's gains suffice at 50 kHz
  EXPECT_EQ(r.controller_gains, test::vcm_structure().k);
  expect_meets_on_own_model(r);
}

// Issue 23's rate: 20 kHz with one sample of delay. With the config's state feedback
// (k = 20 b0, 0.2 b0: a closed-loop pole at -4374 rad/s) no design meets the margins (the
// least-violating one misses the gain margin); with the gains tuned too
// (tuning.sampled_gains auto) the design meets the spec and every margin on the model
// built here, and the assembled controller carries the tuned gains (its transfer tends to
// the continuous C_F of the tuned structure as T -> 0 is the controller tests' oracle).
TEST(SampledTune, VcmAt20kHzMeetsTheSpecWithTheControllerGainsTuned) {
  ASSERT_TRUE(continuous().has_design);
  tuning::TuningOptions fixed = options();
  fixed.sampled_gains = tuning::SampledGains::fixed;
  const SampledResult f =
      tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), at(20000, 1), continuous(), fixed);
  EXPECT_FALSE(f.verified());
  EXPECT_FALSE(f.gains_tuned);
  ASSERT_TRUE(f.binding.has_value());
  const SampledResult r = tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), at(20000, 1),
                                       continuous(), options());
  ASSERT_TRUE(r.verified()) << r.message;
  EXPECT_TRUE(r.gains_tuned);
  ASSERT_EQ(r.controller_gains.size(), 2u);
  EXPECT_NE(r.controller_gains, test::vcm_structure().k);
  // The controller is the tuned structure's: rebuilt here from the gains, the same.
  LoopStructure st = test::vcm_structure();
  st.k = r.controller_gains;
  const implementation::DiscreteController again =
      implementation::discretise(ClosedLoop(st, r.design), 1.0 / 20000, at(20000, 1));
  EXPECT_TRUE(again.assembled.D.isApprox(r.controller.assembled.D, 1e-12));
  EXPECT_TRUE(again.assembled.C.isApprox(r.controller.assembled.C, 1e-12));
  expect_meets_on_own_model(r);
}

TEST(SampledTune, TooLowARateIsInfeasibleWithTheBindingRequirementNamed) {
  const SampledResult r = tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), at(5000, 1),
                                       continuous(), options());
  EXPECT_EQ(r.status, tuning::Status::infeasible);
  ASSERT_TRUE(r.has_design);
  EXPECT_FALSE(r.verified());
  // tuning.sampled_gains auto: the gains were tuned too before the verdict.
  bool tried_gains = false;
  for (const SampledAttempt& a : r.attempts) tried_gains = tried_gains || !a.controller_gains.empty();
  EXPECT_TRUE(tried_gains);
  if (r.sampled.stable) {
    ASSERT_TRUE(r.binding.has_value());
    EXPECT_FALSE(r.binding->satisfied);
    EXPECT_NE(r.message.find(to_string(r.binding->kind)), std::string::npos) << r.message;
  }
}

// The caller's stop (tuning::TuningOptions::stop, what the Python module's callback
// sets) ends the sampled solve: budget_ended, no rate searched further.
TEST(SampledTune, CallersStopEndsTheSampledSolve) {
  tuning::TuningOptions o = options();
  int asked = 0;
  o.stop = [&asked] { return ++asked > 0; };
  const SampledResult r =
      tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), at(50000, 1), continuous(), o);
  EXPECT_EQ(r.status, tuning::Status::budget_ended);
  EXPECT_NE(r.message.find("stopped by the caller"), std::string::npos) << r.message;
  EXPECT_TRUE(r.attempts.empty());
  EXPECT_GT(asked, 0);
  const RateSearch s = minimum_tuned_sampling_frequency(test::vcm_structure(), test::vcm_disturbances(),
                                                        margins_spec(), at(0, 1), continuous(), o);
  EXPECT_FALSE(s.found);
  EXPECT_TRUE(s.trials.empty());
}

// The search's logic, with the config's gains (every rate's tune is then ~2 s).
TEST(SampledTune, RateSearchBracketsTheLowestPassingRate) {
  tuning::TuningOptions o = options();
  o.sampled_gains = tuning::SampledGains::fixed;
  const RateSearch s = minimum_tuned_sampling_frequency(test::vcm_structure(), test::vcm_disturbances(),
                                                        margins_spec(), at(0, 1), continuous(), o, 6, 0.1, 15000.0);
  ASSERT_TRUE(s.found);
  EXPECT_TRUE(s.best.verified());
  EXPECT_DOUBLE_EQ(s.best.sampling_frequency_hz, s.minimum_sampling_frequency_hz);
  double highest_fail = 0.0;
  for (const RateTrial& t : s.trials) {
    if (!t.passed) highest_fail = std::max(highest_fail, t.sampling_frequency_hz);
    if (t.passed) {
      EXPECT_GE(t.sampling_frequency_hz, s.minimum_sampling_frequency_hz);
    }
  }
  ASSERT_GT(highest_fail, 0.0);
  EXPECT_LT(highest_fail, s.minimum_sampling_frequency_hz);
  EXPECT_LE(s.minimum_sampling_frequency_hz / highest_fail, 1.1 + 1e-12);
  EXPECT_GT(s.lower_bound_hz, 0.0);
}

// A delay of 1.5 samples (delay_s): the tuned design through the fractional-delay model
// built here meets S_i, ||G_d^y|| and the modulus margin.
TEST(SampledTune, FractionalDelayDesignMeetsTheSpecOnAnIndependentModel) {
  implementation::ImplementationOptions io = at(50000, 1);
  io.delay_s = 1.5 / 50000;
  const SampledResult r =
      tune_sampled(test::vcm_structure(), test::vcm_disturbances(), margins_spec(), io, continuous(), options());
  ASSERT_TRUE(r.verified()) << r.message;
  const implementation::DiscreteController& c = r.controller;
  ASSERT_EQ(c.delay_samples, 1);
  ASSERT_NEAR(c.delay_fraction, 0.5, 1e-12);
  const OwnFractionalVcm p(c.sample_time, 0.5);
  const Spec s = margins_spec();
  for (std::size_t i = 0; i < 3; ++i) {
    const double w = r.design.resonances[i].omega;
    const cplx gdy = p.at(std::polar(1.0, w * c.sample_time), 0) / (1.0 + own_loop(c, p, w));
    EXPECT_LE(20 * std::log10(std::abs(gdy)), s.attenuation_db[i] + 0.01) << i;
  }
  const double wn = kPi / c.sample_time;
  double hinf = -HUGE_VAL, mm = HUGE_VAL;
  for (int k = 0; k <= 100000; ++k) {
    const double w = 10.0 * std::pow(wn / 10.0, k / 100000.0);
    const cplx L = own_loop(c, p, w);
    hinf = std::max(hinf, 20 * std::log10(std::abs(p.at(std::polar(1.0, w * c.sample_time), 0) / (1.0 + L))));
    mm = std::min(mm, std::abs(1.0 + L));
  }
  EXPECT_LE(hinf, *s.hinf_db + 0.01);
  EXPECT_GE(mm, *s.modulus_margin_min - 1e-3);
}

// The trade-off on the sampled loop: every feasible point's design meets its own limit on
// the sampled loop (re-checked here by the export's analysis), and a looser limit never
// costs more w_o than a tighter one (the consistency pass's invariant).
TEST(SampledTune, TradeoffPointsMeetTheirLimitsOnTheSampledLoop) {
  const implementation::ImplementationOptions io = at(50000, 1);
  const tuning::Domain d = sampled_domain(test::vcm_structure(), test::vcm_disturbances(), io);
  const std::vector<double> limits = {4.0, 6.0, 8.0};
  const tuning::TradeoffResult r = tuning::tradeoff(test::vcm_structure(), test::vcm_disturbances(), margins_spec(),
                                                    "gain_margin_min_db", limits, std::nullopt, options(), d);
  ASSERT_EQ(r.points.size(), limits.size());
  double previous = 0.0;
  for (const tuning::TradeoffPoint& p : r.points) {
    if (!p.feasible) continue;
    Spec s = margins_spec();
    s.gain_margin_min_db = p.limit;
    const ClosedLoop loop(test::vcm_structure(), p.design);
    const implementation::DiscreteController c = implementation::discretise(loop, 1.0 / 50000, io);
    const implementation::SampledAnalysis a =
        implementation::analyse_sampled(loop, analyse(loop), c, &s, {200, 400, 600});
    EXPECT_TRUE(a.stable && all_satisfied(a.constraints)) << p.limit;
    for (const ConstraintValue& v : a.constraints)
      if (v.kind == ConstraintKind::gain_margin) {
        EXPECT_GE(v.value, p.limit - 0.01);
      }
    EXPECT_GE(p.design.omega_o, previous * (1 - 1e-9)) << p.limit;
    previous = p.design.omega_o;
  }
}

}  // namespace
}  // namespace rgeso::digital
