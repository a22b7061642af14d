#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <random>

#include "algebra/errors.h"
#include "algebra/linalg.h"
#include "algebra/polynomial.h"
#include "algebra/scalar_solvers.h"
#include "test_util.h"

namespace rgeso {
namespace {

using test::Close;

TEST(Polynomial, ArithmeticAndEvaluation) {
  const Polynomial p({1.0, -3.0, 2.0});  // 2 s^2 - 3 s + 1 = (2s - 1)(s - 1)
  EXPECT_EQ(p.degree(), 2);
  EXPECT_DOUBLE_EQ(p(1.0), 0.0);
  EXPECT_DOUBLE_EQ(p(0.5), 0.0);
  const Polynomial q = p * Polynomial({0.0, 1.0});
  EXPECT_EQ(q.degree(), 3);
  EXPECT_DOUBLE_EQ(q(2.0), 2.0 * p(2.0));
  EXPECT_EQ(Polynomial::from_descending({2, -3, 1}).coefficients(), p.coefficients());
  EXPECT_DOUBLE_EQ(p.derivative()(3.0), 4.0 * 3.0 - 3.0);
  EXPECT_DOUBLE_EQ(p.scaled(2.0)(1.5), p(3.0));
  EXPECT_TRUE((p - p).is_zero());
}

// Build inputs from known answers: random roots (seeded, overridable with
// RGESO_TEST_SEED) spread over many decades, as closed-loop poles of the VCM are.
TEST(Polynomial, RootsRecoverKnownRootsOverManyDecades) {
  const std::uint64_t seed = test::test_seed(2024);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> lg(-1.0, 5.0), ang(0.1, 1.4);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cplx> roots;
    const int pairs = 1 + trial % 4;
    for (int k = 0; k < pairs; ++k) {
      const double r = std::pow(10.0, lg(rng)), a = ang(rng);
      roots.push_back(std::polar(r, M_PI - a));
      roots.push_back(std::conj(roots.back()));
    }
    if (trial % 2) roots.push_back(-std::pow(10.0, lg(rng)));
    const Polynomial p = Polynomial::from_roots(roots);
    std::vector<cplx> got = p.roots();
    ASSERT_EQ(got.size(), roots.size()) << "seed " << seed << " trial " << trial;
    for (const cplx& r : roots) {
      double best = INFINITY;
      for (const cplx& g : got) best = std::min(best, std::abs(g - r));
      EXPECT_LT(best, 1e-8 * std::abs(r)) << "seed " << seed << " trial " << trial << " root " << r;
    }
  }
}

// Isolating radii against known roots: approximations moved off the roots by a relative
// delta (seeded) each keep their root inside their disk, and the disk is of the size of
// the move where the move dominates rounding (Weierstrass: |W_i| = |z_i - root_i| to
// first order, the radius at most N times it, 2 |W_i| when the scaled disk isolates);
// roots from 1e-1 to 1e18 (the spread of issue 27's loops) give finite radii; coinciding
// approximations give none.
TEST(Polynomial, InclusionRadiiHoldTheRootsAndAreOfTheSizeOfTheError) {
  const std::uint64_t seed = test::test_seed(27);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ph(0.0, 2 * M_PI);
  const std::vector<std::vector<cplx>> cases = {
      {{-9.955, 0.074}, {-9.955, -0.074}, {-10.09, 0}, {-152.9, 243.9}, {-152.9, -243.9}, {-7.45e9, 0}},
      {{-1e18, 0}, {-0.115, 400}, {-0.115, -400}, {236, 717}, {236, -717}, {-227, 0}},
      {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 0}}};
  for (const auto& roots : cases) {
    const Polynomial p = Polynomial::from_roots(roots, 22390.0);
    for (double delta : {1e-12, 1e-9, 1e-7}) {
      std::vector<cplx> z;
      z.reserve(roots.size());
      for (const cplx& r : roots) z.push_back(r + std::polar(delta * std::abs(r), ph(rng)));
      const std::vector<double> rad = p.inclusion_radii(z);
      ASSERT_EQ(rad.size(), roots.size());
      for (std::size_t i = 0; i < roots.size(); ++i) {
        const double moved = std::abs(z[i] - roots[i]);
        EXPECT_LE(moved, rad[i]) << "seed " << seed << " root " << roots[i] << " delta " << delta;
        // N |W_i| ~ N moved where the move dominates the rounding of p(z_i); below that
        // the radius stays well inside the poles' tolerance of 1e-6.
        if (delta >= 1e-7) {
          EXPECT_LE(rad[i], 4.0 * roots.size() * moved) << "seed " << seed << " root " << roots[i];
        }
        EXPECT_LE(rad[i], 1e-6 * std::abs(roots[i])) << "seed " << seed << " root " << roots[i] << " delta " << delta;
      }
    }
  }
  const Polynomial q = Polynomial::from_roots({{-1, 0}, {-2, 0}});
  for (double r : q.inclusion_radii({{-1, 0}, {-1, 0}})) EXPECT_EQ(r, INFINITY);
  // Disks that meet: approximations of -1 and -2 moved half-way towards each other.
  for (double r : q.inclusion_radii({{-1.45, 0}, {-1.55, 0}})) EXPECT_EQ(r, INFINITY);
  for (double r : q.inclusion_radii({{-1, 0}})) EXPECT_EQ(r, INFINITY);  // not N approximations
}

