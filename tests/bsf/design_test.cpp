// The BSF design (bsf/design.h, bsf/analysis.h) against its invariants and independent
// computations: each BSF's gain at w_i is exactly -M_i (prewarped Tustin); the Bezout
// identities hold to rounding (VCM, and seeded random plants of order 14 as in the
// paper's Section VII); the direct and YK designs give one R, S; the system sizes are
// (19), (28); the closed-loop poles are the roots of P_0 P_BSF (an independent singular-
// value test on the state-space closed loop); S_yp, S_up from the RST polynomials equal
// those of a state-space closed loop; and the rules of bad input.
#include "bsf/design.h"
#include "bsf/analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algebra/errors.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso::bsf {
namespace {

using test::Close;

constexpr double kPi = 3.14159265358979323846;

// The VCM (58) at 1 kHz, BSFs at 200, 400, 600 rad/s, H_R1 = 1 - z^-2, 3 extra poles at 0.5.
BsfOptions vcm_options(double fs = 1000.0) {
  BsfOptions o;
  o.sampling_frequency_hz = fs;
  o.frequencies = {200, 400, 600};
  o.highest = {220, 440, 660};
  o.attenuation_db = {60, 40, 30};
  o.zeta_d = 0.05;
  o.extra_poles = {2, 0.5};
  o.hr1 = {1.0, 1.0};  // opens the loop at Nyquist; 1 - z^-2 would clash with the VCM's pole at z = 0.99935
  return o;
}

DiscretePlant vcm_plant(double fs = 1000.0, int delay = 0) {
  return discretise(Polynomial({test::kB0}), Polynomial({test::kP2, test::kP1, 1.0}), 1.0 / fs, delay);
}

// A stable plant of order n with random poles (modulus 0.2..0.97, complex pairs) and a
// random B = b_1 z^-1 + ... + b_n z^-n.
DiscretePlant random_plant(std::mt19937_64& gen, int n, double T) {
  std::uniform_real_distribution<double> mod(0.2, 0.97), ang(0.05, 3.0), coef(-1.0, 1.0);
  std::vector<cplx> poles;
  while (static_cast<int>(poles.size()) + 2 <= n) {
    const cplx p = std::polar(mod(gen), ang(gen));
    poles.push_back(p);
    poles.push_back(std::conj(p));
  }
  if (static_cast<int>(poles.size()) < n) poles.push_back(coef(gen) * 0.9);
  // A(z^-1) = prod (1 - p z^-1): the roots in x = z^-1 are 1 / p.
  std::vector<cplx> xr;
  xr.reserve(poles.size());
  for (const cplx& p : poles) xr.push_back(1.0 / p);
  Polynomial a = Polynomial::from_roots(xr);
  std::vector<double> ac = (a * (1.0 / a[0])).coefficients();
  ac[0] = 1.0;  // exactly monic (the division leaves it an ulp off)
  a = Polynomial(ac);
  std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
  for (int k = 1; k <= n; ++k) b[static_cast<std::size_t>(k)] = coef(gen);
  return discrete_plant(a, Polynomial(b), 0, T);
}

double max_abs(const Polynomial& p) {
  double m = 0.0;
  for (double c : p.coefficients()) m = std::max(m, std::abs(c));
  return m;
}

// A S + z^-d B R - P, relative to the size of its terms.
double identity_error(const Design& d, const RstController& k) {
  const Polynomial lhs = d.plant.a * k.s + d.plant.delayed_b() * k.r;
  const double scale = max_abs(d.plant.a) * max_abs(k.s) + max_abs(d.plant.b) * max_abs(k.r) + max_abs(d.p);
  return max_coefficient_difference(lhs, d.p) / scale;
}

TEST(BandStopFilter, GainAtItsFrequencyIsExactlyMinusM) {
  // Prewarping at w_i makes F_d(e^{j w_i T}) = F(j w_i) = zeta_n / zeta_d = 10^(-M/20).
  for (double T : {1e-3, 1.25e-3, 1e-4})
    for (double w : {50.0, 600.0, 2000.0})
      for (double M : {3.0, 40.0, 60.0, 100.0})
        for (double zd : {0.01, 0.3, 0.9}) {
          if (w * T >= kPi) continue;
          const BandStopFilter f = band_stop_filter(w, M, zd, T);
          EXPECT_DOUBLE_EQ(f.den[0], 1.0);  // P_BSF monic
          // From the factors: exact to rounding (1e-12 dB).
          const double db = 20.0 * std::log10(std::abs(f.num_at(w) / f.den_at(w)));
          EXPECT_NEAR(db, -M, 1e-12) << "T " << T << " w " << w << " M " << M << " zeta_d " << zd;
          // The expanded quadratics (10) agree to their cancellation at the notch: the
          // value is ~zeta_n w T times the coefficients, so the relative error is
          // ~eps (|n0| + |n1| + |n2|) / |S_BSF_i|.
          const cplx x = std::polar(1.0, -w * T);
          auto rel = [](const Polynomial& p, cplx v) {
            return 64 * 2.2e-16 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2])) / std::abs(v);
          };
          EXPECT_TRUE(Close(f.num(x), f.num_at(w), rel(f.num, f.num_at(w)))) << "T " << T << " w " << w << " M " << M;
          EXPECT_TRUE(Close(f.den(x), f.den_at(w), rel(f.den, f.den_at(w)))) << "T " << T << " w " << w << " M " << M;
          EXPECT_TRUE(Close(f.zeta_n, zd * std::pow(10.0, -M / 20.0), 1e-15));
        }
}

