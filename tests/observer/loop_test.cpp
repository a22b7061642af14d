// The structured closed loop against closed forms printed in the paper and against
// independent constructions (state space from the Theorem 1 realisation).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algebra/errors.h"
#include "algebra/linalg.h"
#include "lti/state_space.h"
#include "observer/analysis.h"
#include "observer/loop.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

using test::Close;
using test::kB0;
using test::kP1;
using test::kP2;

// (61): Gc = Rd C1 + Rn C2 with C1 = s^3 + (w_o + k2 + p1) s^2 + (w_o k2 + k1 + p2) s + w_o k1,
// C2 = s^2 + k2 s + k1 (the paper's p0 read as p2, docs/paper-notes.md section 2); ours is b0 times it.
TEST(VcmModel, CharacteristicPolynomialIsPaperEq61) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  const double wo = 712.19, k1 = 20 * kB0, k2 = 0.2 * kB0;
  const Polynomial c1({wo * k1, wo * k2 + k1 + kP2, wo + k2 + kP1, 1.0});
  const Polynomial c2({k1, k2, 1.0});
  const Polynomial expected = (loop.rd_polynomial() * c1 + loop.rn_polynomial() * c2) * kB0;
  const Polynomial got = loop.characteristic_polynomial();
  ASSERT_EQ(got.degree(), 9);
  for (int k = 0; k <= 9; ++k) EXPECT_TRUE(Close(got[k], expected[k], 1e-13)) << "coefficient of s^" << k;
}

// G_d^y = b0 s Rd / Gc(s) (docs/paper-notes.md section 2, from (51) and (61)), evaluated here from
// the expanded paper form at frequencies away from the resonances where Horner is accurate.
TEST(VcmModel, GdyMatchesPaperClosedForm) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  const Polynomial rd = loop.rd_polynomial();
  const Polynomial gc = loop.characteristic_polynomial();
  for (double w : {1.0, 10.0, 50.0, 150.0, 300.0, 500.0, 918.0, 3000.0, 1e4}) {
    const cplx s(0.0, w);
    const cplx expected = kB0 * s * rd(s) / (gc(s) / kB0);  // our Gc is b0 times (61)
    EXPECT_TRUE(Close(loop.gdy(w), expected, 1e-9)) << "w = " << w;
  }
}

// (64): F_i of the GESO_i closed loops (Section 6.3), each printed in closed form.
TEST(VcmModel, GesoDisturbanceResponsesMatchEq64) {
  const double k1 = 20 * kB0, k2 = 0.2 * kB0, p1 = kP1, p2 = kP2, b0 = kB0;
  const double wo = 3000.0;
  for (double w : {5.0, 200.0, 660.0, 2500.0, 4e4}) {
    const cplx s(0.0, w);
    const cplx F1 = b0 * s / (s * s * s + (p1 + k2 + wo) * s * s + (p2 + k1 + k2 * wo) * s + k1 * wo);
    const cplx F2 = (b0 * s * s + 2 * b0 * wo * s) /
                    (std::pow(s, 4) + (p1 + k2 + 2 * wo) * std::pow(s, 3) +
                     (p2 + k1 + 2 * p1 * wo + 2 * k2 * wo + wo * wo) * s * s + (2 * p2 * wo + 2 * k1 * wo + k2 * wo * wo) * s +
                     k1 * wo * wo);
    const cplx F3 = (b0 * std::pow(s, 3) + 3 * b0 * wo * s * s) /
                    (std::pow(s, 5) + (p1 + k2 + 3 * wo) * std::pow(s, 4) +
                     (p2 + k1 + 3 * p1 * wo + 3 * k2 * wo + 3 * wo * wo) * std::pow(s, 3) +
                     (3 * p2 * wo + 3 * k1 * wo + 3 * k2 * wo * wo + wo * wo * wo) * s * s +
                     (k2 * std::pow(wo, 3) + 3 * k1 * wo * wo) * s + k1 * std::pow(wo, 3));
    const cplx F4 = (b0 * std::pow(s, 4) + 4 * b0 * wo * std::pow(s, 3)) /
                    (std::pow(s, 6) + (p1 + k2 + 4 * wo) * std::pow(s, 5) +
                     (p2 + k1 + 4 * p1 * wo + 4 * k2 * wo + 6 * wo * wo) * std::pow(s, 4) +
                     (4 * p2 * wo + 4 * k1 * wo + 6 * k2 * wo * wo + 4 * std::pow(wo, 3)) * std::pow(s, 3) +
                     (std::pow(wo, 4) + 4 * k2 * std::pow(wo, 3) + 6 * k1 * wo * wo) * s * s +
                     (k2 * std::pow(wo, 4) + 4 * k1 * std::pow(wo, 3)) * s + k1 * std::pow(wo, 4));
    ObserverDesign d;
    d.omega_o = wo;
    const int no[] = {0, 1, 1, 1}, m[] = {1, 1, 2, 3};
    const cplx F[] = {F1, F2, F3, F4};
    for (int i = 0; i < 4; ++i) {
      const ClosedLoop loop(test::vcm_structure(ObserverType::geso, no[i], m[i]), d);
      EXPECT_TRUE(Close(loop.gdy(w), F[i], 1e-8)) << "GESO_" << i + 1 << " at w = " << w;
    }
  }
}

