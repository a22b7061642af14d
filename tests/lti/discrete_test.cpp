// Discretisation (lti/discrete.h) against closed forms: the matrix exponential of a
// rotation generator, the zero-order hold of a first-order lag and of a double
// integrator, the response of a ZOH model computed two ways (state space and transfer
// function), the sampled step response, and Tustin with and without prewarping.
#include "lti/discrete.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "test_util.h"

namespace rgeso {
namespace {

using test::Close;

TEST(MatrixExponential, RotationGenerator) {
  const double w = 3.7, t = 0.9;
  Eigen::MatrixXd M(2, 2);
  M << 0.0, w * t, -w * t, 0.0;
  const Eigen::MatrixXd E = matrix_exponential(M);
  EXPECT_TRUE(Close(E(0, 0), std::cos(w * t), 1e-14, 1e-15));
  EXPECT_TRUE(Close(E(0, 1), std::sin(w * t), 1e-14, 1e-15));
  EXPECT_TRUE(Close(E(1, 0), -std::sin(w * t), 1e-14, 1e-15));
  EXPECT_TRUE(Close(E(1, 1), std::cos(w * t), 1e-14, 1e-15));
}

// a / (s + a): ZOH gives (1 - e^{-aT}) z^-1 / (1 - e^{-aT} z^-1).
TEST(Zoh, FirstOrderLagClosedForm) {
  const double a = 40.0, T = 1e-3, e = std::exp(-a * T);
  const DiscreteTransferFunction d = zoh(Polynomial({a}), Polynomial({a, 1.0}), T);
  ASSERT_EQ(d.den.degree(), 1);
  EXPECT_TRUE(Close(d.den[0], 1.0, 1e-15, 0.0));
  EXPECT_TRUE(Close(d.den[1], -e, 1e-13, 0.0));
  EXPECT_TRUE(Close(d.num[0], 0.0, 0.0, 1e-14));
  EXPECT_TRUE(Close(d.num[1], 1.0 - e, 1e-11, 0.0));
}

// 1 / s^2: ZOH gives (T^2 / 2) (z^-1 + z^-2) / (1 - z^-1)^2 (two poles at z = 1).
TEST(Zoh, DoubleIntegratorClosedForm) {
  const double T = 2e-4;
  const DiscreteTransferFunction d = zoh(Polynomial({1.0}), Polynomial({0.0, 0.0, 1.0}), T);
  EXPECT_TRUE(Close(d.den[1], -2.0, 1e-12, 0.0));
  EXPECT_TRUE(Close(d.den[2], 1.0, 1e-12, 0.0));
  EXPECT_TRUE(Close(d.num[0], 0.0, 0.0, 1e-12 * T * T));
  EXPECT_TRUE(Close(d.num[1], 0.5 * T * T, 1e-10, 0.0));
  EXPECT_TRUE(Close(d.num[2], 0.5 * T * T, 1e-10, 0.0));
}

// The VCM plant 22390 / (s^2 + 131.5 s + 84.9) and a third-order plant with a resonance:
// the ZOH transfer function and the ZOH state space give the same response on the unit
// circle, and the discrete step response equals the continuous one at the samples.
TEST(Zoh, TransferFunctionAgreesWithStateSpaceAndStepSamples) {
  struct Case {
    Polynomial num, den;
    double T;
  };
  const Case cases[] = {
      {Polynomial({22390.0}), Polynomial({84.9, 131.5, 1.0}), 1.0 / 5000.0},
      {Polynomial({4.0e6, 50.0}), Polynomial({0.0, 1.0e6, 20.0, 1.0}), 1.0 / 20000.0},
      {Polynomial({1.0, 0.2, 3e-3}), Polynomial({2.0, 3.0, 1.5, 0.01}), 0.05},
  };
  for (const Case& c : cases) {
    const DiscreteTransferFunction tf = zoh(c.num, c.den, c.T);
    const DiscreteStateSpace ss = zoh(controllable_canonical(c.num, c.den), c.T);
    for (double f : {0.013, 0.1, 0.37, 0.9, 1.7, 2.9}) {
      const double w = f / c.T;
      const cplx a = tf.frequency_response(w), b = ss.frequency_response(w);
      EXPECT_TRUE(Close(std::abs(a - b), 0.0, 0.0, 1e-9 * std::abs(b))) << "w = " << w;
    }
    // Step response: y[k] from the difference equation against C x(kT) of the
    // continuous system driven by a unit step (augmented exponential, held input 1).
    const StateSpace cs = controllable_canonical(c.num, c.den);
    const int n = cs.states();
    Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
    aug.topLeftCorner(n, n) = cs.A;
    aug.topRightCorner(n, 1) = cs.B;
    std::vector<double> y, u;
    for (int k = 0; k < 12; ++k) {
      u.push_back(1.0);
      double acc = 0.0;
      for (int i = 0; i <= tf.num.degree(); ++i)
        if (k - i >= 0) acc += tf.num[i] * u[static_cast<std::size_t>(k - i)];
      for (int i = 1; i <= tf.den.degree(); ++i)
        if (k - i >= 0) acc -= tf.den[i] * y[static_cast<std::size_t>(k - i)];
      y.push_back(acc);
      Eigen::VectorXd z0 = Eigen::VectorXd::Zero(n + 1);
      z0(n) = 1.0;
      const Eigen::VectorXd z = matrix_exponential(aug * (k * c.T)) * z0;
      const double yc = (cs.C * z.head(n))(0) + cs.D(0, 0);
      EXPECT_TRUE(Close(acc, yc, 1e-8, 1e-10 * std::abs(c.num[0] / c.den.coefficients().back()))) << "k = " << k;
    }
  }
}

// Tustin of 1 / (s + a), no prewarp: (1 + z^-1) / ((c + a) + (a - c) z^-1), c = 2 / T.
TEST(Tustin, FirstOrderClosedForm) {
  const double a = 30.0, T = 1e-3, c = 2.0 / T;
  const DiscreteTransferFunction d = tustin(Polynomial({1.0}), Polynomial({a, 1.0}), T);
  EXPECT_TRUE(Close(d.num[0], 1.0 / (c + a), 1e-14, 0.0));
  EXPECT_TRUE(Close(d.num[1], 1.0 / (c + a), 1e-14, 0.0));
  EXPECT_TRUE(Close(d.den[1], (a - c) / (c + a), 1e-14, 0.0));
}

// A resonant factor (s^2 + zn s + w^2) / (s^2 + zd s + w^2): prewarped at w its discrete
// response at e^{j w T} equals the continuous one at j w (the notch stays at w); without
// prewarping it does not: the notch moves off w (the frequency warps by
// (2/T) tan(w T / 2) / w) and the response at w differs by more than 10 % of its value.
TEST(Tustin, PrewarpingKeepsTheResonance) {
  const double w = 600.0, zn = 0.5, zd = 90.0;
  const Polynomial num({w * w, zn, 1.0}), den({w * w, zd, 1.0});
  for (double fs : {1617.0, 5000.0, 20000.0}) {
    const double T = 1.0 / fs;
    const DiscreteTransferFunction d = tustin(num, den, T, w);
    const cplx g = num.at_jw(w) / den.at_jw(w);
    EXPECT_TRUE(Close(std::abs(d.frequency_response(w) - g), 0.0, 0.0, 1e-10 * std::abs(g))) << fs;
    const DiscreteTransferFunction plain = tustin(num, den, T);
    EXPECT_GT(std::abs(plain.frequency_response(w) - g), 0.1 * std::abs(g)) << fs;
  }
}

TEST(Discretisation, RejectsBadSampleTimeAndPrewarp) {
  EXPECT_THROW(zoh(Polynomial({1.0}), Polynomial({1.0, 1.0}), 0.0), InvalidArgument);
  EXPECT_THROW(zoh(Polynomial({1.0}), Polynomial({1.0, 1.0}), std::nan("")), InvalidArgument);
  EXPECT_THROW(zoh(Polynomial({0.0, 0.0, 1.0}), Polynomial({1.0, 1.0}), 1e-3), InvalidArgument);
  EXPECT_THROW(tustin(Polynomial({1.0}), Polynomial({1.0, 1.0}), 1e-3, 4000.0), InvalidArgument);
  EXPECT_THROW(tustin(Polynomial({1.0}), Polynomial({1.0, 1.0}), -1e-3), InvalidArgument);
}

// A realisation of num(z^-1) / den(z^-1) has the transfer function's response, and its
// poles are the roots in z of den (built from chosen roots).
TEST(Realisation, MatchesTheTransferFunctionAndItsPoles) {
  // den = (1 - 0.5 z^-1)(1 + 0.25 z^-1)(1 - 0.9 z^-1), num with a direct term and a delay.
  const Polynomial den = Polynomial({1.0, -0.5}) * Polynomial({1.0, 0.25}) * Polynomial({1.0, -0.9});
  const Polynomial num({0.3, 0.0, -1.2, 0.7, 0.2});  // degree 4 > deg den: m = 4 states
  const DiscreteTransferFunction g{num, den, 1e-3};
  const DiscreteStateSpace s = realisation(g);
  EXPECT_EQ(s.states(), 4);
  for (double w : {0.0, 10.0, 500.0, 3000.0}) EXPECT_TRUE(Close(s.frequency_response(w), g.frequency_response(w), 1e-13, 1e-14)) << w;
  std::vector<cplx> z = z_roots(den);
  std::sort(z.begin(), z.end(), [](cplx a, cplx b) { return a.real() < b.real(); });
  ASSERT_EQ(z.size(), 3u);
  EXPECT_TRUE(Close(z[0], -0.25, 1e-14, 1e-15));
  EXPECT_TRUE(Close(z[1], 0.5, 1e-14, 1e-15));
  EXPECT_TRUE(Close(z[2], 0.9, 1e-14, 1e-15));
  const Eigen::EigenSolver<Eigen::MatrixXd> es(s.A);
  std::vector<double> e;
  e.reserve(4);
  for (int i = 0; i < 4; ++i) e.push_back(es.eigenvalues()(i).real());
  std::sort(e.begin(), e.end());
  EXPECT_NEAR(e[0], -0.25, 1e-12);  // then the padding root at z = 0
  EXPECT_NEAR(e[1], 0.0, 1e-12);
  EXPECT_NEAR(e[2], 0.5, 1e-12);
  EXPECT_NEAR(e[3], 0.9, 1e-12);
}

}  // namespace
}  // namespace rgeso
