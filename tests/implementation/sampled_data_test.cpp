// The sampled-data loop: the plant's ZOH against closed forms, discrete margins of an
// analytic loop, the closed-loop poles in z against e^{p T} of the continuous poles and
// the margins against the continuous ones as T -> 0.
#include "implementation/sampled_data.h"

#include "implementation/export.h"

#include <gtest/gtest.h>

#include <cmath>

#include "implementation/loops.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso::implementation {
namespace {

using Method = DiscretisationMethod;
using test::Close;
constexpr double kPi = 3.14159265358979323846;

// P = b / (s (s + a)) with y and y' measured: ZOH in closed form,
//   y'/u: (b / a) (1 - e^{-aT}) z^-1 / (1 - e^{-aT} z^-1),
//   y/u:  b/a [T z^-1/(1 - z^-1) - (1 - e^{-aT})/a z^-1 / (1 - e^{-aT} z^-1)].
TEST(PlantZoh, SecondOrderPlantAndItsDerivative) {
  LoopStructure st = test::vcm_structure();
  const double a = 3.0, b = 7.0, T = 0.01;
  st.plant_num = Polynomial({b});
  st.plant_den = Polynomial({0.0, a, 1.0});
  const DiscreteStateSpace p = plant_zoh(st, T);
  const double e = std::exp(-a * T);
  for (double w : {0.5, 10.0, 100.0, 300.0}) {
    const cplx zi = std::polar(1.0, -w * T);
    const cplx v = (b / a) * (1 - e) * zi / (1.0 - e * zi);
    const cplx y = (b / a) * (T * zi / (1.0 - zi) - (1 - e) / a * zi / (1.0 - e * zi));
    EXPECT_TRUE(Close(p.frequency_response(w, 0, 1), v, 1e-12)) << w;
    EXPECT_TRUE(Close(p.frequency_response(w, 0, 0), y, 1e-10)) << w;  // the integrator's difference loses ~2 digits
  }
}

// A fractional delay f T inside the ZOH: the sampled plant against an independent
// fine-step integration of the continuous plant b / (s (s + a)) (classical RK4, 2000
// steps per sample, the switch of the held input at k T + f T a step boundary) driven by
// the held input delayed by f T, y and y' at the sampling instants, several fractions.
TEST(PlantZoh, FractionalDelayEqualsAFineStepSimulation) {
  LoopStructure st = test::vcm_structure();
  const double a = 3.0, b = 7.0, T = 0.01;
  st.plant_num = Polynomial({b});
  st.plant_den = Polynomial({0.0, a, 1.0});
  for (double f : {0.37123, 0.5, 0.9}) {
    const DiscreteStateSpace p = plant_zoh(st, T, f);
    const int n = 60, steps = 1000;
    std::vector<double> v(n);
    for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = std::sin(0.7 * k) + (k > 20 ? 0.5 : 0.0);
    Eigen::VectorXd xd = Eigen::VectorXd::Zero(p.A.rows());
    double x1 = 0, x2 = 0;  // y, y'
    auto rk4 = [&](double u, double h) {
      auto f1 = [&](double, double y2) { return y2; };
      auto f2 = [&](double, double y2) { return -a * y2 + b * u; };
      const double k1 = f1(x1, x2), l1 = f2(x1, x2);
      const double k2 = f1(x1 + 0.5 * h * k1, x2 + 0.5 * h * l1), l2 = f2(x1 + 0.5 * h * k1, x2 + 0.5 * h * l1);
      const double k3 = f1(x1 + 0.5 * h * k2, x2 + 0.5 * h * l2), l3 = f2(x1 + 0.5 * h * k2, x2 + 0.5 * h * l2);
      const double k4 = f1(x1 + h * k3, x2 + h * l3), l4 = f2(x1 + h * k3, x2 + h * l3);
      x1 += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      x2 += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
    };
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd y = p.C * xd + p.D * v[static_cast<std::size_t>(k)];
      EXPECT_TRUE(Close(y(0), x1, 1e-9, 1e-12)) << "f " << f << " k " << k;
      EXPECT_TRUE(Close(y(1), x2, 1e-9, 1e-12)) << "f " << f << " k " << k;
      const double prev = k > 0 ? v[static_cast<std::size_t>(k - 1)] : 0.0;
      for (int i = 0; i < steps; ++i) rk4(prev, f * T / steps);
      for (int i = 0; i < steps; ++i) rk4(v[static_cast<std::size_t>(k)], (1 - f) * T / steps);
      xd = p.A * xd + p.B * v[static_cast<std::size_t>(k)];
    }
  }
}

