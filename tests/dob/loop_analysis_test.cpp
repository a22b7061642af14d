// The compensated loop (dob/loop_analysis.h) of a plant whose R (17) fixes at its zero
// (issue 27: once exit 3, "frequency sampling exceeded its budget"): the closed-loop
// poles against the separation polynomial, and L, G_d^y, the margins and the peak of
// G_d^y against the loop closed here in the frequency domain (plant transfers and the
// controller's transfer from y, not dob::controlled_loop's state matrix).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dob/dob_util.h"
#include "dob/loop_analysis.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

using Cm = Eigen::MatrixXcd;
using Cv = Eigen::VectorXcd;

// The loop at s = j w from its parts: plant y = P_u u + P_d d, controller (37) with the
// observer, u = -K x_hat + k_0 q - d_hat, q = -y_t / s (r = 0), written as
// u = G_x X (B_u u + B_y y) + G_y y - (k_0 / s) y_t with X = (s I - A_o)^-1.
struct FrequencyLoop {
  dob::Plant plant;
  dob::NominalGains g;
  dob::ObserverController o;
  struct At {
    cplx loop, gdy;
  };
  At at(double w) const {
    const cplx s(0.0, w);
    const int n = plant.n(), no = o.order();
    const Cv pu = plant.C.cast<cplx>() * (s * Cm::Identity(n, n) - plant.A.cast<cplx>()).partialPivLu().solve(plant.B.col(0).cast<cplx>());
    const Cv pd = plant.C.cast<cplx>() * (s * Cm::Identity(n, n) - plant.A.cast<cplx>()).partialPivLu().solve(plant.F.cast<cplx>());
    const Eigen::RowVectorXcd gx = (-g.K * o.Cx - o.Cd).cast<cplx>(), gy = (-g.K * o.Dx - o.Dd).cast<cplx>();
    const Eigen::PartialPivLU<Cm> X((s * Cm::Identity(no, no) - o.A.cast<cplx>()));
    const cplx on_u = (gx * X.solve(o.Bu.col(0).cast<cplx>()))(0);
    Eigen::RowVectorXcd on_y = gx * X.solve(o.By.cast<cplx>()) + gy;
    on_y(g.tracked_output) -= g.k0 / s;
    // Broken at the plant input (plant and observer driven by v): L = -u_c / v.
    const cplx loop = -(on_u + (on_y * pu)(0));
    // Closed: u = K_y y, K_y = on_y / (1 - on_u); y = (I - P_u K_y)^-1 P_d d.
    const Eigen::RowVectorXcd ky = on_y / (1.0 - on_u);
    const Cm closed = Cm::Identity(plant.l(), plant.l()) - pu * ky;
    const cplx gdy = closed.partialPivLu().solve(pd)(g.tracked_output);
    return {loop, gdy};
  }
};

std::vector<double> log_grid(double lo, double hi, int n) {
  std::vector<double> g;
  g.reserve(n);
  for (int i = 0; i < n; ++i) g.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
  return g;
}

TEST(LoopAnalysis, RFixedAtThePlantZeroGivesASoundLoop) {
  dob::DobOptions o;
  o.omega = {10.0};
  o.tau = 0.01;
  dob::ControllerOptions ctl;
  ctl.characteristic = {{1, 10}, {1, 10}, {1, 10}, {1, 10}};
  const dob::DobDesign d = dob::design_dob(zero_at_three_plant(), o);
  const dob::DobLoopAnalysis a = dob::analyse_dob_loop(d, ctl);
  // Separation on the nominal plant: gamma(s) Delta(tau s) / tau^3 (s - R), R = -3.
  expect_same_polynomial(a.poles, a.gains.gamma * d.model.denominator * Polynomial({3.0, 1.0}), 1e-7);
  EXPECT_TRUE(a.stable);
  EXPECT_TRUE(Close(a.spectral_abscissa, -3.0, 1e-6));
  const FrequencyLoop f{d.plant, a.gains, dob::prop_observer(d)};
  double peak = 0.0;
  for (double w : log_grid(1e-2, 1e5, 3000)) peak = std::max(peak, std::abs(f.at(w).gdy));
  for (double w : log_grid(1e-2, 1e5, 29)) {
    const FrequencyLoop::At x = f.at(w);
    EXPECT_TRUE(Close(a.loop(w), x.loop, 1e-8, 1e-12)) << w;
    EXPECT_TRUE(Close(a.gdy(w), x.gdy, 1e-8, 1e-10 * peak)) << w;
  }
  // The internal model: G_d^y vanishes at DC and at omega.
  EXPECT_LT(a.gdy_at_harmonics[0], 1e-9 * peak);
  EXPECT_LT(a.gdy_dc, 1e-9 * peak);
  // Its peak: the analysis' refined maximum at or above a dense scan, and close to it.
  EXPECT_GE(a.gdy_peak.gain, peak * (1 - 1e-9));
  EXPECT_LE(a.gdy_peak.gain, peak * (1 + 1e-3));
  // Margins: the margins machinery on the L closed here, on a grid of its own.
  const Response L = [&f](double w) { return f.at(w).loop; };
  const Margins m = compute_margins(L, sample_adaptive(L, log_grid(1e-3, 1e6, 1200)));
  ASSERT_TRUE(m.phase_margin_deg && a.margins.phase_margin_deg);
  EXPECT_TRUE(Close(*a.margins.phase_margin_deg, *m.phase_margin_deg, 1e-6, 1e-6));
  EXPECT_TRUE(Close(*a.margins.crossover_frequency, *m.crossover_frequency, 1e-6));
  ASSERT_EQ(a.margins.gain_margin_db.has_value(), m.gain_margin_db.has_value());
  if (m.gain_margin_db) {
    EXPECT_TRUE(Close(*a.margins.gain_margin_db, *m.gain_margin_db, 1e-6, 1e-6));
  }
  ASSERT_TRUE(m.delay_margin_s && a.margins.delay_margin_s);
  EXPECT_TRUE(Close(*a.margins.delay_margin_s, *m.delay_margin_s, 1e-6));
  for (const auto& c : a.margins.gain_crossings) EXPECT_TRUE(Close(std::abs(a.loop(c.frequency)), 1.0, 1e-8));
}

}  // namespace
}  // namespace rgeso::test
