// Section 4.2: the DC motor (35)-(36) with Table 1, the nominal control (37)-(38), the
// proposed DOB (39)-(44) with R = -1000, PIO (42) and FM-Obs. (43) with every observer
// pole at -1000, the loop analysis, and the simulation of Section 4.2.3 (Figs 4-6):
// the harmonic is compensated by Prop. and FM-Obs. and not by the PIO.
#include <gtest/gtest.h>

#include <cmath>

#include "algebra/linalg.h"
#include "dob/dc_motor.h"
#include "dob/dob_util.h"
#include "dob/loop_analysis.h"
#include "dob/robustness.h"
#include "dob/time_response.h"
#include "lti/state_space.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

const double kOmega = 40 * M_PI;  // d = 0.5 + sin(40 pi t)

dob::DobOptions motor_options() {
  dob::DobOptions o;
  o.omega = {kOmega};
  o.tau = 1e-3;
  o.alpha = {1, 3, 3};
  o.R = -1000.0;
  return o;
}

// gamma(s) = (s^2 + 320 s + 6400)(s^2 + 400 s + 10000) (Section 4.2.1).
dob::ControllerOptions motor_controller() {
  dob::ControllerOptions c;
  c.characteristic = {{1, 320, 6400}, {1, 400, 10000}};
  return c;
}

dob::TimeResponseOptions motor_simulation(double duration = 1.2, double step = 1e-5) {
  dob::TimeResponseOptions s;
  const dob::Plant real = motor_physical(table1_real());
  s.plant = dob::plant_form(real);
  s.velocity_true = {0, 1, 0};
  s.velocity_estimate = {0, 1, 0};
  s.reference = 5.0;
  s.duration = duration;
  s.step = step;
  s.record_every = 10;
  s.observer_pole = -1000.0;
  s.disturbance.bias = 0.5;
  s.disturbance.amplitudes = {1.0};
  s.disturbance.start = 0.6;
  return s;
}

dob::DobDesign motor_design() { return dob::design_dob(motor_canonical(table1_nominal()), motor_options()); }

TEST(DcMotor, NominalGainsAreTheClosedFormOf38) {
  const MotorParameters p = table1_nominal();
  const double a1 = (p.Ra * p.Bm + p.Kt * p.Kb) / (p.La * p.Jm), a2 = (p.La * p.Bm + p.Ra * p.Jm) / (p.La * p.Jm);
  const double b = p.Kt / (p.La * p.Jm);
  const dob::NominalGains g = dob::nominal_gains(motor_canonical(p), motor_controller());
  // gamma = s^4 + 720 s^3 + (6400 + 128000 + 10000) s^2 + (320e4 + 400 * 6400) s + 6.4e7.
  const double g3 = 720, g2 = 6400 + 128000 + 10000, g1 = 3.2e6 + 2.56e6, g0 = 6.4e7;
  // (38): gamma = s^4 + (a2 + b k3) s^3 + (a1 + b k2) s^2 + b k1 s + b k0.
  EXPECT_TRUE(Close(g.K(2), (g3 - a2) / b, 1e-9));
  EXPECT_TRUE(Close(g.K(1), (g2 - a1) / b, 1e-9));
  EXPECT_TRUE(Close(g.K(0), g1 / b, 1e-9));
  EXPECT_TRUE(Close(g.k0, g0 / b, 1e-9));
}

TEST(DcMotor, DobDesignOf39To41) {
  const dob::DobDesign d = motor_design();
  const MotorParameters p = table1_nominal();
  ASSERT_EQ(d.w, 1);
  EXPECT_EQ(d.order, 4);  // Table 2: observer dynamic order 4
  // (13) with the Moore-Penrose N_c: eta spans the null space of C, [0, J/K, -B/K].
  Vector nullC(3);
  nullC << 0, p.Jm / p.Kt, -p.Bm / p.Kt;
  EXPECT_NEAR(std::abs(d.V.col(0).dot(nullC.normalized())), 1.0, 1e-12);
  EXPECT_TRUE(d.R_target_reached);
  EXPECT_NEAR(d.R(0, 0), -1000.0, 1e-9);
  EXPECT_LT(d.residual_17a, 1e-12);
  EXPECT_LT(d.residual_17b, 1e-12);
  ASSERT_TRUE(d.state_estimate.has_value());
  // Remark 4: the reduced-order observer has the same order here (w = n - l = 1).
  EXPECT_EQ(d.reduced_order, 4);
  EXPECT_FALSE(d.lower_than_reduced);
}