TEST(BandStopFilter, UnitGainFarFromItsFrequency) {
  // At z = 1 (w = 0) and z = -1 (Nyquist) the Tustin map sends s to 0 and infinity, where F = 1.
  const BandStopFilter f = band_stop_filter(400.0, 50.0, 0.1, 1e-3);
  EXPECT_TRUE(Close(std::abs(f.num(1.0) / f.den(1.0)), 1.0, 1e-13));
  EXPECT_TRUE(Close(std::abs(f.num(-1.0) / f.den(-1.0)), 1.0, 1e-13));
}

TEST(Design, VcmBezoutIdentitiesHoldToRounding) {
  const Design d = design(vcm_plant(), vcm_options());
  // Normwise backward errors of the three solves, and the identities themselves.
  for (const BezoutSolution* b : {&d.central.bezout, &d.direct.bezout, &d.yk.bezout})
    EXPECT_LT(b->relative_residual, 1e-14);
  EXPECT_LT(identity_error(d, d.direct), 1e-13);
  EXPECT_LT(identity_error(d, d.yk), 1e-13);
  const Polynomial central = d.plant.a * d.central.s0 + d.plant.delayed_b() * d.central.r0;
  EXPECT_LT(max_coefficient_difference(central, d.central.p0) / max_abs(d.central.p0), 1e-13);
  // S monic; the fixed parts are factors: S = H_S1 S_BSF S', R = H_R1 R'.
  EXPECT_TRUE(Close(d.direct.s[0], 1.0, 1e-14));
  EXPECT_TRUE(Close(d.yk.s[0], 1.0, 1e-12));
  EXPECT_NEAR(d.direct.r(-1.0), 0.0, 1e-12 * max_abs(d.direct.r));  // H_R1 = 1 + z^-1: R(-1) = 0
  EXPECT_NEAR(d.yk.r(-1.0), 0.0, 1e-12 * max_abs(d.yk.r));
}

TEST(Design, YkAndDirectGiveOneController) {
  const Design d = design(vcm_plant(), vcm_options());
  const double scale = std::max(max_abs(d.direct.r), max_abs(d.direct.s));
  // Two backward-stable solves of different systems: they agree to rounding times the
  // condition numbers.
  const double cond = 1.0 / std::min(d.direct.bezout.reciprocal_condition, d.yk.bezout.reciprocal_condition);
  EXPECT_LT(d.yk_direct_difference / scale, 1e-14 * cond) << "cond " << cond;
  EXPECT_LT(d.yk_direct_difference / scale, 1e-9);
  EXPECT_EQ(d.direct.r.degree(), d.yk.r.degree());
  EXPECT_EQ(d.yk.q.degree(), 2 * 3 - 1);  // Q of order 2n - 1
}