// lti's Tustin of a state space (the core's discretisation) against its Tustin of a
// transfer function (the bilinear substitution in polynomials), with and without
// prewarping, on a third-order system with a direct term.
TEST(LtiTustin, StateSpaceEqualsTransferFunction) {
  const Polynomial num({3.0, -1.0, 0.5, 2.0}), den({50.0, 31.0, 8.0, 1.0});
  const StateSpace ss = controllable_canonical(num, den);
  for (double wp : {0.0, 40.0}) {
    const double T = 0.01;
    const DiscreteStateSpace d = tustin(ss, T, wp);
    const DiscreteTransferFunction tf = tustin(num, den, T, wp);
    // Near z = 1 the expanded polynomials in z^-1 lose digits (poles within w T of z = 1
    // and coefficients of size ~8): 1e-9 relative.
    for (double w : {0.1, 3.0, 40.0, 200.0, 310.0})
      EXPECT_TRUE(Close(d.frequency_response(w), tf.frequency_response(w), 1e-9)) << w;
  }
}

// L(z) = g z^-1 / (z - 1) (integrator b / s by ZOH, static gain, one sample of delay):
// z (z - 1) = 2 j sin(theta / 2) e^{j 3 theta / 2}, so the phase crossing is at
// theta = pi / 3 with |z (z - 1)| = 1 (GM = -20 log10 g) and the gain crossing at
// theta_c = 2 asin(g / 2) with PM = 90 deg - 1.5 theta_c.
TEST(DiscreteMargins, IntegratorWithOneSampleDelay) {
  const double T = 1e-3;
  for (double g : {0.1, 0.5, 0.9}) {
    const Response L = [&](double w) {
      const cplx z = std::polar(1.0, w * T);
      return g / (z * (z - 1.0));
    };
    const std::vector<double> grid = discrete_grid({{g / T, 0.0}}, T);
    ASSERT_DOUBLE_EQ(grid.back(), kPi / T);
    const LowFrequencyAsymptote low{1, g / T};
    const Margins m = compute_margins(L, sample_adaptive(L, grid), &low);
    ASSERT_TRUE(m.gain_margin_db && m.phase_margin_deg);
    EXPECT_TRUE(Close(*m.gain_margin_db, -20 * std::log10(g), 1e-9));
    EXPECT_TRUE(Close(*m.gain_margin_frequency, kPi / (3 * T), 1e-9));
    const double theta_c = 2 * std::asin(g / 2);
    EXPECT_TRUE(Close(*m.crossover_frequency, theta_c / T, 1e-9));
    EXPECT_TRUE(Close(*m.phase_margin_deg, 90.0 - 1.5 * theta_c * 180 / kPi, 1e-9));
  }
}

struct Case {
  const char* name;
  ClosedLoop loop;
};

// As T -> 0 (f_s = 1 MHz) every continuous closed-loop pole p appears as z = e^{p T}
// among the poles of the sampled loop (which has more: the delays' and the duplicated
// delay line's poles near z = 0), and the margins (delay_samples = 0) tend to the continuous ones.
TEST(SampledLoop, TendsToTheContinuousLoop) {
  for (const Case& c : {Case{"vcm", test::vcm_loop()}, Case{"n3", test::third_order_loop()},
                        Case{"n2_reduced", test::reduced_observer_loop()}}) {
    const LoopAnalysis a = analyse(c.loop);
    ASSERT_TRUE(a.poles.stable) << c.name;
    for (Method m : {Method::tustin, Method::zoh}) {
      const double T = 1e-6;
      const DiscreteController d = discretise(c.loop, T, m, 0);
      const SampledAnalysis s = analyse_sampled(c.loop, a, d);
      EXPECT_TRUE(s.stable) << c.name;
      for (const cplx& p : a.poles.poles) {
        double best = HUGE_VAL;
        for (const cplx& z : s.poles) best = std::min(best, std::abs(z - std::exp(p * T)));
        // |dz| = T |dp|: poles within 1 % of |p| (the delay and the hold shift them by
        // O(|p|^2 T), below 1 % of |p| for |p| T < 5e-3).
        EXPECT_LT(best, 1e-2 * std::abs(p) * T) << c.name << " pole " << p;
      }
      ASSERT_TRUE(a.margins.phase_margin_deg && s.analysis.margins.phase_margin_deg) << c.name;
      // Without computation delay, the hold's half sample at the crossover costs W_c T / 2 rad.
      const double lag_deg = 0.5 * *a.margins.crossover_frequency * T * 180 / kPi;
      EXPECT_NEAR(*s.analysis.margins.phase_margin_deg, *a.margins.phase_margin_deg - lag_deg, 0.02 + 0.1 * lag_deg)
          << c.name;
      EXPECT_NEAR(*s.analysis.margins.crossover_frequency, *a.margins.crossover_frequency,
                  1e-3 * *a.margins.crossover_frequency)
          << c.name;
      if (a.margins.gain_margin_db) {
        ASSERT_TRUE(s.analysis.margins.gain_margin_db) << c.name;
        EXPECT_NEAR(*s.analysis.margins.gain_margin_db, *a.margins.gain_margin_db, 0.05) << c.name;
      }
      EXPECT_NEAR(20 * std::log10(s.analysis.gdy_peak.gain), 20 * std::log10(a.gdy_peak.gain), 0.05) << c.name;
    }
  }
}