// (62): the f -> f_hat filters of GESO_1..4.
TEST(VcmModel, GesoFiltersMatchEq62) {
  const double wo = 1234.5;
  ObserverDesign d;
  d.omega_o = wo;
  const int no[] = {0, 1, 1, 1}, m[] = {1, 1, 2, 3};
  for (double w : {10.0, 1000.0, 1e5}) {
    const cplx s(0.0, w), a = s + wo;
    const cplx G[] = {wo / a, wo * wo / (a * a), (3 * wo * wo * s + std::pow(wo, 3)) / std::pow(a, 3),
                      (6 * wo * wo * s * s + 4 * std::pow(wo, 3) * s + std::pow(wo, 4)) / std::pow(a, 4)};
    for (int i = 0; i < 4; ++i) {
      const ClosedLoop loop(test::vcm_structure(ObserverType::geso, no[i], m[i]), d);
      EXPECT_TRUE(Close(loop.q_filter(w), G[i], 1e-12)) << "GESO_" << i + 1;
    }
  }
}

// (60): the VCM RGESO filter (w_o + R) / ((s + w_o) + R); at each w_i it is 1 to within
// 1 / k_ir (8).
TEST(VcmModel, RgesoFilterIsEq60AndUnityAtResonance) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  for (double w : {20.0, 200.0, 333.0, 600.0, 5000.0}) {
    const cplx s(0.0, w);
    const cplx R = loop.resonant(s);
    EXPECT_TRUE(Close(loop.q_filter(w), (712.19 + R) / (s + 712.19 + R), 1e-12));
  }
  for (const auto& r : loop.design().resonances)
    EXPECT_LT(std::abs(loop.q_filter(r.omega) - 1.0), 2.0 * r.omega / (r.zeta_n / r.zeta_d)) << r.omega;
}

// Invariant: every closed-loop pole is a root of Gc, relative to the size of its terms.
TEST(VcmModel, PolesAreRootsOfCharacteristic) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  const ClosedLoopPoles p = closed_loop_poles(loop);
  ASSERT_EQ(p.poles.size(), 9u);
  const Polynomial gc = loop.characteristic_polynomial();
  for (const cplx& x : p.poles) {
    double scale = 0.0;
    for (int k = 0; k <= gc.degree(); ++k) scale += std::abs(gc[k]) * std::pow(std::abs(x), k);
    EXPECT_LT(std::abs(loop.characteristic(x)) / scale, 1e-12) << x;
  }
  EXPECT_TRUE(p.stable);
  EXPECT_NEAR(p.spectral_abscissa, -17.85, 0.01);  // docs/paper-notes.md section 3: slowest near -17.9
}

// Structural invariants: 1 + L = Gc / (b0 s^m Rd Pa Dp) so G_d^y = Gp / (1 + L), and
// G_n^u = -C_F / (1 + L), G_r^y = C_R Gp / (1 + L) with C_R = K / (b0 (1 - Q)) for q = n.
TEST(VcmModel, ResponsesAreConsistentWithTheLoop) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  for (double w : {3.0, 199.0, 200.0, 401.0, 918.0, 5080.0, 2e5}) {
    const cplx s(0.0, w);
    const cplx gp = kB0 / (s * s + kP1 * s + kP2);
    const cplx L = loop.loop(w);
    EXPECT_TRUE(Close(loop.gdy(w), gp / (1.0 + L), 1e-8)) << w;
    EXPECT_TRUE(Close(loop.gnu(w), -loop.controller(w) / (1.0 + L), 1e-8)) << w;
    EXPECT_TRUE(Close(L, loop.controller(w) * gp, 1e-12)) << w;
  }
}