TEST(Design, SystemSizesAreEquations19And28) {
  const Design d = design(vcm_plant(), vcm_options());
  // VCM by ZOH: nA = 2, B = b1 z^-1 + b2 z^-2 (nB = 2), d = 0; nHR1 = 1, nHS1 = 0; n = 3.
  EXPECT_EQ(d.plant.na(), 2);
  EXPECT_EQ(d.plant.nb(), 2);
  EXPECT_EQ(d.direct.paper_size, 2 + 2 + 0 + 0 + 1 + 2 * 3 - 1);  // (19) = 10
  EXPECT_EQ(d.yk.paper_size, 2 + 0 + 1 + 2 * 3 - 1);              // (28) = 8
  // n_Bez bounds deg P; the system has n_Bez + 1 unknowns.
  EXPECT_EQ(d.direct.bezout.dimension, d.direct.paper_size + 1);
  EXPECT_EQ(d.yk.bezout.dimension, d.yk.paper_size + 1);
  EXPECT_EQ(d.direct.paper_size - d.yk.paper_size, d.plant.na() + 0);  // reduction n_A + n_HS1 (Sec. IV)
  // With two extra samples of delay and H_S1 = 1 - 0.5 z^-1 both grow as the formulas say.
  BsfOptions o = vcm_options();
  o.delay = 2;
  o.hs1 = {1.0, -0.5};
  const Design e = design(vcm_plant(1000.0, 2), o);
  EXPECT_EQ(e.direct.paper_size, 2 + 2 + 2 + 1 + 1 + 6 - 1);
  EXPECT_EQ(e.yk.paper_size, 2 + 2 + 1 + 6 - 1);
  EXPECT_EQ(e.direct.bezout.dimension, e.direct.paper_size + 1);
  EXPECT_LT(identity_error(e, e.direct), 1e-13);
  EXPECT_LT(e.yk_direct_difference / std::max(max_abs(e.direct.s), max_abs(e.direct.r)), 1e-9);
}

TEST(Design, RandomOrder14PlantsAsSectionVII) {
  // Section VII: n_A = n_B = 14, H_R1 = 1 - z^-2, H_S1 = 1, 15 extra poles at 0.42,
  // zeta_d = 0.04, M = 60 dB, f_s = 800 Hz; two and three spikes.
  std::mt19937_64 gen(test::test_seed(1314));
  const int count = test::test_count(6);
  for (int c = 0; c < count; ++c) {
    const DiscretePlant p = random_plant(gen, 14, 1.0 / 800.0);
    BsfOptions o;
    o.sampling_frequency_hz = 800.0;
    o.frequencies = c % 2 ? std::vector<double>{2 * kPi * 63, 2 * kPi * 88}
                          : std::vector<double>{2 * kPi * 60, 2 * kPi * 75, 2 * kPi * 95};
    o.attenuation_db = std::vector<double>(o.frequencies.size(), 60.0);
    o.zeta_d = 0.04;
    o.extra_poles = {15, 0.42};
    o.hr1 = {1.0, 0.0, -1.0};
    const Design d = design(p, o);
    const int n = static_cast<int>(o.frequencies.size());
    EXPECT_EQ(d.direct.paper_size, 14 + 14 + 0 + 0 + 2 + 2 * n - 1) << "case " << c;
    EXPECT_EQ(d.yk.paper_size, 14 + 0 + 2 + 2 * n - 1) << "case " << c;
    EXPECT_LT(d.direct.bezout.relative_residual, 1e-14) << "case " << c;
    EXPECT_LT(d.yk.bezout.relative_residual, 1e-14) << "case " << c;
    EXPECT_LT(identity_error(d, d.direct), 1e-12) << "case " << c;
    EXPECT_LT(identity_error(d, d.yk), 1e-12) << "case " << c;
    // The two routes agree to the conditioning of the Sylvester systems.
    const double scale = std::max(max_abs(d.direct.r), max_abs(d.direct.s));
    const double cond = 1.0 / std::min(d.direct.bezout.reciprocal_condition, d.yk.bezout.reciprocal_condition);
    EXPECT_LT(d.yk_direct_difference / scale, std::max(1e-10, 1e-14 * cond)) << "case " << c << " cond " << cond;
  }
}

// sigma_min(r I - A_cl) / ||A_cl||: zero (to rounding) when r is an eigenvalue, whatever
// its multiplicity (unlike the eigenvalues of a multiple root themselves).
double singularity(const Eigen::MatrixXd& A, cplx r) {
  const Eigen::MatrixXcd M = r * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<cplx>();
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
  return svd.singularValues().minCoeff() / A.norm();
}

