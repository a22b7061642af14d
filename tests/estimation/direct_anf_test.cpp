// Pieces of the RLM/SGN direct frequency ANF (RGESO paper, Section 4) against
// independent oracles: the product form of F, finite differences, a direct
// implementation of (38), hand-checked sequences.
#include "estimation/direct_anf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "algebra/errors.h"
#include "estimation/anf.h"
#include "test_util.h"

namespace rgeso::estimation {
namespace {

using cplx = std::complex<double>;

using test::Close;

std::vector<double> random_theta(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(0.05, 3.0);
  std::vector<double> th(n);
  for (auto& x : th) x = u(rng);
  return th;
}

// F(z^-1) from the product form (23), evaluated factor by factor.
cplx product_form(const std::vector<double>& theta, cplx zinv) {
  cplx p = 1.0;
  for (double th : theta) p *= 1.0 - 2.0 * std::cos(th) * zinv + zinv * zinv;
  return p;
}

TEST(NotchPolynomial, MirrorSymmetricSumEqualsProductForm) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (std::size_t n = 1; n <= 5; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto theta = random_theta(rng, n);
      const auto a = notch_coefficients(theta);
      ASSERT_EQ(a.size(), n + 1);
      EXPECT_EQ(a[0], 1.0);
      const cplx zinv(u(rng), u(rng));
      const cplx f24 = evaluate_mirror_symmetric(a, zinv), f23 = product_form(theta, zinv);
      // Tolerance: a few ulps of the largest term, |a_i| <= C(2N, i) 2^i.
      EXPECT_LT(std::abs(f24 - f23), 1e-11 * std::max(1.0, std::abs(f23))) << "N = " << n << ", trial " << trial;
    }
  }
}

TEST(NotchPolynomial, AnalyticTwoNotchCoefficientsAndZeros) {
  const std::vector<double> theta{0.3, 1.1};
  const auto a = notch_coefficients(theta);
  const double c1 = std::cos(0.3), c2 = std::cos(1.1);
  // (1 - 2 c1 z^-1 + z^-2)(1 - 2 c2 z^-1 + z^-2) = 1 - 2(c1 + c2) z^-1 + (2 + 4 c1 c2) z^-2 + ...
  EXPECT_TRUE(Close(a[1], -2.0 * (c1 + c2), 1e-15, 1e-15));
  EXPECT_TRUE(Close(a[2], 2.0 + 4.0 * c1 * c2, 1e-15, 1e-15));
  // The zeros are e^{+-j theta_i} on the unit circle (23).
  for (double th : theta) EXPECT_LT(std::abs(evaluate_mirror_symmetric(a, std::polar(1.0, th))), 1e-14);
}

TEST(CoefficientJacobian, RecursionMatchesCentralDifferences) {
  std::mt19937_64 rng(12);
  for (std::size_t n = 1; n <= 6; ++n) {
    const auto theta = random_theta(rng, n);
    const Eigen::MatrixXd jac = coefficient_jacobian(theta, notch_coefficients(theta));  // (33)-(34)
    const double h = 1e-6;
    for (std::size_t j = 0; j < n; ++j) {
      auto tp = theta, tm = theta;
      tp[j] += h;
      tm[j] -= h;
      const auto ap = notch_coefficients(tp), am = notch_coefficients(tm);
      for (std::size_t i = 1; i <= n; ++i) {
        const double fd = (ap[i] - am[i]) / (2.0 * h);
        // Central difference error ~ h^2 |a'''| + eps |a| / h, |a| <= 4^N: 1e-7 relative.
        EXPECT_TRUE(Close(jac(static_cast<Eigen::Index>(i - 1), static_cast<Eigen::Index>(j)), fd, 1e-7, 1e-7))
            << "N = " << n << ", d a_" << i << " / d theta_" << j;
      }
    }
  }
}

// Frozen filter (no adaptation) on a fixed input: the prediction errors and gradients.
struct FrozenRun {
  std::vector<double> e;
  std::vector<Eigen::VectorXd> psi;
};

