// The adaptive loop in simulation (docs/implementation.md, "The adaptive loop in
// simulation"). Oracles: the assembled state space of the controller (stepper), the
// closed-form ZOH of a first-order plant (plant and wiring), the continuous design's DC
// gain (tracking), the discrete G_d^y of the sampled-data analysis (steady-state
// amplitude = |G_d^y(e^{jwT})|), the continuous Q(jw) (the disturbance estimate), and the
// fixed design's residual at a moved frequency (the ANF's gain, measured).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "algebra/errors.h"
#include "implementation/controller.h"
#include "implementation/sampled_data.h"
#include "simulation/simulate.h"
#include "simulation/stepper.h"
#include "../implementation/loops.h"
#include "../test_util.h"
#include "../vcm_fixture.h"

namespace rgeso {
namespace {

using implementation::DiscretisationMethod;
using implementation::DiscreteController;
using implementation::discretise;
using simulation::ControllerStepper;
using simulation::SimulationOptions;
using test::Close;

constexpr double kPi = 3.14159265358979323846;

// Amplitude of the sinusoid at w in v[from..] by least squares on sin, cos (t = k T).
double amplitude_at(const std::vector<double>& v, double w, double T, std::size_t from) {
  double ss = 0, cc = 0, sc = 0, vs = 0, vc = 0;
  for (std::size_t k = from; k < v.size(); ++k) {
    const double t = static_cast<double>(k) * T, s = std::sin(w * t), c = std::cos(w * t);
    ss += s * s;
    cc += c * c;
    sc += s * c;
    vs += v[k] * s;
    vc += v[k] * c;
  }
  const double det = ss * cc - sc * sc, a = (vs * cc - vc * sc) / det, b = (vc * ss - vs * sc) / det;
  return std::hypot(a, b);
}

// Gp = a / (s + a), b0 = a, n = q = 1, one resonance at 30 rad/s.
ClosedLoop first_order_loop() {
  LoopStructure st;
  st.plant_num = Polynomial({4.0});
  st.plant_den = Polynomial({4.0, 1.0});
  st.b0 = 4.0;
  st.n = 1;
  st.q = 1;
  st.k = {40.0};
  st.n_o = 1;
  st.m = 1;
  st.feedback = StateFeedback::observer;
  ObserverDesign d;
  d.omega_o = 120.0;
  d.resonances = {{30.0, 6.0, 0.3}};
  return ClosedLoop(st, d);
}

SimulationOptions base_options(double duration) {
  SimulationOptions o;
  o.duration_s = duration;
  o.anf = false;
  o.fixed_comparison = true;
  return o;
}

TEST(ControllerStepper, EqualsTheAssembledStateSpace) {
  // Stepper and the assembled state space of implementation/controller (built from the
  // same blocks by another route) on the same pseudo-random inputs, every loop, K = 0..2,
  // both compensations.
  for (const ClosedLoop& loop : {test::vcm_loop(), test::third_order_loop(), test::reduced_observer_loop(),
                                 first_order_loop()})
    for (DiscretisationMethod m : {DiscretisationMethod::tustin, DiscretisationMethod::zoh})
      for (int K = 0; K <= 2; ++K)
        for (implementation::Compensation comp : {implementation::Compensation::none, implementation::Compensation::predictor}) {
          const DiscreteController c = discretise(loop, 1e-4, m, K, comp);
          ControllerStepper s(loop, c);
          const int q = c.q, n = 400;
          Eigen::MatrixXd in(n, 1 + q);
          for (int k = 0; k < n; ++k)
            for (int j = 0; j <= q; ++j) in(k, j) = std::sin(0.37 * k * (j + 1) + j) + (k > 50 ? 0.3 : 0.0);
          const Eigen::MatrixXd ref = implementation::simulate(c.assembled, in);
          const double scale = ref.cwiseAbs().maxCoeff();
          for (int k = 0; k < n; ++k) {
            std::vector<double> yy(static_cast<std::size_t>(q));
            for (int j = 0; j < q; ++j) yy[static_cast<std::size_t>(j)] = in(k, 1 + j);
            const double u = s.step(in(k, 0), yy.data());
            ASSERT_TRUE(Close(u, ref(k, 0), 1e-9, 1e-11 * scale)) << "K " << K << " k " << k;
          }
        }
}

TEST(ControllerStepper, SetFrequencyEqualsAFreshDiscretisation) {
  // Retuned at k = 0 from zero state: the same outputs as the controller discretised at
  // the new frequency (its assembled state space).
  const ClosedLoop loop = test::third_order_loop();
  const DiscreteController c = discretise(loop, 2e-4, DiscretisationMethod::tustin, 1);
  ObserverDesign d = loop.design();
  d.resonances[0].omega = 44.0;
  const DiscreteController fresh = discretise(ClosedLoop(loop.structure(), d), 2e-4, DiscretisationMethod::tustin, 1);
  ControllerStepper s(loop, c);
  s.set_frequency(0, 44.0);
  Eigen::MatrixXd in(300, 2);
  for (int k = 0; k < 300; ++k) in.row(k) << 1.0, std::sin(0.05 * k);
  const Eigen::MatrixXd ref = implementation::simulate(fresh.assembled, in);
  for (int k = 0; k < 300; ++k) {
    const double y = in(k, 1);
    ASSERT_TRUE(Close(s.step(1.0, &y), ref(k, 0), 1e-10, 1e-9)) << k;
  }
  EXPECT_THROW(s.set_frequency(1, 40.0), InvalidArgument);
}

TEST(Simulation, ZohPlantEqualsTheClosedFormOfAFirstOrderPlant) {
  // Gp = 4 / (s + 4): x[k+1] = e^{-4T} x[k] + (1 - e^{-4T}) (u[k-K] + d[k]); the loop closed
  // here with the assembled controller, a disturbance and a reference step.
  const ClosedLoop loop = first_order_loop();
  const double T = 1e-3;
  const DiscreteController c = discretise(loop, T, DiscretisationMethod::tustin, 1);
  SimulationOptions o = base_options(0.5);
  o.reference_time = 0.1;
  o.reference_value = 2.0;
  simulation::DisturbanceSignal s;
  s.amplitude = 0.5;
  s.phase = 0.3;
  o.disturbances = {s};
  const std::vector<Disturbance> ranges{{30.0, 25.0, 35.0}};
  const simulation::Result r = simulation::simulate(loop, c, ranges, o, {});
  ASSERT_TRUE(r.fixed);
  const double e = std::exp(-4 * T);
  Eigen::VectorXd xc = Eigen::VectorXd::Zero(c.assembled.A.rows());
  double x = 0.0, u_prev = 0.0;
  for (std::size_t k = 0; k < r.samples; ++k) {
    const double t = static_cast<double>(k) * T;
    ASSERT_TRUE(Close(r.fixed->y[k], x, 1e-9, 1e-12)) << k;
    Eigen::Vector2d in(t >= 0.1 ? 2.0 : 0.0, x);
    const double u = (c.assembled.C * xc + c.assembled.D * in)(0);
    xc = c.assembled.A * xc + c.assembled.B * in;
    x = e * x + (1 - e) * (u_prev + 0.5 * std::sin(0.3 + 30.0 * t));
    u_prev = u;
  }
}

TEST(Simulation, ContinuousPlantAgreesWithZohWhenTheInputIsHeld) {
  // No disturbance: the plant input is held over each sample, so sub-steps of the exact
  // exponential give the same samples as the one-step ZOH.
  const ClosedLoop loop = test::vcm_loop();
  const DiscreteController c = discretise(loop, 5e-5, DiscretisationMethod::tustin, 1);
  SimulationOptions o = base_options(0.05);
  o.reference_value = 1e-3;
  simulation::DisturbanceSignal s;
  s.amplitude = 0.0;
  o.disturbances = {s, s, s};
  const auto ranges = test::vcm_disturbances();
  const simulation::Result z = simulation::simulate(loop, c, ranges, o, {});
  o.plant = simulation::PlantMode::continuous;
  o.substeps = 7;
  const simulation::Result cont = simulation::simulate(loop, c, ranges, o, {});
  for (std::size_t k = 0; k < z.samples; k += 17) ASSERT_TRUE(Close(cont.fixed->y[k], z.fixed->y[k], 1e-7, 1e-12)) << k;
  // With a fraction 0.3 of a sample of delay: the continuous plant's sub-steps split at
  // kT + 0.3 T against the augmented ZOH map of the sampled-data analysis.
  const DiscreteController cf = discretise(loop, 5e-5, DiscretisationMethod::tustin, 1, implementation::Compensation::predictor, 0.3);
  o.plant = simulation::PlantMode::zoh;
  const simulation::Result zf = simulation::simulate(loop, cf, ranges, o, {});
  o.plant = simulation::PlantMode::continuous;
  const simulation::Result contf = simulation::simulate(loop, cf, ranges, o, {});
  for (std::size_t k = 0; k < zf.samples; k += 17) ASSERT_TRUE(Close(contf.fixed->y[k], zf.fixed->y[k], 1e-7, 1e-12)) << k;
  EXPECT_GT(std::abs(zf.fixed->y.back()), 0.0);
}

TEST(Simulation, TracksTheReferenceWithTheDesignsDcGain) {
  // No disturbance: y after the step settles at value * G_r^y(0) of the continuous design.
  for (const ClosedLoop& loop : {test::vcm_loop(), test::third_order_loop(), first_order_loop()}) {
    const DiscreteController c = discretise(loop, 1e-4, DiscretisationMethod::tustin, 1);
    SimulationOptions o = base_options(loop.structure().n == 2 && loop.structure().q == 2 ? 0.5 : 3.0);
    o.reference_time = 0.01;
    o.reference_value = 0.7;
    const std::size_t N = loop.design().resonances.size();
    std::vector<Disturbance> ranges;
    simulation::DisturbanceSignal s;
    s.amplitude = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double w = loop.design().resonances[i].omega;
      ranges.push_back({w, w, w});
      o.disturbances.push_back(s);
    }
    const simulation::Result r = simulation::simulate(loop, c, ranges, o, {});
    const double dc = std::abs(loop.gry(1e-9));
    EXPECT_TRUE(Close(r.fixed->y.back(), 0.7 * dc, 1e-4, 1e-9)) << loop.structure().n;
  }
}

// The residual's steady amplitude at w over the disturbance's, and its RMS figure.
struct Steady {
  double amplitude, attenuation_db;
};
Steady steady_residual(const ClosedLoop& loop, const DiscreteController& c, std::vector<Disturbance> ranges,
                       std::size_t index, double w, double duration) {
  SimulationOptions o = base_options(duration);
  simulation::DisturbanceSignal off, s;
  off.amplitude = 0.0;
  s.times = {0.0};
  s.frequencies = {w};
  o.disturbances.assign(ranges.size(), off);
  o.disturbances[index] = s;
  const simulation::Result r = simulation::simulate(loop, c, ranges, o, {});
  const std::size_t from = r.samples - static_cast<std::size_t>(0.2 * duration / c.sample_time);
  return {amplitude_at(r.fixed->residual, w, c.sample_time, from), r.fixed->attenuation_db};
}

TEST(Simulation, SteadyStateAmplitudeIsTheDiscreteGdy) {
  // Fixed design, one sinusoid held at the samples (plant zoh): the residual's steady
  // amplitude over the disturbance's is |G_d^y(e^{jwT})| of the sampled-data analysis
  // (an identity), at the resonance and beside it, and the report's RMS attenuation is
  // the same ratio in dB. Two loops (q = 1, n = 3; the VCM), K = 0 and 1, and K = 1 with a
  // fraction of a sample (without and with the predictor).
  struct Case {
    ClosedLoop loop;
    double T;
    std::vector<Disturbance> ranges;
    std::size_t index;
    double w_i, w_beside, duration;
  };
  const std::vector<Case> cases{{test::third_order_loop(), 1e-3, {{40.0, 35.0, 48.0}}, 0, 40.0, 46.0, 12.0},
                                {test::vcm_loop(), 5e-5, test::vcm_disturbances(), 1, 400.0, 430.0, 1.0}};
  // Also K = 1 with a fraction 0.4 of a sample more (the plant's held input switching at
  // kT + 0.4 T, d added to it) and the predictor.
  struct Delay {
    int K;
    double f;
    implementation::Compensation comp;
  };
  const std::vector<Delay> delays{{0, 0.0, implementation::Compensation::none},
                                  {1, 0.0, implementation::Compensation::none},
                                  {1, 0.4, implementation::Compensation::none},
                                  {1, 0.4, implementation::Compensation::predictor}};
  for (const Case& cs : cases)
    for (const Delay& dl : delays) {
      const int K = dl.K;
      const DiscreteController c = discretise(cs.loop, cs.T, DiscretisationMethod::tustin, K, dl.comp, dl.f);
      const implementation::SampledLoop sl = implementation::sampled_loop(c, cs.loop.structure());
      for (double w : {cs.w_i, cs.w_beside}) {
        const Steady st = steady_residual(cs.loop, c, cs.ranges, cs.index, w, cs.duration);
        const double g = std::abs(sl.gdy(w));
        EXPECT_TRUE(Close(st.amplitude, g, 2e-3)) << w << " K " << K << " f " << dl.f << " " << to_string(dl.comp);
        EXPECT_NEAR(st.attenuation_db, 20 * std::log10(g), 0.1) << w << " K " << K << " f " << dl.f;
      }
    }
  // The VCM's notch: at w_i the residual is far below the one 7.5 % beside it.
  const DiscreteController c = discretise(test::vcm_loop(), 5e-5, DiscretisationMethod::tustin, 1);
  const double at = steady_residual(test::vcm_loop(), c, test::vcm_disturbances(), 1, 400.0, 1.0).amplitude;
  const double beside = steady_residual(test::vcm_loop(), c, test::vcm_disturbances(), 1, 430.0, 1.0).amplitude;
  EXPECT_LT(at, 0.2 * beside);
}

TEST(Simulation, DisturbanceEstimateFollowsQ) {
  // The plant is the model y'' = b0 (u + d): f = b0 d, so the estimate d_hat = f_hat / b0
  // has the steady amplitude |Q(jw)| (continuous, at 50 kHz to O(w T)), 1 at the resonance.
  LoopStructure st = test::vcm_structure();
  st.plant_den = Polynomial({0.0, 0.0, 1.0});
  const ClosedLoop loop(st, test::table4_design());
  const double T = 2e-5;
  const DiscreteController c = discretise(loop, T, DiscretisationMethod::tustin, 0);
  for (double w : {400.0, 430.0}) {
    SimulationOptions o = base_options(0.6);
    simulation::DisturbanceSignal zero, one;
    zero.amplitude = 0.0;
    one.times = {0.0};
    one.frequencies = {w};
    o.disturbances = {zero, one, zero};
    const simulation::Result r = simulation::simulate(loop, c, test::vcm_disturbances(), o, {});
    const double a = amplitude_at(r.fixed->disturbance_estimate, w, T, r.samples - 10000);
    EXPECT_TRUE(Close(a, std::abs(loop.q_filter(w)), 1e-2)) << w;
  }
}

}  // namespace
}  // namespace rgeso

