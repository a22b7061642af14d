// Section 3.2: the admissible interval of b / b_hat against the closed form (28) and
// against the eigenvalues of A_sigma (26)-(27) over a sweep, for one and several
// harmonics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "algebra/linalg.h"
#include "dob/dob_util.h"
#include "dob/robustness.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

dob::HarmonicModel model(std::vector<double> omega, double tau, std::vector<double> alpha = {}) {
  dob::DobOptions o;
  o.omega = std::move(omega);
  o.tau = tau;
  o.alpha = std::move(alpha);
  return dob::harmonic_model(o);
}

bool a_sigma_stable(const dob::HarmonicModel& h, double rho) {
  for (const auto& e : eigenvalues_balanced(dob::a_sigma(h, rho)))
    if (!(e.real() < 0.0)) return false;
  return true;
}

// Every rho of a log sweep over [1e-3, 1e3] (points within 1e-6 of an end skipped): A_sigma
// is Hurwitz exactly inside the reported interval.
void expect_sweep_agrees(const dob::HarmonicModel& h, const dob::BRatioRange& r, const std::string& what) {
  int inside = 0, outside = 0;
  for (int k = 0; k <= 600; ++k) {
    const double rho = std::pow(10.0, -3.0 + k / 100.0);
    if (std::abs(rho - r.lo) <= 1e-6 * rho || (std::isfinite(r.hi) && std::abs(rho - r.hi) <= 1e-6 * rho)) continue;
    const bool in = rho > r.lo && rho < r.hi;
    (in ? inside : outside)++;
    EXPECT_EQ(a_sigma_stable(h, rho), in) << what << " rho = " << rho << " range (" << r.lo << ", " << r.hi << ")";
  }
  EXPECT_GT(inside, 0) << what;
}

TEST(BRatio, GeneralRangeIsRouth28ForOneHarmonic) {
  struct Case {
    double omega, tau;
    std::vector<double> alpha;
  };
  // alpha_1 > (tau w)^2 (a lower bound only) and alpha_1 < (tau w)^2 (a finite upper bound).
  const std::vector<Case> cases = {{40 * M_PI, 1e-3, {1, 3, 3}},  // Section 4.2.3
                                   {5 * M_PI, 1e-2, {1, 3, 3}},   // Section 4.1
                                   {100.0, 0.01, {2, 3, 4}},      // (tau w)^2 = 1 < alpha_1
                                   {300.0, 0.01, {1, 3, 3}},      // (tau w)^2 = 9 > alpha_1
                                   {1000.0, 0.003, {0.5, 2, 1.5}}};
  for (const Case& c : cases) {
    const dob::HarmonicModel h = model({c.omega}, c.tau, c.alpha);
    const dob::BRatioRange g = dob::b_ratio_range(h), r = dob::routh_28(h);
    const std::string what = "w " + std::to_string(c.omega) + " tau " + std::to_string(c.tau);
    EXPECT_TRUE(Close(g.lo, r.lo, 1e-10, 1e-14)) << what;
    if (std::isfinite(r.hi)) {
      EXPECT_TRUE(Close(g.hi, r.hi, 1e-10)) << what;
    } else {
      EXPECT_TRUE(std::isinf(g.hi)) << what;
    }
    expect_sweep_agrees(h, g, what);
  }
}

TEST(BRatio, DcMotorInterval) {
  // (28) with alpha = [1 3 3], tau = 1 ms, w = 40 pi: rho > (1 - 3 k) / (3 (3 - k)), k = (tau w)^2.
  const double k = std::pow(1e-3 * 40 * M_PI, 2);
  const dob::BRatioRange r = dob::b_ratio_range(model({40 * M_PI}, 1e-3, {1, 3, 3}));
  EXPECT_TRUE(Close(r.lo, (1 - 3 * k) / (3 * (3 - k)), 1e-12));
  EXPECT_TRUE(std::isinf(r.hi));
}

TEST(BRatio, ASigmaHasThePolynomialOf27) {
  const dob::HarmonicModel h = model({300.0}, 0.004, {1.5, 4, 2.5});
  const double rho = 1.7, k = std::pow(0.004 * 300.0, 2);
  // (27): s^3 + rho a2 s^2 + (rho a1 - (rho - 1) k) s + rho a0.
  const Polynomial expected({rho * 1.5, rho * 4 - (rho - 1) * k, rho * 2.5, 1.0});
  const Polynomial from_eigs = Polynomial::from_roots(eigenvalues_balanced(dob::a_sigma(h, rho)));
  for (int i = 0; i <= 3; ++i) EXPECT_TRUE(Close(from_eigs[i], expected[i], 1e-12, 1e-12)) << i;
  const Polynomial general = dob::a_sigma_polynomial(h, rho);
  for (int i = 0; i <= 3; ++i) EXPECT_TRUE(Close(general[i], expected[i], 1e-14, 1e-14)) << i;
}

TEST(BRatio, SeveralHarmonicsAgainstTheSweep) {
  const std::vector<std::vector<double>> omegas = {{50.0, 120.0}, {200.0, 400.0, 600.0}, {900.0, 1500.0}};
  for (const auto& om : omegas)
    for (double tau : {1e-4, 1e-3, 3e-3}) {
      const dob::HarmonicModel h = model(om, tau);
      const dob::BRatioRange r = dob::b_ratio_range(h);
      EXPECT_LT(r.lo, 1.0);
      EXPECT_GT(r.hi, 1.0);
      expect_sweep_agrees(h, r, "N " + std::to_string(om.size()) + " tau " + std::to_string(tau));
    }
}

TEST(BRatio, Applicability) {
  dob::Plant p;
  p.A = Matrix::Zero(2, 2);
  p.B = Matrix::Zero(2, 1);
  p.B(1, 0) = 2.0;
  p.F = Vector::Zero(2);
  p.F(1) = 1.0;
  p.C = Matrix::Identity(2, 2);
  EXPECT_FALSE(dob::b_ratio_not_applicable(p, 1e-9).has_value());
  p.F(0) = 1.0;
  EXPECT_TRUE(dob::b_ratio_not_applicable(p, 1e-9).has_value());
}

}  // namespace
}  // namespace rgeso::test