FrozenRun run_frozen(const std::vector<double>& omega, const std::vector<double>& input, double gamma) {
  AnfOptions o;
  o.sample_time = 1e-3;
  o.gamma_0 = o.gamma_inf = gamma;
  o.lambda_0 = o.lambda_inf = 0.99;
  RlmAnf anf(o, omega);
  anf.set_adaptation(false);
  FrozenRun r;
  for (double v : input) {
    anf.update(v);
    r.e.push_back(anf.prediction_error());
    r.psi.push_back(anf.gradient());
    EXPECT_EQ(anf.prediction_error(), anf.posterior_error());  // frozen: (25) and (35) coincide
  }
  return r;
}

std::vector<double> white_input(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> v(n);
  for (auto& x : v) x = g(rng);
  return v;
}

TEST(DirectAnf, PredictionErrorEqualsNotchFilterOutput) {
  // (25) is H(z^-1) = F(z^-1)/F(gamma z^-1) (23) in difference-equation form; oracle: the
  // cascade of second-order sections (1 - 2c z^-1 + z^-2)/(1 - 2 c gamma z^-1 + gamma^2 z^-2).
  const std::vector<double> omega{300.0, 700.0, 1100.0};
  const double gamma = 0.9, dt = 1e-3;
  const auto v = white_input(300, 5);
  const FrozenRun run = run_frozen(omega, v, gamma);
  std::vector<double> x = v;
  for (double w : omega) {
    const double c = std::cos(w * dt);
    std::vector<double> y(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      const auto at = [&](const std::vector<double>& s, std::size_t d) { return k >= d ? s[k - d] : 0.0; };
      y[k] = x[k] - 2.0 * c * at(x, 1) + at(x, 2) + 2.0 * c * gamma * at(y, 1) - gamma * gamma * at(y, 2);
    }
    x = y;
  }
  for (std::size_t k = 0; k < v.size(); ++k) EXPECT_TRUE(Close(run.e[k], x[k], 1e-10, 1e-11)) << "k = " << k;
}

TEST(DirectAnf, GradientMatchesFiniteDifferencesOfPredictionError) {
  // psi_theta(t) = -d e(t) / d theta (29), computed through the filtered variables (30)-(31)
  // and the Jacobian (33)-(34); oracle: central differences of the frozen filter's e(t).
  const std::vector<double> omega{300.0, 700.0, 1100.0};
  const double dt = 1e-3, gamma = 0.9, h = 1e-3;  // h in rad/s: theta step 1e-6
  const auto v = white_input(200, 6);
  const FrozenRun base = run_frozen(omega, v, gamma);
  for (std::size_t j = 0; j < omega.size(); ++j) {
    auto wp = omega, wm = omega;
    wp[j] += h;
    wm[j] -= h;
    const FrozenRun rp = run_frozen(wp, v, gamma), rm = run_frozen(wm, v, gamma);
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double fd = -(rp.e[k] - rm.e[k]) / (2.0 * h * dt);
      // |psi| up to ~10; central-difference error ~1e-7 here.
      EXPECT_TRUE(Close(base.psi[k](static_cast<Eigen::Index>(j)), fd, 1e-6, 1e-6)) << "k = " << k << ", j = " << j;
    }
  }
}

// Direct implementation of the normal-equation form: Q = R / (1 - lambda) = P^-1,
// Q(t) = lambda Q(t-1) + psi psi^T + D(t), theta(t) = theta(t-1) + Q(t)^-1 psi e, which is (38)
// with D = delta I; with D = d_m delta e_k e_k^T it is exactly what (39)-(41) invert.
struct DirectLm {
  Eigen::MatrixXd q;
  Eigen::VectorXd theta;
  void step(const Eigen::VectorXd& psi, double e, double lambda, const Eigen::MatrixXd& d) {
    q = lambda * q + psi * psi.transpose() + d;
    theta += q.fullPivLu().solve(psi * e);
  }
};

