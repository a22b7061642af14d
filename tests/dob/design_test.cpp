// The low-order DOB design (5)-(17): the printed values of Section 4.1, residuals of
// (17), R Hurwitz, the d -> d_hat transfer of the built observer against (5), the zeros
// of (6), seeded random plants with several harmonics, and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "algebra/errors.h"
#include "dob/design.h"
#include "dob/dob_util.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

using dob::DobDesign;
using dob::DobOptions;

// Section 4.1, (34): A and F as printed, C = [I_2 0]. The printed B is garbled (docs/dob.md);
// none of U, V, Q, R, S depends on B, so any 5 x 3 matrix serves (two are compared below).
dob::Plant section41_plant(const Matrix& B) {
  Matrix A(5, 5);
  A << 0, 0, -0.0034, 0, 0,     //
      0, -0.041, 0.0013, 0, 0,  //
      0, 0, -1.1471, 0, 0,      //
      0, 0, -0.0036, 0, 0,      //
      0, 0.094, 0.0057, 0, -0.051;
  Matrix C = Matrix::Zero(2, 5);
  C(0, 0) = 1;
  C(1, 1) = 1;
  Vector F(5);
  F << 1, -0.132, -7.189, 0, 0;
  return dob::make_plant(form_of(A, B, C, F));
}

Matrix section41_B() {
  Matrix B(5, 3);   // one reading of the printed entries (docs/dob.md)
  B << -1, 0, 0,    //
      0, 0, 0,      //
      0, 0, 0.916,  //
      0, -1, 0,     //
      -0.598, 0, 0;
  return B;
}

DobOptions section41_options() {
  DobOptions o;
  o.omega = {5 * M_PI};  // d = 1 + 5 sin(5 pi t)
  o.tau = 0.01;
  o.alpha = {1, 3, 3};
  return o;
}

// The R the paper prints: (17a), column 3, with Q = [q_1 0]: -R = 1.1471 - (-0.0034) q_1
// ... i.e. R = -(1.1471 + 0.0034 q_1), and (17b) gives q_1 = 7.189 (V^T F = 7.189, C F =
// [1, -0.132], q_2 = 0). R = -1.17154 prints as -1.172.
constexpr double kPaperR = -(1.1471 + 0.0034 * 7.189);

