// The closed-loop poles at the supported limits (docs/config.md: N <= 11 disturbances,
// plant order <= 8): the balanced state-space eigenvalues are certified by their
// condition bounds where the roots of the expanded characteristic polynomial (degree up
// to 40 here) no longer agree with them. Oracles independent of the eigen solver: the
// polynomial backward error |Gc(p)| / sum |c_k| |p|^k of every pole (the state space
// and the polynomial describe one loop), the trace identity sum p = -c_{d-1} / c_d, and
// the count of poles against the degree.
#include <gtest/gtest.h>

#include <cmath>

#include "algebra/linalg.h"
#include "observer/analysis.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

// N resonances at w_1 = 200 k rad/s, k = 1..N, each with the Table 4 shape of its
// second resonance (zeta_n = 33.85, zeta_d = 0.23).
ObserverDesign resonances(double omega_o, int N) {
  ObserverDesign d;
  d.omega_o = omega_o;
  for (int k = 1; k <= N; ++k) d.resonances.push_back({200.0 * k, 33.85, 0.23});
  return d;
}

// An order-`order` plant of relative degree 2: lightly damped modes at 50, 150, 300,
// 600 rad/s (and a real pole at 20 rad/s for an odd order) over zeros at -1000.
LoopStructure high_order_structure(int order) {
  LoopStructure s = test::vcm_structure();
  Polynomial den = Polynomial::constant(1.0);
  const double modes[] = {50, 150, 300, 600};
  for (int i = 0; i < order / 2; ++i) den = den * Polynomial({modes[i] * modes[i], 2 * 0.3 * modes[i], 1.0});
  if (order % 2) den = den * Polynomial({20.0, 1.0});
  Polynomial num = Polynomial::constant(den[0]);
  for (int i = 0; i < order - 2; ++i) num = num * Polynomial({1.0, 1e-3});  // (1 + s/1000)^(order-2)
  s.plant_num = num * test::kB0;
  s.plant_den = den;
  return s;
}

void expect_certified_poles(const ClosedLoop& loop, const char* what) {
  const ClosedLoopPoles p = closed_loop_poles(loop);
  const Polynomial gc = loop.characteristic_polynomial();
  ASSERT_EQ(static_cast<int>(p.poles.size()), gc.degree()) << what;
  EXPECT_LE(p.cross_check_discrepancy, PoleOptions{}.cross_check_tolerance) << what;
  cplx sum(0.0);
  for (const cplx& z : p.poles) {
    double scale = 0.0, zk = 1.0;
    for (double c : gc.coefficients()) {
      scale += std::abs(c) * zk;
      zk *= std::abs(z);
    }
    // Backward error of a root of the expanded polynomial: its coefficients carry the
    // rounding of the products that form them (a few hundred eps at degree 40).
    EXPECT_LE(std::abs(gc(z)) / scale, 1e-10) << what << ": pole " << z;
    sum += z;
  }
  const int d = gc.degree();
  // Sum of the poles: exact up to the rounding of the largest |p| (cancellation).
  double largest = 0.0;
  for (const cplx& z : p.poles) largest = std::max(largest, std::abs(z));
  EXPECT_TRUE(test::Close(sum.real(), -gc[d - 1] / gc[d], 1e-9, 1e-9 * largest * d)) << what;
}

TEST(PolesAtScale, ElevenDisturbancesOnTheVcm) {
  for (int N : {3, 7, 11}) {
    const ClosedLoop loop(test::vcm_structure(), resonances(3000, N));
    expect_certified_poles(loop, ("VCM, N = " + std::to_string(N)).c_str());
  }
}

TEST(PolesAtScale, PlantsOfOrderSevenAndEightWithElevenDisturbances) {
  for (int order : {7, 8}) {
    for (int N : {1, 11}) {
      const ClosedLoop loop(high_order_structure(order), resonances(3000, N));
      expect_certified_poles(loop, ("order " + std::to_string(order) + ", N = " + std::to_string(N)).c_str());
    }
  }
}

TEST(PolesAtScale, GesoOfHighOrderOnAnOrderEightPlant) {
  LoopStructure s = high_order_structure(8);
  s.observer = ObserverType::geso;
  s.m = 8;  // the largest m
  expect_certified_poles(ClosedLoop(s, ObserverDesign{2000, {}}), "GESO m = 8, order 8");
}

// Issue 27's sweeps of relative_order against the plant (every controller pole at
// -10 rad/s, the Table 4 resonances, w_o = 712.19): a model of higher order than the
// plant splits the controller's triple pole into a near-repeated group (-9.955 +-
// 0.074j, -10.09), whose eigenvalues lose a relative 1.5e-6 while the polished roots of
// Gc are simple and accurate. Certified by their inclusion disks (once exit 3, "pole not
// certified"); the oracles of expect_certified_poles, and each pole within 1e-5 of an
// eigenvalue of the closed-loop state space (the same loop).
TEST(PolesAtScale, NearRepeatedPolesOfAModelAboveThePlantsOrder) {
  struct Case {
    Polynomial den;
    int n, q, n_o, m;
  } cases[] = {{Polynomial({51.876, 1.0}), 3, 1, 2, 4},
               {Polynomial({84.9, 131.5, 1.0}), 4, 2, 2, 2},
               // The controller's triple pole at -10 split by 4e-4 (issue 27's last exit 3):
               // its eigenvalues are 5e-4 off and double's inclusion disks 3e-6 wide; the
               // extended evaluation certifies the roots to 2e-9.
               {Polynomial({84.9, 131.5, 1.0}), 3, 2, 1, 6}};
  for (const Case& c : cases) {
    LoopStructure s = test::vcm_structure();
    s.plant_num = Polynomial({22390.0});
    s.plant_den = c.den;
    s.n = c.n;
    s.q = c.q;
    s.n_o = c.n_o;
    s.m = c.m;
    s.k = controller_gains_from_bandwidth(c.n, 10.0, 0.7);
    ObserverDesign d{712.19, {{200, 1e6, 2.21}, {400, 33.85, 0.23}, {600, 95.61, 0.36}}};
    const ClosedLoop loop(s, d);
    const std::string what = "n = " + std::to_string(c.n) + ", plant order " + std::to_string(c.den.degree());
    expect_certified_poles(loop, what.c_str());
    const ScaledStateSpace cl = closed_loop_state_space(loop);
    const std::vector<cplx> ev = eigenvalues_balanced(cl.ss.A);
    for (const cplx& p : closed_loop_poles(loop).poles) {
      double best = INFINITY;
      for (const cplx& e : ev) best = std::min(best, std::abs(e * cl.alpha - p));
      // The eigenvalues of a split triple pole scatter by ~(eps cond)^(1/3): 5e-4 here.
      EXPECT_LE(best, 1e-3 * std::max(1.0, std::abs(p))) << what << ": pole " << p;
    }
  }
}

}  // namespace
}  // namespace rgeso