struct LmSequence {
  std::vector<Eigen::VectorXd> psi;
  std::vector<double> e;
};

LmSequence lm_sequence(std::size_t n, std::size_t steps) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> g;
  LmSequence s;
  for (std::size_t t = 0; t < steps; ++t) {
    Eigen::VectorXd psi(n);
    for (Eigen::Index i = 0; i < psi.size(); ++i) psi(i) = g(rng);
    s.psi.push_back(psi);
    s.e.push_back(g(rng));
  }
  return s;
}

// The inversion-free update (39)-(41) and the direct form side by side from P(0) = p0 I,
// theta(0) = 0, the inversion-free one on the rotating column t mod n (40).
struct LmPair {
  Eigen::MatrixXd p;
  Eigen::VectorXd theta;
  DirectLm direct;
  LmPair(std::size_t n, double p0)
      : p(p0 * Eigen::MatrixXd::Identity(n, n)),
        theta(Eigen::VectorXd::Zero(n)),
        direct{Eigen::MatrixXd::Identity(n, n) / p0, Eigen::VectorXd::Zero(n)} {}
  // Step t >= 1 of sequence s; `d` is the direct form's LM term D(t).
  void step(const LmSequence& s, std::size_t t, double lambda, double delta, const Eigen::MatrixXd& d) {
    theta += lm_inversion_free_update(p, s.psi[t - 1], t % static_cast<std::size_t>(p.rows()), lambda, delta) * s.e[t - 1];
    direct.step(s.psi[t - 1], s.e[t - 1], lambda, d);
  }
  double rel_p() const { return (p - direct.q.inverse()).norm() / direct.q.inverse().norm(); }
  double rel_theta(double floor = 0.0) const {
    return (theta - direct.theta).norm() / std::max(floor, direct.theta.norm());
  }
};

TEST(InversionFreeUpdate, EqualsDirectInverseWithRotatingDeltaTerm) {
  // (39)-(41) are the matrix inversion lemma applied to Q(t) = lambda Q(t-1) + psi* Lambda^-1 psi*^T;
  // agreement with the direct inverse is to rounding (observed ~1e-13 relative; asserted 1e-9).
  const std::size_t n = 3, steps = 300;
  const double lambda = 0.99, delta = 1e-2, p0 = 10.0;
  const LmSequence s = lm_sequence(n, steps);
  LmPair run(n, p0);
  for (std::size_t t = 1; t <= steps; ++t) {
    const std::size_t k = t % n;  // (40)
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
    d(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k)) = static_cast<double>(n) * delta;  // (41)
    run.step(s, t, lambda, delta, d);
    ASSERT_LT(run.rel_p(), 1e-9) << "t = " << t;
    ASSERT_LT(run.rel_theta(1.0), 1e-9) << "t = " << t;
  }
}

TEST(InversionFreeUpdate, DeltaZeroIsEquation38WithoutLmTerm) {
  // delta = 0 (SGN): (39) reduces to the rank-one RLS update, identical to (38) with delta = 0.
  const std::size_t n = 3, steps = 200;
  const double lambda = 0.98, p0 = 5.0;
  const LmSequence s = lm_sequence(n, steps);
  LmPair run(n, p0);
  for (std::size_t t = 1; t <= steps; ++t) run.step(s, t, lambda, 0.0, Eigen::MatrixXd::Zero(n, n));
  EXPECT_LT(run.rel_p(), 1e-9);
  EXPECT_LT(run.rel_theta(), 1e-9);
}

