// The dob row of `compare --methods` (src/comparison, docs/compare.md) against loops the
// test builds itself: the plant of dob::controllable_form against num/den, and the DOB
// loop (plant, observer (15), nominal control (37), u = u_r - d_hat) assembled here as
// one complex linear system per frequency, from the design's matrices, independently of
// dob::controlled_loop. Its G_d^y and L at the plant input give the row's responses,
// band figures and (through the margins machinery) margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "comparison/comparison.h"
#include "dob/controllers.h"
#include "dob/design.h"
#include "test_util.h"

namespace rgeso {
namespace {

using dob::Matrix;
using Cm = Eigen::MatrixXcd;
using Cv = Eigen::VectorXcd;

double db(double g) { return 20.0 * std::log10(g); }

struct Case {
  const char* name;
  Polynomial num, den;  // ascending
  int q;
  std::vector<double> omega;
  std::vector<std::vector<double>> gamma;  // factors, descending
  double tau;
};

// The VCM of the RGESO paper (58) with y and y' measured, gamma = the RGESO's gains with
// the integrator at -100 (configs/vcm_compare_dob.json).
Case vcm() {
  return {"vcm", Polynomial({2.239e4}), Polynomial({84.9, 131.5, 1.0}), 2, {200, 400, 600},
          {{1, 4478, 447800}, {1, 100}}, 5e-4};
}

// A third-order plant with a zero, 200 (s + 100) / ((s + 20)(s^2 + 30 s + 900)) (relative
// degree 2), y and y' measured, one harmonic at 10 rad/s: the DOB estimates one
// unmeasured direction (w = 1).
Case third_order() {
  const Polynomial den = Polynomial({20, 1}) * Polynomial({900, 30, 1});
  return {"third_order_with_zero", Polynomial({2e4, 200}), den, 2, {10},
          {{1, 60, 1800}, {1, 80, 3200}}, 1e-2};
}

// Issue 27: (s + 3) / ((s + 1)(s + 2)(s + 4)), y and y' measured, one harmonic at
// 10 rad/s, gamma = (s + 10)^4: (17) fixes R at the zero -3 (docs/dob.md); `compare
// --methods rgeso,dob` once ended in exit 3 on it.
Case zero_fixes_r() {
  const Polynomial den = Polynomial({1, 1}) * Polynomial({2, 1}) * Polynomial({4, 1});
  return {"zero_fixes_r", Polynomial({3, 1}), den, 2, {10}, {{1, 10}, {1, 10}, {1, 10}, {1, 10}}, 1e-2};
}

// A fourth-order plant of relative degree 3, 3e5 (s + 40) / ((s + 5)(s^2 + 60 s + 2500)
// (s + 300)), with y and y' measured: C F = 0, so (17b) cannot hold.
Case fourth_order() {
  const Polynomial den = Polynomial({5, 1}) * Polynomial({2500, 60, 1}) * Polynomial({300, 1});
  return {"fourth_order_with_zero", Polynomial({1.2e7, 3e5}), den, 2, {50, 150},
          {{1, 120, 3600}, {1, 80, 1600}, {1, 200}}, 2e-3};
}

comparison::Context context_of(const Case& k) {
  comparison::Context c;
  for (double w : k.omega) c.disturbances.push_back({w, w, w});
  c.spec.band_fraction.assign(k.omega.size(), 0.02);
  c.dob_plant = dob::controllable_form(k.num, k.den, k.q, "measured_derivatives");
  dob::DobOptions o;
  o.omega = k.omega;
  o.tau = k.tau;
  dob::ControllerOptions ctl;
  ctl.characteristic = k.gamma;
  o.controller = ctl;
  c.dob_options = o;
  return c;
}

// The loop at s = j w: unknowns [x (n); x_o (p + w); q; u]. Plant x' = A x + B u + F d,
// observer x_o' = A_o x_o + B_o [u; y] with outputs C_o x_o + D_o [u; y] = [d_hat; eta_hat;
// delta], x_hat = P [y; eta_hat], u = -K x_hat + k0 q - d_hat + v, q' = -y_t. With
// `broken`, u is v alone and the controller's output u_c is returned; otherwise y_t for
// d = 1 (G_d^y).
struct Loop {
  dob::DobDesign d;
  dob::NominalGains g;
  cplx at(double w, bool broken) const {
    const dob::Plant& p = d.plant;
    const int n = p.n(), l = p.l(), no = d.observer.states(), W = d.w, N = n + no + 2;
    const Matrix& Ao = d.observer.A;
    const Matrix Bu = d.observer.B.leftCols(1), By = d.observer.B.rightCols(l);
    const Matrix& Co = d.observer.C;
    const Matrix Du = d.observer.D.leftCols(1), Dy = d.observer.D.rightCols(l);
    const Matrix& P = *d.state_estimate;
    const Matrix Py = P.leftCols(l), Pe = P.rightCols(W);
    const cplx s(0.0, w);
    Cm M = Cm::Zero(N, N);
    Cv rhs = Cv::Zero(N);
    const int ix = 0, io = n, iq = n + no, iu = n + no + 1;
    // s x - A x - B u = F d
    M.block(ix, ix, n, n) = s * Cm::Identity(n, n) - p.A.cast<cplx>();
    M.block(ix, iu, n, 1) = -p.B.cast<cplx>();
    // s x_o - A_o x_o - Bu u - By C x = 0
    M.block(io, io, no, no) = s * Cm::Identity(no, no) - Ao.cast<cplx>();
    M.block(io, iu, no, 1) = -Bu.cast<cplx>();
    M.block(io, ix, no, n) = -(By * p.C).cast<cplx>();
    // s q + y_t = 0
    M(iq, iq) = s;
    M.block(iq, ix, 1, n) = p.C.row(g.tracked_output).cast<cplx>();
    // u_c = -K (Py y + Pe eta_hat) + k0 q - d_hat, eta_hat = C_eta x_o + D_eta [u; y].
    const Matrix Ce = Co.middleRows(1, W), Cd = Co.topRows(1);
    const Matrix De_u = Du.middleRows(1, W), De_y = Dy.middleRows(1, W), Dd_u = Du.topRows(1), Dd_y = Dy.topRows(1);
    const Matrix ux = -g.K * (Py * p.C + Pe * De_y * p.C) - Dd_y * p.C;  // on x
    const Matrix uo = -g.K * Pe * Ce - Cd;                                // on x_o
    const Matrix uu = -g.K * Pe * De_u - Dd_u;                            // on u (observer's u input)
    if (broken) {
      // u = v = 1 given: the last row defines u; u_c is evaluated afterwards.
      M(iu, iu) = 1.0;
      rhs(iu) = 1.0;
    } else {
      // u - (ux x + uo x_o + uu u + k0 q) = 0
      M.block(iu, ix, 1, n) = -ux.cast<cplx>();
      M.block(iu, io, 1, no) = -uo.cast<cplx>();
      M(iu, iq) = -g.k0;
      M(iu, iu) = 1.0 - uu(0, 0);
      rhs.segment(ix, n) = p.F.cast<cplx>();
    }
    const Cv z = M.partialPivLu().solve(rhs);
    if (!broken) return (p.C.row(g.tracked_output).cast<cplx>() * z.segment(ix, n))(0);
    const cplx uc = (ux.cast<cplx>() * z.segment(ix, n))(0) + (uo.cast<cplx>() * z.segment(io, no))(0) +
                    uu(0, 0) * z(iu) + g.k0 * z(iq);
    return -uc;  // L = -u_c / v
  }
};

Loop loop_of(const comparison::Context& c) {
  Loop l{dob::design_dob(*c.dob_plant, *c.dob_options), {}};
  l.g = dob::nominal_gains(l.d.plant, *c.dob_options->controller, l.d.rank_tolerance);
  return l;
}

std::vector<double> log_grid(double lo, double hi, int n) {
  std::vector<double> g;
  g.reserve(n);
  for (int i = 0; i < n; ++i) g.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
  return g;
}

TEST(ControllableForm, IsNumOverDenWithTheMeasuredDerivatives) {
  for (const Case& k : {vcm(), third_order()}) {
    const dob::Plant p = dob::controllable_form(k.num, k.den, k.q, "measured_derivatives");
    ASSERT_EQ(p.l(), k.q) << k.name;
    EXPECT_EQ((p.F - p.B.col(0)).norm(), 0.0);
    for (double w : {0.3, 7.0, 90.0, 2500.0}) {
      const cplx s(0.0, w);
      const Cv x = (s * Cm::Identity(p.n(), p.n()) - p.A.cast<cplx>()).partialPivLu().solve(p.B.cast<cplx>());
      const cplx g = k.num(s) / k.den(s);
      for (int i = 0; i < k.q; ++i)  // row i is y^(i): s^i G(s)
        EXPECT_TRUE(test::Close((p.C.row(i).cast<cplx>() * x)(0), std::pow(s, i) * g, 1e-10))
            << k.name << " row " << i << " at " << w;
    }
  }
  // y'' of the VCM contains u: q = 3 > r = 2 is refused at the key.
  try {
    (void)dob::controllable_form(vcm().num, vcm().den, 3, "measured_derivatives");
    FAIL() << "q = 3 accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "measured_derivatives");
    EXPECT_NE(e.rule().find("relative degree"), std::string::npos) << e.rule();
  }
}

TEST(DobRow, ResponsesAndFiguresAgainstTheLoopBuiltHere) {
  for (const Case& k : {vcm(), third_order(), zero_fixes_r()}) {
    SCOPED_TRACE(k.name);
    const comparison::Context c = context_of(k);
    const std::vector<comparison::Row> rows = comparison::compare(c, {"dob"});
    ASSERT_EQ(rows.size(), 1u);
    const comparison::Row& r = rows[0];
    EXPECT_EQ(r.family, "dob");
    EXPECT_EQ(r.time_domain, "continuous");
    const Loop l = loop_of(c);
    double peak = 0.0;
    for (double w : log_grid(0.5, 5e4, 400)) peak = std::max(peak, std::abs(l.at(w, false)));
    // The responses at arbitrary frequencies: G_d^y (relative, with a floor at its peak)
    // and S = 1 / (1 + L). The realisation (7) of the VCM's p = 7 model with tau = 0.5 ms
    // has entries up to alpha_0 / tau^7 ~ 4e23: two assemblies of the loop agree to
    // about 1e-5 there (relative to G_d^y's peak), not to rounding.
    for (double w : log_grid(0.5, 5e4, 23)) {
      const cplx gdy = l.at(w, false), L = l.at(w, true);
      EXPECT_LE(std::abs(r.input(w) - gdy), 1e-4 * std::abs(gdy) + 1e-6 * peak) << w;
      EXPECT_LE(std::abs(r.output(w) - 1.0 / (1.0 + L)), 1e-5 / std::abs(1.0 + L)) << w;
    }
    // At the harmonics G_d^y vanishes (the internal model: (6) has zeros at +-j w_k):
    // rounding-level values, here and in the row.
    for (std::size_t i = 0; i < k.omega.size(); ++i) {
      EXPECT_LT(std::abs(l.at(k.omega[i], false)), 1e-9 * peak);
      EXPECT_LT(r.input_db[i], db(peak) - 180.0);
      EXPECT_TRUE(test::Close(r.output_db[i], db(std::abs(1.0 / (1.0 + l.at(k.omega[i], true)))), 1e-8, 1e-8));
      // Band worst over w_i (1 -+ 2 %): a dense scan here, the row's refined maximum above it;
      // the row names that band.
      ASSERT_EQ(r.band_fraction.size(), k.omega.size());
      EXPECT_DOUBLE_EQ(r.band_fraction[i], 0.02);
      double band = 0.0;
      for (double w : log_grid(0.98 * k.omega[i], 1.02 * k.omega[i], 801)) band = std::max(band, std::abs(l.at(w, false)));
      EXPECT_GE(r.input_band_db[i], db(band) - 0.01);
      EXPECT_LE(r.input_band_db[i], db(band) + 0.01);
    }
    // Margins: the margins machinery on the L built here, on a grid of its own.
    const Response L = [&l](double w) { return l.at(w, true); };
    const Margins m = compute_margins(L, sample_adaptive(L, log_grid(1e-2, 10 * r.top_frequency, 900)));
    ASSERT_EQ(m.phase_margin_deg.has_value(), r.phase_margin_deg.has_value());
    ASSERT_EQ(m.gain_margin_db.has_value(), r.gain_margin_db.has_value());
    ASSERT_EQ(m.delay_margin_s.has_value(), r.delay_margin_s.has_value());
    if (m.phase_margin_deg) {
      EXPECT_TRUE(test::Close(*r.phase_margin_deg, *m.phase_margin_deg, 1e-6, 1e-6));
    }
    if (m.gain_margin_db) {
      EXPECT_TRUE(test::Close(*r.gain_margin_db, *m.gain_margin_db, 1e-6, 1e-6));
    }
    if (m.delay_margin_s) {
      EXPECT_TRUE(test::Close(*r.delay_margin_s, *m.delay_margin_s, 1e-6, 1e-12));
    }
    // Modulus margin 1 / ||S||_inf against a dense scan (to 1e-5: |S| exceeds 1 by 5e-7
    // near 5.6e6 rad/s on the VCM, beyond the row's grid).
    double smax = 1.0;
    for (double w : log_grid(1e-2, 1e7, 4000)) smax = std::max(smax, 1.0 / std::abs(1.0 + l.at(w, true)));
    EXPECT_TRUE(test::Close(r.modulus_margin, 1.0 / smax, 1e-5));
    // Order: observer (15) p + w states and the integrator of (37).
    EXPECT_EQ(r.controller_order, l.d.model.order + l.d.w + 1);
    if (std::string(k.name) != "vcm") {
      EXPECT_EQ(l.d.w, 1);
    }
    EXPECT_EQ(r.redesign_system_size, 0);
    // Stable: on the nominal plant the poles separate into gamma's roots, eig(R) and the
    // roots of Delta(tau s) (docs/dob.md), all in the left half plane here.
    EXPECT_TRUE(r.stable);
  }
}

TEST(DobRow, PositionOnlyVcmHasNoLowOrderDob) {
  Case k = vcm();
  k.q = 1;
  const comparison::Context c = context_of(k);
  try {
    (void)comparison::compare(c, {"dob"});
    FAIL() << "a DOB for the position-only VCM";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "dob");
    EXPECT_NE(e.rule().find("no low-order DOB of this form exists"), std::string::npos) << e.rule();
  }
}

// Relative degree 3 with y and y' measured and d at the input: C F = 0 while V^T F != 0,
// so (17b) cannot hold. The design must say so (it once built an observer whose loop
// had a pole at +602 rad/s).
TEST(DobRow, FourthOrderWithTwoMeasurementsHasNoLowOrderDob) {
  const comparison::Context c = context_of(fourth_order());
  try {
    (void)comparison::compare(c, {"dob"});
    FAIL() << "a DOB with (17b) failing";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "dob");
    EXPECT_NE(e.rule().find("no low-order DOB of this form exists"), std::string::npos) << e.rule();
  }
}

TEST(DobRow, NeedsItsInputs) {
  comparison::Context c = context_of(vcm());
  c.dob_options->controller.reset();
  try {
    (void)comparison::compare(c, {"dob"});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "dob.controller");
  }
  c.dob_plant.reset();
  try {
    (void)comparison::compare(c, {"dob"});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "methods");
  }
  try {
    (void)comparison::compare(c, {"lqg"});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(e.rule().find("dob"), std::string::npos) << e.rule();  // listed among the known
  }
}

}  // namespace
}  // namespace rgeso