// A near-triple cluster that double precision cannot isolate: roots -65536, -65537,
// -65538 (relative spacing 1.5e-5) beside -1 and -3 + 4j, -3 - 4j. Every coefficient is
// an integer below 2^53 (asserted), so the stored polynomial is the exact one and its
// roots are known. Near the cluster the rounding bound of p, ~ 30 eps sum |c_k| |z|^k
// (sum ~ 8 |z|^6 = 6e29), over the products of the distances to the other roots
// (~ 2 |z|^3 = 6e14), is ~ 10 against the cluster's spacing of 1: double's disks meet. In
// extended precision it is ~ 5e-3, so each root gets an isolating disk within 1e-6
// relative, and the disk holds the root (the cluster's polished roots stay ~2e-5 off, the
// extended evaluation's own noise there; the others polish to the exact roots to a few
// units in the last place).
TEST(Polynomial, ExtendedEvaluationIsolatesANearTripleCluster) {
  if (std::numeric_limits<long double>::digits <= std::numeric_limits<double>::digits)
    GTEST_SKIP() << "long double is double here: no extended evaluation";
  const std::vector<cplx> roots = {{-65536, 0}, {-65537, 0}, {-65538, 0}, {-1, 0}, {-3, 4}, {-3, -4}};
  const Polynomial p = Polynomial::from_roots(roots);
  for (double c : p.coefficients()) {
    ASSERT_EQ(c, std::round(c)) << "coefficients must be exact integers";
    ASSERT_LT(std::abs(c), 9007199254740992.0) << "and below 2^53";
  }
  std::vector<cplx> z;
  z.reserve(roots.size());
  for (const cplx& r : roots) z.push_back(p.polished_root(r + 1e-7 * std::abs(r)));  // a start 1e-7 off
  for (std::size_t i = 3; i < roots.size(); ++i)  // away from the cluster
    EXPECT_LE(std::abs(z[i] - roots[i]), 8 * std::numeric_limits<double>::epsilon() * std::abs(roots[i])) << roots[i];
  const std::vector<double> rad = p.inclusion_radii(z);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_LE(std::abs(z[i] - roots[i]), rad[i]) << roots[i];
    EXPECT_LE(rad[i], 1e-6 * std::abs(roots[i])) << roots[i];
  }
}

TEST(Polynomial, ImaginaryAxisEvaluationMatchesComplexHorner) {
  const Polynomial p({3.0, -2.0, 0.5, 7.0, -1.5, 0.25});
  for (double w : {0.0, 0.3, 1.0, 2.5, 40.0})
    EXPECT_TRUE(Close(p.at_jw(w), p(cplx(0.0, w)), 1e-14, 1e-14)) << w;
  EXPECT_EQ(Polynomial().at_jw(2.0), cplx(0.0));
  EXPECT_EQ(Polynomial({4.0}).at_jw(2.0), cplx(4.0));
}

TEST(Polynomial, ZeroRootsAreExact) {
  const Polynomial p = Polynomial({0.0, 0.0, 6.0, 5.0, 1.0});  // s^2 (s+2)(s+3)
  auto r = p.roots();
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(std::count(r.begin(), r.end(), cplx(0.0, 0.0)), 2);
}

// Balancing is a similarity: eigenvalues are unchanged, and a badly scaled matrix
// becomes well scaled.
TEST(Linalg, BalancingPreservesEigenvalues) {
  Eigen::MatrixXd a(3, 3);
  a << 1, 1e8, 0, 1e-8, 2, 1e6, 0, 1e-6, 3;
  Eigen::VectorXd d;
  const Eigen::MatrixXd b = balance(a, &d);
  EXPECT_LT(b.cwiseAbs().maxCoeff(), 10.0);
  // a is diagonally similar to the symmetric [[1,1,0],[1,2,1],[0,1,3]] (a12 a21 = a23 a32 = 1),
  // whose eigenvalues a symmetric solver computes to full accuracy.
  Eigen::Matrix3d sym;
  sym << 1, 1, 0, 1, 2, 1, 0, 1, 3;
  const Eigen::Vector3d ref = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sym).eigenvalues();
  auto ea = eigenvalues_balanced(a);
  for (const auto& x : ea) {
    double best = INFINITY;
    for (int i = 0; i < 3; ++i) best = std::min(best, std::abs(ref(i) - x));
    EXPECT_LT(best, 1e-13);
  }
  const Eigen::MatrixXd bad = Eigen::MatrixXd::Constant(2, 2, std::nan(""));
  EXPECT_THROW(eigenvalues_balanced(bad), NumericalError);
}

TEST(ScalarSolvers, BrentFindsRootAndMaximum) {
  auto f = [](double x) { return std::cos(x) - x; };
  const double r = brent_root(f, 0.0, 1.0, f(0.0), f(1.0));
  EXPECT_NEAR(r, 0.7390851332151607, 1e-15);
  double fm = 0;
  const double xm = brent_maximise([](double x) { return -(x - 2.5) * (x - 2.5) + 1.0; }, 0.0, 4.0, &fm);
  EXPECT_NEAR(xm, 2.5, 1e-7);
  EXPECT_NEAR(fm, 1.0, 1e-14);
}

}  // namespace
}  // namespace rgeso