// The closed-loop matrix is the loop of the two state spaces: simulating the controller
// (assembled) and the plant (ZOH) separately, sample by sample with the delay line in
// between, gives the same trajectory as iterating the matrix.
TEST(SampledLoop, ClosedLoopMatrixEqualsTheInterconnection) {
  const ClosedLoop loop = test::vcm_loop();
  for (int K : {0, 1, 3})
    for (Compensation comp : {Compensation::none, Compensation::predictor})
      for (double f : {0.0, 0.4}) {
        const DiscreteController d = discretise(loop, 1.0 / 5000, Method::tustin, K, comp, f);
        const SampledLoop sl = sampled_loop(d, loop.structure());
        const Eigen::MatrixXd M = sl.closed_loop_matrix();
        const Eigen::Index nx = d.assembled.A.rows(), np = sl.plant.A.rows();
        Eigen::VectorXd X = Eigen::VectorXd::Zero(nx), xp = Eigen::VectorXd::Zero(np);
        xp(0) = 1e-3;  // an initial plant state
        Eigen::VectorXd full = Eigen::VectorXd::Zero(M.rows());
        full.segment(nx, np) = xp;
        std::vector<double> line(static_cast<std::size_t>(K), 0.0);  // u[k-1] .. u[k-K]
        for (int k = 0; k < 200; ++k) {
          // u depends on y at the same sample; with K = 0 the plant's direct term is zero (strictly proper).
          Eigen::VectorXd in(1 + d.q);
          in(0) = 0.0;
          const Eigen::VectorXd ym0 = sl.plant.C * xp;
          in.tail(d.q) = ym0;
          const double u = (d.assembled.C * X + d.assembled.D * in)(0);
          const double up = K > 0 ? line.back() : u;
          X = d.assembled.A * X + d.assembled.B * in;
          xp = sl.plant.A * xp + sl.plant.B * up;
          for (int j = K - 1; j > 0; --j) line[static_cast<std::size_t>(j)] = line[static_cast<std::size_t>(j - 1)];
          if (K > 0) line[0] = u;
          full = M * full;
          EXPECT_TRUE(Close(full(nx), xp(0), 1e-9, 1e-12 * 1e-3)) << "K " << K << " k " << k;
        }
      }
}

// The Nyquist bound: disturbance maxima, resonances and the constraints' frequencies; a
// goal without a finite frequency (a gain margin with no phase crossing, a modulus
// margin at infinity) bounds nothing, nor does the H-inf peak.
TEST(NyquistBound, NonFiniteConstraintFrequenciesAreNoBound) {
  const ClosedLoop loop = test::vcm_loop();
  std::vector<Disturbance> dist(1);
  dist[0].frequency = 600;
  dist[0].min = 540;
  dist[0].max = 660;
  ConstraintValue gm, pm, hinf;
  gm.kind = ConstraintKind::gain_margin;
  gm.frequency = HUGE_VAL;
  pm.kind = ConstraintKind::phase_margin;
  pm.frequency = 5000;
  hinf.kind = ConstraintKind::hinf;
  hinf.frequency = 9000;
  double wr = 0;
  for (const Resonance& r : loop.design().resonances) wr = std::max(wr, r.omega);
  EXPECT_EQ(highest_required_frequency(loop, dist, {gm}), std::max(660.0, wr));
  EXPECT_EQ(highest_required_frequency(loop, dist, {gm, pm, hinf}), 5000.0);
  gm.frequency = NAN;
  EXPECT_EQ(highest_required_frequency(loop, dist, {gm}), std::max(660.0, wr));
}

}  // namespace
}  // namespace rgeso::implementation