TEST(DcMotor, ClosedLoopPolesSeparate) {
  const dob::DobDesign d = motor_design();
  const dob::NominalGains g = dob::nominal_gains(d.plant, motor_controller());
  // Separation on the nominal plant: gamma(s) (s + 1000)^k with k = 4 for prop (three
  // roots of Delta(tau s) and R), 4 for the PIO, 6 for FM-Obs. The repeated root makes
  // single poles inaccurate (~ eps^(1/k)); the polynomial is accurate to ~1e-9.
  const Polynomial gamma = g.gamma;
  auto expected = [&](int k) { return gamma * Polynomial::from_roots(std::vector<cplx>(k, cplx(-1000.0, 0.0))); };
  const dob::DobLoopAnalysis prop = dob::analyse_dob_loop(d, motor_controller());
  expect_same_polynomial(prop.poles, expected(4), 1e-7);
  EXPECT_TRUE(prop.stable);
  EXPECT_EQ(prop.controller_order, 5);
  const dob::DobLoopAnalysis pio =
      dob::analyse_observer_loop(d.plant, nullptr, g, dob::pio_observer(d.plant, -1000.0, "x"), d.model.omega);
  expect_same_polynomial(pio.poles, expected(4), 1e-7);
  const dob::DobLoopAnalysis fm =
      dob::analyse_observer_loop(d.plant, nullptr, g, dob::fm_observer(d.plant, d.model.omega, -1000.0, "x"), d.model.omega);
  expect_same_polynomial(fm.poles, expected(6), 1e-6);
  EXPECT_EQ(fm.observer_order, 6);
}

TEST(DcMotor, LoopAnalysisInvariants) {
  const dob::DobDesign d = motor_design();
  const dob::DobLoopAnalysis a = dob::analyse_dob_loop(d, motor_controller());
  // |L(j W_c)| = 1 at every gain crossing.
  ASSERT_FALSE(a.margins.gain_crossings.empty());
  for (const auto& c : a.margins.gain_crossings) EXPECT_TRUE(Close(std::abs(a.loop(c.frequency)), 1.0, 1e-8));
  // The internal model: G_d^y vanishes at DC (bias) and at omega (nominal plant).
  EXPECT_LT(a.gdy_at_harmonics[0], 1e-9 * a.gdy_peak.gain);
  EXPECT_LT(a.gdy_dc, 1e-9 * a.gdy_peak.gain);
  // 1 + L vanishes at the closed-loop poles (checked at the simple pole nearest -21.4 of gamma).
  cplx p0 = a.poles.front();
  for (const cplx& p : a.poles)
    if (std::abs(p - cplx(-21.44, 0.0)) < std::abs(p0 - cplx(-21.44, 0.0))) p0 = p;
  const dob::ControlledLoop c = dob::controlled_loop(d.plant, a.gains, dob::prop_observer(d));
  const cplx L = -c.open_at_input.transfer(p0 + cplx(0.0, 1e-9));
  EXPECT_LT(std::abs(1.0 + L), 1e-5 * (1.0 + std::abs(L)));
  // Under the real parameters the loop stays stable (b / b_hat = 1.47 is inside (28)).
  const dob::Plant real = motor_canonical(table1_real());
  EXPECT_TRUE(dob::analyse_dob_loop(d, motor_controller(), &real).stable);
}

// The measured residual of the 20 Hz component of theta - theta* over whole periods of
// the second half after the disturbance starts: the internal models (Prop., FM-Obs.)
// remove it, the PIO's constant model does not (Fig. 6). A ratio of 100 is far from
// either side (the internal-model residuals are transients of the slowest loop pole).
constexpr double kResidualRatio = 100.0;

TEST(DcMotor, SimulationOfTheRealMotor) {
  const dob::DobDesign d = motor_design();
  const dob::TimeResponse r = dob::time_response(d, motor_controller(), motor_simulation());
  ASSERT_EQ(r.runs.size(), 3u);
  const dob::TimeResponseRun &prop = r.runs[0], &pio = r.runs[1], &fm = r.runs[2];
  EXPECT_EQ(prop.method, dob::Method::prop);
  EXPECT_EQ(pio.observer_order, 4);  // Table 2
  EXPECT_EQ(fm.observer_order, 6);
  // b / b_hat of the real motor: (Kt / (La Jm)) real over nominal, inside (28).
  const MotorParameters n = table1_nominal(), t = table1_real();
  EXPECT_TRUE(Close(r.true_b_ratio, (t.Kt / (t.La * t.Jm)) / (n.Kt / (n.La * n.Jm)), 1e-9));
  EXPECT_GT(r.true_b_ratio, dob::b_ratio_range(d.model).lo);
  ASSERT_TRUE(prop.stable);
  ASSERT_TRUE(pio.stable);
  // Before the disturbance both hold theta* = 5 (Fig. 4).
  for (const dob::TimeResponseRun* run : {&prop, &pio}) {
    std::size_t i = 0;
    while (run->t[i + 1] < 0.6) ++i;
    EXPECT_LT(std::abs(run->y[i] - 5.0), 1e-3) << dob::to_string(run->method);
  }
  EXPECT_GT(pio.harmonic_residual[0], kResidualRatio * prop.harmonic_residual[0]);
  EXPECT_GT(pio.peak_error, 3.0 * prop.peak_error);
  EXPECT_GT(pio.rms_velocity_error, 3.0 * prop.rms_velocity_error);
  // The FM-Obs. gain of controllers.h (one output combination, docs/dob.md) does not
  // keep the real motor stable (a finding, test FmObsOnTheRealMotor): reported as
  // unstable, with no numbers.
  EXPECT_FALSE(fm.stable);
  EXPECT_TRUE(std::isnan(fm.peak_error));
  EXPECT_TRUE(fm.t.empty());
}