namespace rgeso {
namespace {

simulation::Result vcm_frequency_step(estimation::Method method, double T, int K, double duration, bool prefilter) {
  const ClosedLoop loop = test::vcm_loop();
  const DiscreteController c = discretise(loop, T, DiscretisationMethod::tustin, K);
  SimulationOptions o;
  o.duration_s = duration;
  o.anf = true;
  o.anf_method = method;
  simulation::DisturbanceSignal d0, d1, d2;
  d1.times = {0.0, 0.3 * duration};
  d1.frequencies = {400.0, 430.0};
  o.disturbances = {d0, d1, d2};
  estimation::AnfOptions a;
  a.prefilter.enabled = prefilter;
  a.prefilter.low = 90;
  a.prefilter.high = 1320;
  return simulation::simulate(loop, c, test::vcm_disturbances(), o, a);
}

// n = q = 1 with a narrow resonance: Gp = 4 / (s + 4), n_o = 0, m = 1, w_o = 100, R at
// 30 rad/s with zeta_n = 300, zeta_d = 0.3 (at 10 kHz, K = 1: |G_d^y| 0.0034 at 30 rad/s,
// 0.033 at 34 rad/s).
ClosedLoop strong_first_order_loop() {
  LoopStructure st;
  st.plant_num = Polynomial({4.0});
  st.plant_den = Polynomial({4.0, 1.0});
  st.b0 = 4.0;
  st.n = 1;
  st.q = 1;
  st.k = {20.0};
  st.n_o = 0;
  st.m = 1;
  ObserverDesign d;
  d.omega_o = 100.0;
  d.resonances = {{30.0, 300.0, 0.3}};
  return ClosedLoop(st, d);
}

simulation::Result q1_frequency_step(double duration) {
  const ClosedLoop loop = strong_first_order_loop();
  const DiscreteController c = discretise(loop, 1e-4, DiscretisationMethod::tustin, 1);
  SimulationOptions o;
  o.duration_s = duration;
  o.anf = true;
  o.anf_method = estimation::Method::sgn;
  o.reference_value = 1.0;
  o.reference_time = 0.1;
  o.noise_std = 1e-4;
  simulation::DisturbanceSignal d;
  d.times = {0.0, 0.3 * duration};
  d.frequencies = {30.0, 34.0};
  o.disturbances = {d};
  estimation::AnfOptions a;
  a.sample_time = 4e-3;
  a.prefilter.enabled = true;
  a.prefilter.low = 12;
  a.prefilter.high = 70;
  return simulation::simulate(loop, c, {{30.0, 25.0, 35.0}}, o, a);
}

struct MovedCase {
  simulation::Result r;
  std::size_t index;
  double w;
  double bound;  // on the adaptive / fixed residual at w (about twice the measured ratio)
};

TEST(Simulation, AnfBringsTheResidualAtAMovedFrequencyFarBelowTheFixedDesign) {
  // The issue's test: a frequency steps inside its range; the fixed design's notch stays
  // at the design frequency, the ANF moves it. The residual's amplitude at the moved
  // frequency (least-squares fit over the last 20 %) falls well below the fixed one's.
  // VCM (q = 2, three disturbances, 20 kHz, RLM; K = 1: the notch floor of the delay,
  // measured 0.15; K = 0: 0.0065) and an n = q = 1 loop (noise, reference step, SGN at
  // 4 ms; measured 0.10).
  const std::vector<MovedCase> cases{{vcm_frequency_step(estimation::Method::rlm, 5e-5, 1, 3.0, true), 1, 430.0, 0.3},
                                     {vcm_frequency_step(estimation::Method::rlm, 5e-5, 0, 3.0, true), 1, 430.0, 0.02},
                                     {q1_frequency_step(20.0), 0, 34.0, 0.2}};
  for (const MovedCase& mc : cases) {
    const simulation::Result& r = mc.r;
    ASSERT_TRUE(r.adaptive && r.fixed && r.residual_ratio);
    const std::size_t from = r.samples - r.samples / 5;
    const double adaptive = amplitude_at(r.adaptive->residual, mc.w, r.sample_time, from);
    const double fixed = amplitude_at(r.fixed->residual, mc.w, r.sample_time, from);
    std::printf("w %g: residual at w adaptive %g fixed %g (ratio %g); RMS ratio %g, attenuation %g vs %g dB\n", mc.w,
                adaptive, fixed, adaptive / fixed, *r.residual_ratio, r.adaptive->attenuation_db,
                r.fixed->attenuation_db);
    EXPECT_LT(adaptive, mc.bound * fixed) << mc.w;
    EXPECT_LT(*r.residual_ratio, 0.5);  // the whole residual too (other disturbances included)
    // The step is tracked: the frequency in use ends within the band, its settling time
    // (from the step) is finite and below the time left.
    const auto& ts = r.adaptive->settling_time[mc.index];
    ASSERT_TRUE(ts.has_value());
    EXPECT_LT(*ts, r.window_end - r.change_time[mc.index]);
    EXPECT_TRUE(Close(r.adaptive->final_frequency[mc.index], mc.w, 0.005));
    EXPECT_TRUE(r.settled_before_window);
  }
}

TEST(Simulation, BadInputNamesTheKey) {
  const ClosedLoop loop = test::vcm_loop();
  const DiscreteController c = discretise(loop, 5e-5, DiscretisationMethod::tustin, 1);
  const auto ranges = test::vcm_disturbances();
  auto field_of = [&](const SimulationOptions& o, const estimation::AnfOptions& a = {}) -> std::string {
    try {
      simulation::check(o, ranges, loop, c.sample_time, a);
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return "";
  };
  SimulationOptions o;
  o.duration_s = 1.0;
  EXPECT_EQ(field_of(o), "");
  o.duration_s = 501.0;  // 1.002e7 samples of 50 us
  EXPECT_EQ(field_of(o), "simulation.duration_s");
  o.duration_s = 1.0;
  o.noise_std = -1;
  EXPECT_EQ(field_of(o), "simulation.noise_std");
  o.noise_std = 0;
  simulation::DisturbanceSignal d;
  d.times = {0.0, 0.5};
  d.frequencies = {400.0, 450.0};
  o.disturbances = {{}, d, {}};
  EXPECT_EQ(field_of(o), "simulation.disturbances.1.frequencies.1");
  o.disturbances[1].frequencies = {400.0};
  EXPECT_EQ(field_of(o), "simulation.disturbances.1.frequencies");
  o.disturbances[1].frequencies = {400.0, 410.0};
  o.disturbances[1].times = {0.1, 0.5};
  EXPECT_EQ(field_of(o), "simulation.disturbances.1.times.0");
  o.disturbances[1].times = {0.0, 0.0};
  EXPECT_EQ(field_of(o), "simulation.disturbances.1.times.1");
  o.disturbances = {d};
  EXPECT_EQ(field_of(o), "simulation.disturbances");
  o.disturbances.clear();
  estimation::AnfOptions slow;
  slow.sample_time = 6e-3;  // Nyquist 524 rad/s < 660
  EXPECT_EQ(field_of(o, slow), "anf.sample_time");
  o.window_s = 2.0;
  EXPECT_EQ(field_of(o), "simulation.window_s");
}

}  // namespace
}  // namespace rgeso

namespace rgeso {
namespace {

// The tracking ANF of configs/vcm_simulate.json (docs/implementation.md, "Tracking"):
// dT = 0.5 ms, lambda = gamma = 0.986 throughout (no start-up transient: the loop starts
// at the design frequencies), P(0) = 0.01 I, RLM with delta relative to the regressor's
// power and bounded by 1, the prefilter from the ranges (90 .. 1320 rad/s).
estimation::AnfOptions tracking_anf() {
  estimation::AnfOptions a;
  a.sample_time = 5e-4;
  a.lambda_0 = a.lambda_inf = 0.986;
  a.gamma_0 = a.gamma_inf = 0.986;
  a.p_0 = 0.01;
  a.delta_normalised = true;
  a.delta_max = 1.0;
  a.prefilter.enabled = true;
  a.prefilter.low = 90;
  a.prefilter.high = 1320;
  return a;
}

simulation::Result vcm_tracking(double fs, estimation::Method m, std::vector<simulation::DisturbanceSignal> d,
                                double duration) {
  const ClosedLoop loop = test::vcm_loop();
  const DiscreteController c = discretise(loop, 1.0 / fs, DiscretisationMethod::tustin, 1);
  SimulationOptions o;
  o.duration_s = duration;
  o.anf = true;
  o.anf_method = m;
  o.noise_std = 1e-6;
  o.reference_time = 0.05;
  o.reference_value = 1e-3;
  o.window_s = 0.2;
  o.disturbances = std::move(d);
  return simulation::simulate(loop, c, test::vcm_disturbances(), o, tracking_anf());
}

TEST(Tracking, StepsOfTenPercentSettleWithinTheIssuesBound) {
  // The issue's requirement (issue 24): a step of +-10 % settles to within 1 % in at most
  // 0.3 s, at 10 and 20 kHz, RLM (supervision) and SGN. Every disturbance, each way.
  for (double fs : {1e4, 2e4})
    for (estimation::Method m : {estimation::Method::rlm, estimation::Method::sgn})
      for (std::size_t i : {0u, 1u, 2u})
        for (double s : {1.1, 0.9}) {
          std::vector<simulation::DisturbanceSignal> d(3);
          const double w = 200.0 * static_cast<double>(i + 1);
          d[i].times = {0.0, 0.8};
          d[i].frequencies = {w, std::round(w * s)};
          const simulation::Result r = vcm_tracking(fs, m, d, 1.2);
          ASSERT_EQ(r.changes[i].size(), 1u);
          const simulation::ChangeFigures& c = r.changes[i][0];
          ASSERT_TRUE(c.settled) << fs << " " << estimation::to_string(m) << " " << i << " " << s;
          EXPECT_LE(*c.settling_time_s, 0.3) << fs << " " << estimation::to_string(m) << " " << i << " " << s;
        }
}

TEST(Tracking, StepSettlingLiesBetweenTheForgettingBoundAndItPlusTheNotchMemory) {
  // Linearised: the least-squares window forgets the data before the step as lambda^n, so
  // the error falls to tol w of the step D after at least n = ln(tol w / D) / ln(lambda)
  // ANF samples; the notch filter's memory 1 / (1 - gamma) samples comes on top (twice it
  // is allowed). SGN, disturbance 0, 200 -> 220 at 20 kHz.
  std::vector<simulation::DisturbanceSignal> d(3);
  d[0].times = {0.0, 0.8};
  d[0].frequencies = {200.0, 220.0};
  const simulation::Result r = vcm_tracking(2e4, estimation::Method::sgn, d, 1.2);
  const estimation::AnfOptions a = tracking_anf();
  const double lower = std::log(0.01 * 220.0 / 20.0) / std::log(a.lambda_inf) * a.sample_time;
  const double notch = a.sample_time / (1.0 - a.gamma_inf);
  ASSERT_TRUE(r.changes[0][0].settled);
  const double ts = *r.changes[0][0].settling_time_s;
  std::printf("settling %g s; forgetting bound %g s, notch memory %g s\n", ts, lower, notch);
  EXPECT_GE(ts, lower);
  EXPECT_LE(ts, lower + 2 * notch);
}

TEST(Tracking, RampOf30RadPerSecondSquaredIsFollowedWithinOnePercent) {
  // The issue's requirement: a 30 rad/s-per-second ramp followed with a lag of at most 1 %
  // (disturbance 0, the tightest: 1 % is 1.8-2.2 rad/s), both ways, RLM and SGN, 10 and
  // 20 kHz.
  for (double fs : {1e4, 2e4})
    for (estimation::Method m : {estimation::Method::rlm, estimation::Method::sgn})
      for (double sign : {1.0, -1.0}) {
        std::vector<simulation::DisturbanceSignal> d(3);
        d[0].times = {0.0, 0.6, 1.2};
        d[0].frequencies = {200.0, 200.0, 200.0 + sign * 18.0};
        d[0].interpolation = simulation::Interpolation::linear;
        const simulation::Result r = vcm_tracking(fs, m, d, 1.4);
        ASSERT_EQ(r.changes[0].size(), 1u);
        ASSERT_TRUE(r.changes[0][0].max_lag);
        EXPECT_LE(*r.changes[0][0].max_lag, 0.01) << fs << " " << estimation::to_string(m) << " " << sign;
      }
}

}  // namespace
}  // namespace rgeso