TEST(Analysis, ClosedLoopPolesAreTheRootsOfP0PBsf) {
  for (int delay : {0, 3}) {
    BsfOptions o = vcm_options();
    o.delay = delay;
    const Design d = design(vcm_plant(1000.0, delay), o);
    for (const RstController* k : {&d.direct, &d.yk}) {
      const Analysis a = analyse(d, *k);
      EXPECT_LT(a.poles.discrepancy, 1e-8);
      EXPECT_TRUE(a.poles.stable);
      const DiscreteStateSpace cl = closed_loop_state_space(d, *k);
      // Every root of P_0 P_BSF from its factors (plant poles e^{p T}, the extra poles,
      // each BSF pair) is an eigenvalue of the state-space closed loop.
      std::vector<cplx> roots;
      for (double p : {-test::kP1 / 2 + std::sqrt(test::kP1 * test::kP1 / 4 - test::kP2),
                       -test::kP1 / 2 - std::sqrt(test::kP1 * test::kP1 / 4 - test::kP2)})
        roots.push_back(std::exp(p * 1e-3));
      roots.push_back(0.5);  // the extra poles (a double root)
      for (const auto& f : d.filters) {
        // P_BSF_i = 1 + a1 x + a2 x^2: z^2 + a1 z + a2.
        const cplx disc = std::sqrt(cplx(f.den[1] * f.den[1] - 4.0 * f.den[2]));
        roots.push_back((-f.den[1] + disc) / 2.0);
        roots.push_back((-f.den[1] - disc) / 2.0);
      }
      for (const cplx& r : roots) EXPECT_LT(singularity(cl.A, r), 1e-12) << "delay " << delay << " root " << r;
      // And the order: deg P_0 P_BSF = 2 + 2 + 6 = 10 poles away from the origin.
      int away = 0;
      for (const cplx& e : a.poles.eigenvalues) away += std::abs(e) > 1e-3;
      EXPECT_EQ(away, 10);
    }
  }
}

TEST(Analysis, SypFromPolynomialsEqualsStateSpace) {
  std::mt19937_64 gen(test::test_seed(77));
  for (int delay : {0, 2}) {
    BsfOptions o = vcm_options();
    o.delay = delay;
    const Design d = design(vcm_plant(1000.0, delay), o);
    const Responses r = responses(d, d.yk);
    const DiscreteStateSpace cl = closed_loop_state_space(d, d.yk);
    std::uniform_real_distribution<double> u(1.0, kPi * 1000.0 - 1.0);
    std::vector<double> ws{200.0, 400.0, 600.0, 1.0, 3000.0};
    for (int i = 0; i < 40; ++i) ws.push_back(u(gen));
    for (double w : ws) {
      // The state space holds the expanded R and S (companion realisations, an LU of
      // zI - A_cl): at a notch, or near the plant's slow pole z = 0.99935, their values
      // cancel to ~1e-9..1e-7 relative; a wrong formula is off by O(1).
      EXPECT_TRUE(Close(r.syp(w), cl.frequency_response(w, 0, 0), 1e-6, 1e-12)) << "w " << w;
      EXPECT_TRUE(Close(r.sup(w), cl.frequency_response(w, 0, 1), 1e-6, 1e-12)) << "w " << w;
      EXPECT_TRUE(Close(r.syp(w), 1.0 / (1.0 + r.loop(w)), 1e-7, 1e-13)) << "w " << w;
    }
  }
}

TEST(Analysis, AttenuationBandsAndWaterbed) {
  const Design d = design(vcm_plant(), vcm_options());
  const Analysis a = analyse(d, d.direct);
  ASSERT_EQ(a.attenuation.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.attenuation[i].filter_db, a.attenuation[i].target_db, 1e-9);
    // S_yp (17) = S_yp0 H_BSF (S' / S''... ) is not exactly the central one times the
    // filter; it is below the central one by about M_i at w_i.
    EXPECT_LT(a.attenuation[i].value_db, a.attenuation[i].central_db - 0.5 * d.filters[i].attenuation_db);
    // The bands contain their w_i and the filter gives -M_i/2 dB at their edges.
    const Band& b = a.bands[i];
    EXPECT_LT(b.lo, d.filters[i].omega);
    EXPECT_GT(b.hi, d.filters[i].omega);
    for (double e : {b.lo, b.hi})
      EXPECT_NEAR(20 * std::log10(std::abs(d.filters[i].num_at(e) / d.filters[i].den_at(e))),
                  -d.filters[i].attenuation_db / 2, 1e-9);
  }
  // The waterbed peak is the largest |S_yp| outside the bands: no grid point outside exceeds it.
  const Responses r = responses(d, d.direct);
  for (double w : a.grid) {
    bool inside = false;
    for (const Band& b : a.bands) inside = inside || (w > b.lo && w < b.hi);
    if (!inside) {
      EXPECT_LE(std::abs(r.syp(w)), a.max_amplification.gain * (1 + 1e-12)) << w;
    }
  }
  EXPECT_GE(a.max_amplification.gain, 1.0);  // Bode's integral: |S_yp| > 1 somewhere
  EXPECT_TRUE(Close(a.modulus_margin, 1.0 / a.syp_peak.gain, 1e-15));
  // The gain crossings of L lie where |L| = 1.
  for (const auto& c : a.margins.gain_crossings) EXPECT_TRUE(Close(std::abs(r.loop(c.frequency)), 1.0, 1e-8));
}