// Exact gradient of ln|G_d^y| against central differences in every variable.
TEST(VcmModel, GradientOfLogGdyMatchesFiniteDifferences) {
  const auto st = test::vcm_structure();
  const ObserverDesign d0 = test::table4_design();
  for (double w : {200.0, 204.0, 392.0, 612.0, 918.0, 3000.0}) {
    std::vector<double> g;
    ClosedLoop(st, d0).log_abs_gdy(w, &g);
    ASSERT_EQ(g.size(), 7u);
    for (std::size_t v = 0; v < 7; ++v) {
      auto eval = [&](double factor) {
        ObserverDesign d = d0;
        double* x = v == 0 ? &d.omega_o : (v < 4 ? &d.resonances[v - 1].zeta_n : &d.resonances[v - 4].zeta_d);
        *x *= factor;
        return ClosedLoop(st, d).log_abs_gdy(w);
      };
      const double x0 = v == 0 ? d0.omega_o : (v < 4 ? d0.resonances[v - 1].zeta_n : d0.resonances[v - 4].zeta_d);
      const double h = 1e-6;
      const double f0 = eval(1.0);
      const double fd = (eval(1 + h) - eval(1 - h)) / (2 * h * x0);
      // Floor: the round-off of the difference quotient, 100 eps |f| / (h x0).
      EXPECT_TRUE(Close(g[v], fd, 1e-5, 100 * 2.2e-16 * std::abs(f0) / (h * x0))) << "variable " << v << " at w = " << w;
    }
  }
}

// q = 1 (only y measured), full-order observer n_o = n: the transfer-function closed loop
// must have the poles of a state-space loop assembled from the Theorem 1 realisation
// (11)-(12) of the RGESO, a plant realisation and the control law (19). The realisation
// is built here independently of the library's Gc = Rd Cd + Rn Cn.
TEST(QEquals1, StateSpaceFromTheorem1HasTheSamePoles) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 12; ++trial) {
    // Even trials: the paper's (48)-(50), every x_hat_i from (12). Odd: x_hat_1 = y measured.
    const StateFeedback fb = trial % 2 ? StateFeedback::measured : StateFeedback::observer;
    std::uniform_real_distribution<double> U(0.5, 2.0);
    LoopStructure st;
    const double b0 = 50.0 * U(rng);
    st.plant_num = Polynomial({b0 * U(rng)});
    st.plant_den = Polynomial({2.0 * U(rng), 3.0 * U(rng), 1.0});
    st.b0 = b0;
    st.n = 2;
    st.q = 1;
    const double wc = 10.0 * U(rng);
    st.k = {wc * wc, 1.4 * wc};
    st.observer = ObserverType::rgeso;
    st.n_o = 2;
    st.m = 1 + (trial / 2) % 2;
    st.feedback = fb;
    ObserverDesign d;
    d.omega_o = 80.0 * U(rng);
    d.resonances = {{30.0 * U(rng), 40.0 * U(rng), 0.5 * U(rng)}};
    if (trial >= 6) d.resonances.push_back({120.0 * U(rng), 60.0 * U(rng), 1.0 * U(rng)});
    const ClosedLoop loop(st, d);

    const int n = st.n, m = st.m, M = n + m;
    std::vector<double> l(M + 1);
    for (int k = 1; k <= M; ++k) l[k] = std::tgamma(M + 1) / (std::tgamma(k + 1) * std::tgamma(M - k + 1)) * std::pow(d.omega_o, k);
    Polynomial DL = Polynomial::monomial(M), NL;
    for (int k = 1; k <= M; ++k) DL += Polynomial::monomial(M - k, l[k]);
    for (int j = n + 1; j <= M; ++j) NL += Polynomial::monomial(M - j, l[j]);
    Polynomial Rd = Polynomial::constant(1.0), Rn = Polynomial::constant(1.0);
    for (const auto& r : d.resonances) {
      Rd = Rd * Polynomial({r.omega * r.omega, r.zeta_d, 1.0});
      Rn = Rn * Polynomial({r.omega * r.omega, r.zeta_n, 1.0});
    }
    // (15)-(16): f_hat = Nq/Dq (s^n y - b0 u), Nq = N_L Rd + Rn, Dq = D_L Rd + Rn.
    const Polynomial Nq = NL * Rd + Rn, Dq = DL * Rd + Rn;
    const StateSpace Z = observable_canonical({Nq.shifted_up(n), Nq * (-b0)}, Dq);  // (11): inputs y, u
    const StateSpace P = controllable_canonical(st.plant_num, st.plant_den);
    // States: plant x (2), observer Z (M + 2N), X_M (n) of (12).
    const int nz = Z.states(), np = P.states(), N = np + nz + n;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
    // u = (-k1 xh1 - k2 xh2 - f_hat) / b0 with f_hat = C_z Z.
    Eigen::RowVectorXd u = Eigen::RowVectorXd::Zero(N);
    u.segment(np, nz) = -Z.C / b0;
    Eigen::RowVectorXd y = Eigen::RowVectorXd::Zero(N);
    y.head(np) = P.C;
    for (int i = 0; i < n; ++i) u(np + nz + i) = -st.k[i] / b0;
    if (fb == StateFeedback::measured) {  // x_hat_1 = y (q = 1)
      u(np + nz) = 0.0;
      u -= st.k[0] / b0 * y;
    }
    A.block(0, 0, np, N) = P.B * u;
    A.block(0, 0, np, np) += P.A;
    A.block(np, 0, nz, N) = Z.B.col(0) * y + Z.B.col(1) * u;
    A.block(np, np, nz, nz) += Z.A;
    // (12): xh' = A_M xh + B_1M u + B_2M f_hat + L_M (y - xh1).
    for (int i = 0; i < n; ++i) {
      const int r = np + nz + i;
      if (i + 1 < n) A(r, r + 1) += 1.0;
      else {
        A.row(r) += b0 * u;
        A.block(r, np, 1, nz) += Z.C;
      }
      A.row(r) += l[i + 1] * y;
      A(r, np + nz) -= l[i + 1];
    }
    std::vector<cplx> ss = eigenvalues_balanced(A);
    const ClosedLoopPoles tf = closed_loop_poles(loop);
    ASSERT_EQ(ss.size(), tf.poles.size() + n) << "X_M adds n states whose modes are (s^n + l_1 s^(n-1) + ... )";
    // The extra n modes of the full realisation are those of s^n + l_1 s^(n-1) + ... + l_n
    // (17): remove them, then every remaining eigenvalue must be a closed-loop pole.
    std::vector<cplx> extra = Polynomial([&] {
      std::vector<double> c(n + 1);
      c[n] = 1.0;
      for (int k = 1; k <= n; ++k) c[n - k] = l[k];
      return c;
    }()).roots();
    std::vector<cplx> all = tf.poles;
    all.insert(all.end(), extra.begin(), extra.end());
    std::vector<bool> used(all.size(), false);
    for (const cplx& e : ss) {
      double best = INFINITY;
      std::size_t bi = 0;
      for (std::size_t j = 0; j < all.size(); ++j)
        if (!used[j] && std::abs(all[j] - e) < best) {
          best = std::abs(all[j] - e);
          bi = j;
        }
      used[bi] = true;
      EXPECT_LT(best, 1e-6 * std::max(1.0, std::abs(e))) << "trial " << trial << " eigenvalue " << e;
    }
  }
}