// The finding of docs/dob.md: FM-Obs. (43) with every observer pole at -1000 and the
// gain of controllers.h closed around the real motor of Table 1 has closed-loop poles in
// the right half plane, while Prop. and PIO stay stable on the same motor. The
// closed-loop eigenvalues are checked against
// the closed-loop matrix at the rightmost pole (p I - A_cl singular, by the SVD) so the
// instability is the loop's, not an artefact of one eigenvalue routine.
TEST(DcMotor, FmObsOnTheRealMotor) {
  const dob::DobDesign d = motor_design();
  const dob::Plant real = motor_physical(table1_real());
  const dob::NominalGains g = dob::nominal_gains(d.plant, motor_controller());
  const dob::ObserverController fm = dob::fm_observer(d.plant, d.model.omega, -1000.0, "fm");
  const dob::DobLoopAnalysis a = dob::analyse_observer_loop(d.plant, &real, g, fm, d.model.omega);
  EXPECT_FALSE(a.stable);
  int unstable = 0;
  cplx worst;
  for (const cplx& p : a.poles)
    if (p.real() > 0) {
      ++unstable;
      if (p.real() > worst.real()) worst = p;
    }
  std::printf("FM-Obs. on the real motor: %d poles in Re s > 0, rightmost %.6g %+.6gj\n", unstable, worst.real(),
              std::abs(worst.imag()));
  ASSERT_GT(unstable, 0);
  EXPECT_TRUE(Close(a.spectral_abscissa, worst.real(), 1e-12));
  // The same pole from the state-space closed loop: det(p I - A_cl) = 0, relative.
  const dob::ControlledLoop c = dob::controlled_loop(real, g, fm);
  const Eigen::MatrixXcd M = worst * Eigen::MatrixXcd::Identity(c.A.rows(), c.A.cols()) - c.A.cast<cplx>();
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
  EXPECT_LT(svd.singularValues().tail(1)(0), 1e-9 * svd.singularValues()(0));
  for (const dob::ObserverController& o : {dob::prop_observer(d), dob::pio_observer(d.plant, -1000.0, "pio")})
    EXPECT_TRUE(dob::analyse_observer_loop(d.plant, &real, g, o, d.model.omega).stable) << dob::to_string(o.method);
}

TEST(DcMotor, SimulationOfTheNominalMotor) {
  // The true plant is the nominal one in physical form (35): every loop is stable by
  // separation, and the comparison of the three observers is the one of Fig. 6.
  const dob::DobDesign d = motor_design();
  dob::TimeResponseOptions o = motor_simulation();
  o.plant = dob::plant_form(motor_physical(table1_nominal()));
  const dob::TimeResponse r = dob::time_response(d, motor_controller(), o);
  const dob::TimeResponseRun &prop = r.runs[0], &pio = r.runs[1], &fm = r.runs[2];
  for (const auto& run : r.runs) ASSERT_TRUE(run.stable) << dob::to_string(run.method);
  EXPECT_TRUE(Close(r.true_b_ratio, 1.0, 1e-12));
  EXPECT_GT(pio.harmonic_residual[0], kResidualRatio * prop.harmonic_residual[0]);
  EXPECT_GT(pio.harmonic_residual[0], kResidualRatio * fm.harmonic_residual[0]);
  EXPECT_GT(pio.rms_error, 3.0 * prop.rms_error);
  EXPECT_GT(pio.peak_error, 3.0 * fm.peak_error);
  // Measured: peak |e| prop 2.1e-3, FM-Obs. 3.1e-2, PIO 0.30 rad; Fig. 6 shows Prop. and
  // FM-Obs. close, our FM-Obs. gain (one output combination) transients are larger.
}

TEST(DcMotor, TheDiscretisationIsExact) {
  // The autonomous closed loop is stepped by its matrix exponential: two steps give the
  // same samples up to rounding (no integration error), at the recorded times in common.
  const dob::DobDesign d = motor_design();
  dob::TimeResponseOptions fine = motor_simulation(0.7, 1e-5), coarse = motor_simulation(0.7, 1e-4);
  fine.record_every = 100;
  coarse.record_every = 10;
  const dob::TimeResponse a = dob::time_response(d, motor_controller(), fine);
  const dob::TimeResponse b = dob::time_response(d, motor_controller(), coarse);
  for (std::size_t m = 0; m < 3; ++m) {
    if (!a.runs[m].stable) continue;
    ASSERT_EQ(a.runs[m].t.size(), b.runs[m].t.size());
    for (std::size_t i = 0; i < a.runs[m].t.size(); ++i)
      // Rounding only: the state spans magnitudes from 1e-3 (the integrator) to 1e9 (the
      // filter's states), and 1e4..1e5 products by Phi accumulate to ~1e-8 relative; an
      // integration error of a step of 1e-4 s against poles at -1000 would be ~1e-2.
      EXPECT_TRUE(Close(a.runs[m].y[i], b.runs[m].y[i], 1e-6, 1e-9)) << m << " t = " << a.runs[m].t[i];
  }
}

}  // namespace
}  // namespace rgeso::test