TEST(Section41, PrintedFactorisationAndGains) {
  DobOptions o = section41_options();
  o.R = kPaperR;
  const DobDesign d = dob::design_dob(section41_plant(section41_B()), o);
  ASSERT_EQ(d.w, 1);
  // Section 4.1: U = [0.1364 0.1564]^T, V^T = [0 0 -1 0 0] (half a unit of the last digit).
  EXPECT_NEAR(d.U(0, 0), 0.1364, 5e-5);
  EXPECT_NEAR(d.U(1, 0), 0.1564, 5e-5);
  const double vt[5] = {0, 0, -1, 0, 0};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(d.V(i, 0), vt[i], 1e-12) << i;
  // Q = [7.189 0], S = [0 0], R = -1.172.
  EXPECT_NEAR(d.Q(0, 0), 7.189, 5e-4);
  EXPECT_NEAR(d.Q(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(d.S(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(d.S(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(d.R(0, 0), -1.172, 5e-4);
  EXPECT_TRUE(d.R_target_reached);
  // Remark 3: order 4 against 8 (full order) and 6 (reduced order); w = 1 < n - l = 3.
  EXPECT_EQ(d.order, 4);
  EXPECT_EQ(d.full_order, 8);
  EXPECT_EQ(d.reduced_order, 6);
  EXPECT_TRUE(d.lower_than_reduced);
  EXPECT_TRUE(d.condition_19);
  // (13) holds: U V^T is the factorised matrix.
  EXPECT_LT((d.U * d.V.transpose() - d.factorised).norm(), 1e-14);
}

TEST(Section41, TheDesignDoesNotDependOnB) {
  DobOptions o = section41_options();
  o.R = kPaperR;
  const DobDesign a = dob::design_dob(section41_plant(section41_B()), o);
  const DobDesign b = dob::design_dob(section41_plant(Matrix::Ones(5, 3) * 0.37), o);
  EXPECT_LT((a.U - b.U).norm(), 1e-15);
  EXPECT_LT((a.V - b.V).norm(), 1e-15);
  EXPECT_LT((a.Q - b.Q).norm(), 1e-12);
  EXPECT_LT((a.S - b.S).norm(), 1e-12);
  EXPECT_LT((a.R - b.R).norm(), 1e-12);
}

// The residuals of (17), R Hurwitz, d -> d_hat equal to (5) and u -> d_hat = 0, on a
// frequency grid around the model's frequencies.
void expect_observer_properties(const DobDesign& d, const std::string& what) {
  // Rounding: the residuals are relative to the data's size; 1e-11 leaves room for the
  // conditioning of the least-squares solve of (17).
  EXPECT_LT(d.residual_17a, 1e-11) << what;
  EXPECT_LT(d.residual_17b, 1e-11) << what;
  for (const cplx& e : d.R_eigenvalues) EXPECT_LT(e.real(), 0.0) << what;
  const double w0 = 1.0 / d.model.tau;
  for (int k = -30; k <= 30; ++k) {
    const double w = w0 * std::pow(10.0, k / 10.0);
    const cplx s(0.0, w);
    const cplx built = to_d_hat(d, s), target = d.model.estimate_transfer(s);
    // Both are O(1) near w0; the state-space solve loses digits to the plant's and the
    // filter's conditioning: 1e-7 relative with a floor of 1e-9.
    EXPECT_TRUE(Close(built, target, 1e-7, 1e-9)) << what << " w = " << w;
    for (int j = 0; j < d.plant.m(); ++j) EXPECT_LT(std::abs(to_d_hat(d, s, j)), 1e-7 * (1.0 + std::abs(target))) << what;
  }
}

TEST(Section41, ObserverRealisesFiveWithThePaperRAndTheDefault) {
  DobOptions o = section41_options();
  o.R = kPaperR;
  expect_observer_properties(dob::design_dob(section41_plant(section41_B()), o), "paper R");
  // Default R = -1 / tau = -100: reachable along the one-parameter family of (17).
  const DobDesign d = dob::design_dob(section41_plant(section41_B()), section41_options());
  EXPECT_TRUE(d.R_target_reached);
  EXPECT_NEAR(d.R(0, 0), -100.0, 1e-8);
  expect_observer_properties(d, "default R");
}

TEST(HarmonicModel, ErrorTransferVanishesAtTheModelFrequencies) {
  DobOptions o;
  o.omega = {40 * M_PI, 250.0};
  o.tau = 1e-3;
  const dob::HarmonicModel h = dob::harmonic_model(o);
  EXPECT_EQ(h.order, 5);
  // (6): zeros at 0 and +-j omega_k exactly (D(s) vanishes there).
  EXPECT_EQ(std::abs(h.error_transfer(cplx(0.0, 0.0))), 0.0);
  for (double w : o.omega) {
    EXPECT_LT(std::abs(h.error_transfer(cplx(0.0, w))), 1e-12);
    EXPECT_LT(std::abs(h.error_transfer(cplx(0.0, -w))), 1e-12);
    EXPECT_TRUE(Close(h.estimate_transfer(cplx(0.0, w)), cplx(1.0, 0.0), 1e-12));
  }
  // (7): C_delta (sI - A_delta)^-1 B_delta is (5) (the realisation against the formula).
  for (double w : {1.0, 100.0, 1e3, 1e4}) {
    const cplx s(0.0, w);
    const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(5, 5) - h.A_delta.cast<cplx>();
    const cplx g = (h.C_delta.cast<cplx>() * M.partialPivLu().solve(h.B_delta.cast<cplx>()))(0);
    EXPECT_TRUE(Close(g, h.estimate_transfer(s), 1e-9)) << w;
  }
  // p = 3 is the paper's (7a): B_delta = [a2 / tau, a1 / tau^2 - w^2, a0 / tau^3].
  DobOptions one;
  one.omega = {40 * M_PI};
  one.tau = 1e-3;
  one.alpha = {1, 3, 3};
  const dob::HarmonicModel p3 = dob::harmonic_model(one);
  EXPECT_TRUE(Close(p3.B_delta(0), 3 / 1e-3, 1e-15));
  EXPECT_TRUE(Close(p3.B_delta(1), 3 / 1e-6 - std::pow(40 * M_PI, 2), 1e-15));
  EXPECT_TRUE(Close(p3.B_delta(2), 1 / 1e-9, 1e-15));
  EXPECT_TRUE(Close(p3.A_delta(1, 0), -3 / 1e-6, 1e-15));
}

TEST(Design, RandomPlantsAndSeveralHarmonics) {
  std::mt19937 gen(test_seed(20260214));
  const int count = test_count(40);
  int designed = 0;
  for (int c = 0; c < count; ++c) {
    std::uniform_int_distribution<int> nd(2, 6);
    const int n = nd(gen);
    std::uniform_int_distribution<int> ld(1, n), md(1, 2), hd(0, 3);
    const int l = ld(gen), m = md(gen), harmonics = hd(gen);
    const dob::Plant p = random_plant(gen, n, m, l, 1.0);
    DobOptions o;
    for (int k = 0; k < harmonics; ++k) o.omega.push_back(3.0 * (k + 1) + 0.5 * c);
    o.tau = 0.05;
    const std::string what = "case " + std::to_string(c) + ": n " + std::to_string(n) + " l " + std::to_string(l) +
                             " m " + std::to_string(m) + " N " + std::to_string(harmonics);
    try {
      const DobDesign d = dob::design_dob(p, o);
      ++designed;
      EXPECT_EQ(d.order, 2 * harmonics + 1 + d.w) << what;
      EXPECT_LE(d.w, 2) << what;
      EXPECT_EQ(d.lower_than_reduced, d.w < n - l) << what;
      expect_observer_properties(d, what);
    } catch (const InvalidArgument& e) {
      // Only the documented ways a design can fail to exist.
      const std::string msg = e.what();
      EXPECT_TRUE(msg.find("no low-order DOB") != std::string::npos || msg.find("not Hurwitz") != std::string::npos)
          << what << ": " << msg;
    }
  }
  EXPECT_GE(designed, count / 2);
}

TEST(Design, AllStatesMeasuredGivesOrderP) {
  std::mt19937 gen(test_seed(7));
  const dob::Plant p = random_plant(gen, 3, 1, 3, 2.0);
  DobOptions o;
  o.omega = {10.0, 20.0};
  o.tau = 0.02;
  const DobDesign d = dob::design_dob(p, o);
  EXPECT_EQ(d.w, 0);
  EXPECT_EQ(d.order, 5);
  ASSERT_TRUE(d.state_estimate.has_value());
  expect_observer_properties(d, "l = n");
}

// Issue 27: zero_at_three_plant (dob_util.h). ker C is v = [1, -3, 9], so w = 1 and
// V = v / |v|; (17b) gives Q_2 = V^T F / (C F)_2 = 9 / sqrt(91), and (17a) along v gives
// R = V^T A V - Q C A V = -291/91 + 2 Q_2 / sqrt(91) = -3: the plant's zero, whatever
// the target. The direction of the family of (17) (Q_1 with S) leaves R unchanged; the
// design once inverted that rounding-level dependence (Q, S ~ 1e17, a loop of noise that
// `dob` reported as exit 3).
TEST(Design, RFixedByThePlantZeroIsTakenAsItIs) {
  DobOptions o;
  o.omega = {10.0};
  o.tau = 0.01;
  const DobDesign d = dob::design_dob(zero_at_three_plant(), o);
  ASSERT_EQ(d.w, 1);
  const double r91 = std::sqrt(91.0);
  const double v[3] = {1 / r91, -3 / r91, 9 / r91};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.V(i, 0), v[i], 1e-14) << i;
  EXPECT_TRUE(Close(d.Q(0, 1), 9 / r91, 1e-12));
  EXPECT_TRUE(Close(d.R(0, 0), -3.0, 1e-12));
  EXPECT_FALSE(d.R_target_reached);  // -1 / tau = -100 is not on the family
  // The least-norm member: Q_1 and S of the size of the data, not of 1 / rounding.
  EXPECT_LT(d.Q.norm() + d.S.norm(), 10.0);
  expect_observer_properties(d, "R fixed at the zero");
}

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(BadInput, PlantMatricesNameTheMatrixAndRow) {
  dob::StateSpaceForm f;
  f.A = {{0, 1}, {-2, -3}};
  f.B = {{0}, {1}};
  f.C = {{1, 0}};
  f.F = {0, 1};
  EXPECT_EQ(field_of([&] { dob::make_plant(f); }), "(accepted)");
  auto bad = [&](auto edit) {
    dob::StateSpaceForm g = f;
    edit(g);
    return field_of([&] { dob::make_plant(g); });
  };
  EXPECT_EQ(bad([](auto& g) { g.A[1] = {1}; }), "plant.state_space.A.1");
  EXPECT_EQ(bad([](auto& g) { g.A.push_back({1, 2}); }), "plant.state_space.A");  // 3 x 2
  EXPECT_EQ(bad([](auto& g) { g.A[0][1] = NAN; }), "plant.state_space.A.0.1");
  EXPECT_EQ(bad([](auto& g) { g.B = {{0}}; }), "plant.state_space.B");
  EXPECT_EQ(bad([](auto& g) { g.B = {{0}, {1, 2}}; }), "plant.state_space.B.1");
  EXPECT_EQ(bad([](auto& g) { g.C = {{1, 0, 0}}; }), "plant.state_space.C.0");
  EXPECT_EQ(bad([](auto& g) { g.C = {{1, 0}, {2, 0}}; }), "plant.state_space.C");  // rank 1
  EXPECT_EQ(bad([](auto& g) { g.C = {{1, 0}, {0, 1}, {1, 1}}; }), "plant.state_space.C");
  EXPECT_EQ(bad([](auto& g) { g.F = {0, 0}; }), "plant.state_space.F");
  EXPECT_EQ(bad([](auto& g) { g.F = {1}; }), "plant.state_space.F");
  EXPECT_EQ(bad([](auto& g) { g.F[1] = INFINITY; }), "plant.state_space.F.1");
}

TEST(BadInput, ModelOptions) {
  const dob::Plant p = section41_plant(section41_B());
  DobOptions o = section41_options();
  o.tau = 0.0;
  EXPECT_EQ(field_of([&] { dob::design_dob(p, o); }), "dob.tau");
  o = section41_options();
  o.alpha = {10, 1, 1};  // alpha_2 alpha_1 < alpha_0: not Hurwitz
  EXPECT_EQ(field_of([&] { dob::design_dob(p, o); }), "dob.alpha");
  o.alpha = {1, 3};
  EXPECT_EQ(field_of([&] { dob::design_dob(p, o); }), "dob.alpha");
  o = section41_options();
  o.omega = {-1.0};
  EXPECT_EQ(field_of([&] { dob::design_dob(p, o); }), "dob.omega.0");
  o = section41_options();
  o.R = 1.0;
  EXPECT_EQ(field_of([&] { dob::design_dob(p, o); }), "dob.R");
}

TEST(BadInput, ConditionNineteenFails) {
  // n = 5, one measurement: [V^T; C; C A] has 4 rows in R^5 and misses V^T A.
  std::mt19937 gen(test_seed(11));
  const dob::Plant p = random_plant(gen, 5, 1, 1, 1.0);
  DobOptions o;
  o.omega = {3.0};
  o.tau = 0.1;
  try {
    dob::design_dob(p, o);
    ADD_FAILURE() << "designed";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "dob");
    EXPECT_NE(std::string(e.what()).find("no low-order DOB of this form exists"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rgeso::test