TEST(InversionFreeUpdate, ApproximatesEquation38WithFullDeltaI) {
  // Against (38) itself (delta I every step), the rotating rank-one term is an approximation:
  // it adds d_m delta e_k e_k^T, whose average over d_m steps is delta I. Stated agreement on
  // this case (n = 3, lambda = 0.99, delta = 1e-2, 300 steps of unit-variance psi):
  // ||P - P_38|| / ||P_38|| = 8.7e-5 and ||theta - theta_38|| / ||theta_38|| = 4.3e-2
  // (measured; theta is a sum of 300 steps driven by random e, so the per-step gain
  // differences accumulate); asserted below 1e-3 / 0.1. Without the delta term the two
  // are identical (previous test).
  const std::size_t n = 3, steps = 300;
  const double lambda = 0.99, delta = 1e-2, p0 = 10.0;
  const LmSequence s = lm_sequence(n, steps);
  LmPair run(n, p0);
  for (std::size_t t = 1; t <= steps; ++t) run.step(s, t, lambda, delta, delta * Eigen::MatrixXd::Identity(n, n));
  std::printf("inversion-free vs (38) with delta I: rel P %.3g, rel theta %.3g\n", run.rel_p(), run.rel_theta());
  EXPECT_LT(run.rel_p(), 1e-3);
  EXPECT_LT(run.rel_theta(), 0.1);
}

TEST(Supervision, RejectsMissingOrInvertedBounds) {
  AnfOptions o;
  o.supervision = true;
  EXPECT_THROW(RlmAnf(o, std::vector<double>{200.0}), InvalidArgument);
  EXPECT_THROW(RlmAnf(o, std::vector<double>{200.0}, FrequencyBounds{{220.0}, {180.0}}), InvalidArgument);
  EXPECT_THROW(RlmAnf(o, std::vector<double>{200.0}, FrequencyBounds{{180.0}, {4000.0}}), InvalidArgument);  // above pi/dT
}

TEST(Options, ValidateNamesTheField) {
  const auto field_of = [](AnfOptions o) {
    try {
      o.validate();
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return std::string("none");
  };
  AnfOptions o;
  EXPECT_EQ(field_of(o), "none");
  o = AnfOptions{}; o.sample_time = 0.0; EXPECT_EQ(field_of(o), "anf.sample_time");
  o = AnfOptions{}; o.lambda_inf = 1.5; EXPECT_EQ(field_of(o), "anf.lambda_inf");
  o = AnfOptions{}; o.gamma_inf = 1.0; EXPECT_EQ(field_of(o), "anf.gamma_inf");
  o = AnfOptions{}; o.epsilon = 0.5; EXPECT_EQ(field_of(o), "anf.epsilon");
  o = AnfOptions{}; o.kappa = 1.0; EXPECT_EQ(field_of(o), "anf.kappa");
  o = AnfOptions{}; o.p_0 = std::nan(""); EXPECT_EQ(field_of(o), "anf.p_0");
  o = AnfOptions{}; o.delta_0 = -1.0; EXPECT_EQ(field_of(o), "anf.delta_0");
  o = AnfOptions{}; o.prefilter.enabled = true; EXPECT_EQ(field_of(o), "anf.prefilter.low");
}

TEST(Folding, EquivalentNotchesGiveTheSameFrequency) {
  const double pi = 3.14159265358979323846;
  for (double th : {0.0, 0.3, 1.5, 3.0}) {
    EXPECT_NEAR(fold_theta(-th), th, 1e-14);
    EXPECT_NEAR(fold_theta(th + 2.0 * pi), th, 1e-14);
    EXPECT_NEAR(fold_theta(th - 6.0 * pi), th, 1e-13);
    EXPECT_NEAR(fold_theta(2.0 * pi - th), th, 1e-14);
  }
  EXPECT_NEAR(fold_theta(pi + 0.2), pi - 0.2, 1e-14);
  EXPECT_TRUE(std::isnan(fold_theta(std::nan(""))));
  EXPECT_TRUE(std::isnan(fold_theta(INFINITY)));
}

TEST(Methods, NamesRoundTrip) {
  for (Method m : {Method::rlm, Method::sgn, Method::cascaded_rpe}) EXPECT_EQ(method_from_string(to_string(m)), m);
  EXPECT_THROW(method_from_string("lms"), InvalidArgument);
  EXPECT_EQ(cascaded_gradient_from_string("printed"), CascadedGradient::printed);
}

}  // namespace
}  // namespace rgeso::estimation