// With a fast observer (GESO_1, w_o = 5e5) the 2-DOF loop decouples (Section 6.3):
// G_r^y -> (k2 s + k1)/(s^2 + k2 s + k1) with the reference derivatives of (50), and
// -> k1/(s^2 + k2 s + k1), the desired loop (47), with the position reference only.
TEST(VcmModel, ReferenceResponseDecouplesToEq47) {
  const double k1 = 20 * kB0, k2 = 0.2 * kB0;
  ObserverDesign d;
  d.omega_o = 5e5;
  for (ReferencePath ref : {ReferencePath::derivatives, ReferencePath::position}) {
    LoopStructure st = test::vcm_structure(ObserverType::geso, 0, 1);
    st.reference = ref;
    const ClosedLoop loop(st, d);
    for (double w : {1.0, 30.0, 100.0, 300.0, 1000.0}) {
      const cplx s(0.0, w);
      const cplx num = ref == ReferencePath::derivatives ? k2 * s + k1 : cplx(k1);
      EXPECT_TRUE(Close(loop.gry(w), num / (s * s + k2 * s + k1), 2e-3)) << to_string(ref) << " w = " << w;
    }
  }
}

TEST(LoopStructure, RejectsImpossibleObserverOrders) {
  LoopStructure s = test::vcm_structure();
  s.q = 1;
  s.n_o = 0;  // needs n - q = 1 <= n_o
  EXPECT_THROW(s.validate(), InvalidArgument);
  s.n_o = 3;  // > n
  EXPECT_THROW(s.validate(), InvalidArgument);
  s.n_o = 1;
  EXPECT_NO_THROW(s.validate());
}

}  // namespace
}  // namespace rgeso