TEST(Design, BadInputNamesTheField) {
  auto field_of = [](const DiscretePlant& p, const BsfOptions& o) -> std::string {
    try {
      (void)design(p, o);
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return "";
  };
  const DiscretePlant p = vcm_plant();
  BsfOptions o = vcm_options();
  o.attenuation_db = {60, 0, 30};
  EXPECT_EQ(field_of(p, o), "bsf.attenuation_db.1");
  o = vcm_options();
  o.attenuation_db = {60, std::nan(""), 30};
  EXPECT_EQ(field_of(p, o), "bsf.attenuation_db.1");
  for (double z : {0.0, 1.0, -0.1}) {
    o = vcm_options();
    o.zeta_d = z;
    EXPECT_EQ(field_of(p, o), "bsf.zeta_d") << z;
  }
  o = vcm_options();
  o.extra_poles.radius = 1.0;
  EXPECT_EQ(field_of(p, o), "bsf.extra_poles.radius");
  o = vcm_options();
  o.extra_poles.count = 3;  // > nB + d + nHS1 + nHR1 - 1 = 2
  EXPECT_EQ(field_of(p, o), "bsf.extra_poles.count");
  // Nyquist at 100 Hz: pi 100 = 314 rad/s < 660.
  o = vcm_options(100.0);
  EXPECT_EQ(field_of(vcm_plant(100.0), o), "bsf.sampling_frequency_hz");
  // Nyquist exactly at a disturbance's max.
  o = vcm_options(660.0 / kPi);
  EXPECT_EQ(field_of(vcm_plant(660.0 / kPi), o), "bsf.sampling_frequency_hz");
  // An unstable plant (pole at z = 1.2) and an integrator (z = 1).
  for (double pole : {1.2, 1.0}) {
    const DiscretePlant u = discrete_plant(Polynomial({1.0, -pole}), Polynomial({0.0, 1.0}), 0, 1e-3);
    EXPECT_EQ(field_of(u, vcm_options()), "plant.a") << pole;
  }
  // H_R1 = 1 - 0.9 z^-1 shares the root z = 0.9 with A = 1 - 0.9 z^-1.
  const DiscretePlant q = discrete_plant(Polynomial({1.0, -0.9}), Polynomial({0.0, 1.0, 0.5}), 0, 1e-3);
  o = vcm_options();
  o.extra_poles.count = 0;
  o.hr1 = {1.0, -0.9};
  EXPECT_EQ(field_of(q, o), "bsf.hr1");
  o.hr1 = {1.0};
  o.hs1 = {1.0, 0.5};  // B = z^-1 (1 + 0.5 z^-1) has the root z = -0.5
  EXPECT_EQ(field_of(q, o), "bsf.hs1");
  o.hs1 = {2.0};
  EXPECT_EQ(field_of(q, o), "bsf.hs1.0");
  // A biproper continuous plant.
  try {
    (void)discretise(Polynomial({1.0, 1.0}), Polynomial({2.0, 1.0}), 1e-3, 0);
    ADD_FAILURE() << "accepted a biproper plant";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "plant.num");
  }
}

TEST(Design, NonMinimumPhasePlantIsHandled) {
  // B with a zero outside the unit circle (z = -2): no zero is cancelled, so the design
  // places the poles all the same.
  const DiscretePlant p = discrete_plant(Polynomial({1.0, -1.2, 0.5}), Polynomial({0.0, 1.0, 2.0}), 1, 1e-3);
  BsfOptions o = vcm_options();
  o.extra_poles = {2, 0.3};
  const Design d = design(p, o);
  EXPECT_LT(identity_error(d, d.direct), 1e-13);
  EXPECT_LT(d.yk_direct_difference / max_abs(d.direct.s), 1e-10);
  const Analysis a = analyse(d, d.yk);
  EXPECT_TRUE(a.poles.stable);
  EXPECT_LT(a.poles.discrepancy, 1e-8);
}

}  // namespace
}  // namespace rgeso::bsf
