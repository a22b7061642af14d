// The discrete controller: its resonant sections against the general discretisations of
// lti (closed forms checked against independent code), prewarping, the delta form, the
// assembled state space against the block form, and convergence to the continuous
// controller C_F of (50) as T -> 0.
#include "implementation/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "implementation/loops.h"
#include "implementation/sampled_data.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso::implementation {
namespace {

using Method = DiscretisationMethod;
using test::Close;
constexpr double kPi = 3.14159265358979323846;

cplx section_response(const Section& s, double w, double T) {
  const cplx x = std::polar(1.0, -w * T);
  return (s.b0 + x * (s.b1 + x * s.b2)) / (1.0 + x * (s.a1 + x * s.a2));
}

// lti's tustin() and zoh() of transfer functions are independent implementations (the
// bilinear substitution, the exact pole map with a DFT numerator): the closed forms of
// resonant_section must give the same coefficients.
TEST(ResonantSection, ClosedFormsEqualGeneralDiscretisations) {
  const double T = 1.0 / 5000;
  for (const Resonance& r : {Resonance{400, 33.85, 0.23}, Resonance{600, 95.61, 0.36}, Resonance{200, 1e6, 2.21},
                             Resonance{300, 10.0, 900.0} /* overdamped */}) {
    const Polynomial num({r.omega * r.omega, r.zeta_n, 1.0}), den({r.omega * r.omega, r.zeta_d, 1.0});
    const DiscreteTransferFunction tu = tustin(num, den, T, r.omega);
    const Section st = resonant_section(Method::tustin, T, r);
    const DiscreteTransferFunction zo = zoh(num, den, T);
    const Section sz = resonant_section(Method::zoh, T, r);
    // Coefficients of size <= ~2 (b's up to zeta_n / zeta_d): relative 1e-12 with an absolute floor.
    const double scale = std::max(1.0, r.zeta_n / r.zeta_d);
    EXPECT_TRUE(Close(st.b0, tu.num[0], 1e-12, 1e-13 * scale));
    EXPECT_TRUE(Close(st.b1, tu.num[1], 1e-12, 1e-13 * scale));
    EXPECT_TRUE(Close(st.b2, tu.num[2], 1e-12, 1e-13 * scale));
    EXPECT_TRUE(Close(st.a1, tu.den[1], 1e-12, 1e-13));
    EXPECT_TRUE(Close(st.a2, tu.den[2], 1e-12, 1e-13));
    // The ZOH numerator comes from a DFT of responses: 1e-10 relative to the scale.
    EXPECT_TRUE(Close(sz.b0, zo.num[0], 1e-10, 1e-10 * scale));
    EXPECT_TRUE(Close(sz.b1, zo.num[1], 1e-10, 1e-10 * scale));
    EXPECT_TRUE(Close(sz.b2, zo.num[2], 1e-10, 1e-10 * scale));
    EXPECT_TRUE(Close(sz.a1, zo.den[1], 1e-12, 1e-13));
    EXPECT_TRUE(Close(sz.a2, zo.den[2], 1e-12, 1e-13));
  }
}

// Prewarping at w_i: R_i,d(e^{j w_i T}) = R_i(j w_i) = zeta_n / zeta_d, and |R_i,d| is
// extremal exactly at w_i (the notch of G_d^y and the peak of R stay there), at every
// sampling rate, even at w_i T = 2 (Nyquist just above).
TEST(ResonantSection, PrewarpingKeepsTheResonanceAtItsFrequency) {
  for (double fs : {200.0, 1617.0, 5000.0, 20000.0}) {
    const double T = 1.0 / fs;
    for (const Resonance& r : {Resonance{400, 33.85, 0.23}, Resonance{200, 1e6, 2.21}, Resonance{300, 0.5, 20.0}}) {
      if (r.omega * T >= 2.0) continue;
      const Section s = resonant_section(Method::tustin, T, r);
      const cplx at = section_response(s, r.omega, T);
      EXPECT_TRUE(Close(at, cplx(r.zeta_n / r.zeta_d, 0.0), 1e-9)) << "fs " << fs << " w " << r.omega;
      const double g = std::abs(at);
      const double up = std::abs(section_response(s, r.omega * (1 + 1e-4), T));
      const double down = std::abs(section_response(s, r.omega * (1 - 1e-4), T));
      if (r.zeta_n > r.zeta_d) {
        EXPECT_LT(up, g);
        EXPECT_LT(down, g);
      } else {
        EXPECT_GT(up, g);
        EXPECT_GT(down, g);
      }
      // Without prewarping (c = 2 / T) the value at w_i is off: the warp is real.
      const DiscreteTransferFunction plain =
          tustin(Polynomial({r.omega * r.omega, r.zeta_n, 1.0}), Polynomial({r.omega * r.omega, r.zeta_d, 1.0}), T);
      if (fs <= 5000 && r.zeta_d < 1) {
        EXPECT_GT(std::abs(plain.frequency_response(r.omega) - at), 1e-3 * g);
      }
    }
  }
}

// The delta form equals (2 + a1) / T etc. where the direct subtraction still has digits,
// and is the closed form itself where it has not.
TEST(ResonantSection, DeltaFormMatchesDirectForm) {
  const double T = 1.0 / 2000;
  for (Method m : {Method::tustin, Method::zoh})
    for (const Resonance& r : {Resonance{400, 33.85, 0.23}, Resonance{300, 10.0, 900.0}}) {
      const Section s = resonant_section(m, T, r);
      const DeltaSection d = resonant_delta_section(m, T, r);
      // (2 + a1) loses log10(1 / (wT)^2) ~ 1.4 digits here: 1e-12 relative.
      EXPECT_TRUE(Close(d.d1, (2 + s.a1) / T, 1e-11));
      EXPECT_TRUE(Close(d.d2, (1 + s.a1 + s.a2) / (T * T), 1e-11));
      EXPECT_TRUE(Close(d.g0, s.b0, 1e-14));
      EXPECT_TRUE(Close(d.g1, (2 * s.b0 + s.b1) / T, 1e-11, 1e-9 * d.d1));
      EXPECT_TRUE(Close(d.g2, (s.b0 + s.b1 + s.b2) / (T * T), 1e-11, 1e-9 * d.d2));
    }
}

struct Case {
  const char* name;
  ClosedLoop loop;
};

std::vector<Case> cases() {
  return {{"vcm", test::vcm_loop()},
          {"n3_observer", test::third_order_loop()},
          {"n3_measured_position", test::third_order_loop(StateFeedback::measured, ReferencePath::position)},
          {"n2_reduced", test::reduced_observer_loop()}};
}

// The assembled state space (what report.json and the test vectors use) and the blocks
// (what the C code runs, and the frequency responses of the analysis) are one system.
TEST(DiscreteController, AssembledStateSpaceEqualsBlockResponse) {
  for (const Case& c : cases())
    for (Method m : {Method::tustin, Method::zoh})
      for (int K : {0, 1, 2})
        for (double f : {0.0, 0.3})
          for (Compensation comp : {Compensation::none, Compensation::predictor}) {
            const DiscreteController d = discretise(c.loop, 1.0 / 5000, m, K, comp, f);
            for (double w : {1.0, 37.0, 199.0, 400.0, 1234.0, 9000.0, 15000.0}) {
              const cplx z = std::polar(1.0, w * d.sample_time);
              const std::vector<cplx> blocks = controller_response(d, z);
              for (int j = 0; j <= d.q; ++j) {
                const cplx ss = d.assembled.transfer(z, j);
                // Lightly damped sections put poles within ~1e-5 of |z| = 1: 1e-8 relative.
                EXPECT_TRUE(Close(ss, blocks[static_cast<std::size_t>(j)], 1e-8))
                    << c.name << " " << to_string(m) << " K " << K << " f " << f << " " << to_string(comp) << " w " << w
                    << " input " << j;
              }
            }
          }
}

// As T -> 0 the discrete controller tends to the continuous one: sum_j C_j(z) (j w)^j =
// -C_F(j w) (u = -C_F y with s^j y = y^(j)), errors O((w T)^2) for Tustin, O(w T) for ZOH.
TEST(DiscreteController, TendsToTheContinuousControllerAsTGoesToZero) {
  for (const Case& c : cases())
    for (Method m : {Method::tustin, Method::zoh}) {
      const double fs = 2e6;
      const DiscreteController d = discretise(c.loop, 1.0 / fs, m, 0);
      for (double w : {3.0, 50.0, 300.0, 2000.0}) {
        const std::vector<cplx> C = controller_response(d, std::polar(1.0, w / fs));
        cplx sum = 0.0, jw = 1.0;
        for (int j = 0; j < d.q; ++j, jw *= cplx(0.0, w)) sum += C[static_cast<std::size_t>(1 + j)] * jw;
        const double tol = m == Method::tustin ? 1e-5 : 5e-3;
        EXPECT_TRUE(Close(sum, -c.loop.controller(w), tol)) << c.name << " " << to_string(m) << " w " << w;
      }
    }
}

// The f_hat output (what the ANF consumes) is the observer's estimate (13)-(14):
// f_hat = Q (s^n y - b0 u) with u = -C_F y, so as T -> 0 the discrete transfer from the
// measured inputs, sum_j F_j(z) (j w)^j, tends to Q(j w) ((j w)^n + b0 C_F(j w)).
TEST(DiscreteController, FHatTendsToTheObserverEstimate) {
  for (const Case& c : cases())
    for (Method m : {Method::tustin, Method::zoh}) {
      const double fs = 2e6;
      const DiscreteController d = discretise(c.loop, 1.0 / fs, m, 0);
      const DiscreteStateSpace fh = assemble_f_hat(d);
      EXPECT_EQ(fh.A, d.assembled.A);
      const int n = c.loop.structure().n;
      for (double w : {3.0, 50.0, 300.0, 2000.0}) {
        const cplx z = std::polar(1.0, w / fs), s(0.0, w);
        cplx sum = 0.0, jw = 1.0;
        for (int j = 0; j < d.q; ++j, jw *= s) sum += fh.transfer(z, 1 + j) * jw;
        const cplx expected = c.loop.q_filter(w) * (std::pow(s, n) + c.loop.structure().b0 * c.loop.controller(w));
        const double tol = m == Method::tustin ? 1e-5 : 5e-3;
        EXPECT_TRUE(Close(sum, expected, tol)) << c.name << " " << to_string(m) << " w " << w;
      }
    }
}

// The delta realisation's e1, e2 (closed forms) are g1 - g0 d1 and g2 - g0 d2, computed
// here by the subtraction in long double at moderate w T, where it keeps its digits.
TEST(ResonantSection, DeltaRealisationIsTheStrictlyProperPart) {
  for (Method m : {Method::tustin, Method::zoh})
    for (double T : {1e-3, 2e-4, 5e-5})
      for (const Resonance& r : {Resonance{200.0, 1e6, 2.21}, Resonance{400.0, 33.85, 0.23}, Resonance{50.0, 3.0, 80.0}}) {
        const DeltaSection d = resonant_delta_section(m, T, r);
        const long double e1 = static_cast<long double>(d.g1) - static_cast<long double>(d.g0) * d.d1;
        const long double e2 = static_cast<long double>(d.g2) - static_cast<long double>(d.g0) * d.d2;
        const double scale1 = std::abs(d.g1) + std::abs(d.g0 * d.d1), scale2 = std::abs(d.g2) + std::abs(d.g0 * d.d2);
        EXPECT_NEAR(d.e1, static_cast<double>(e1), 1e-13 * scale1) << to_string(m) << " " << T << " " << r.omega;
        EXPECT_NEAR(d.e2, static_cast<double>(e2), 1e-13 * scale2) << to_string(m) << " " << T << " " << r.omega;
      }
}

// The predictor's FIR interpolates the inverse of the observer's delay line at every
// resonance: P(e^{j w_i T}) D(e^{j w_i T}) = 1, D(z) = z^-K (1 - f + f z^-1), checked by
// evaluating both polynomials here; for one resonance and a whole delay it is the closed
// form [sin((K + 1) theta) - sin(K theta) z^-1] / sin(theta).
TEST(Predictor, TapsInterpolateTheInverseDelayAtEveryResonance) {
  const double T = 1.0 / 20000;
  const std::vector<std::vector<double>> sets = {{400.0}, {200.0, 400.0}, {200.0, 400.0, 600.0}, {30.0, 700.0, 9000.0}};
  for (const std::vector<double>& w : sets)
    for (int K : {0, 1, 2, 3})
      for (double f : {0.0, 0.25, 0.7}) {
        const std::vector<double> p = predictor_taps(w, T, K, f);
        ASSERT_EQ(p.size(), 2 * w.size());
        for (double wi : w) {
          const cplx x = std::polar(1.0, -wi * T);
          cplx P = 0.0, xk = 1.0;
          for (double pk : p) {
            P += pk * xk;
            xk *= x;
          }
          const cplx D = std::pow(x, K) * (1.0 - f + f * x);
          double sum = 0.0;
          for (double pk : p) sum += std::abs(pk);
          // Rounding of taps of size sum|p_k| (up to ~60 for three resonances near z = 1).
          EXPECT_LT(std::abs(P * D - 1.0), 1e-13 * std::max(1.0, sum)) << w.size() << " K " << K << " f " << f << " w " << wi;
        }
        if (w.size() == 1 && f == 0.0) {
          const double th = w[0] * T;
          EXPECT_TRUE(Close(p[0], std::sin((K + 1) * th) / std::sin(th), 1e-12, 1e-14)) << K;
          EXPECT_TRUE(Close(p[1], -std::sin(K * th) / std::sin(th), 1e-12, 1e-14)) << K;
        }
      }
}

// The internal model survives the delay: with the predictor the sampled loop's
// |G_d^y(e^{j w_i T})| tends to 0 linearly as zeta_d -> 0 (the controller's gain at w_i
// grows like 1 / zeta_d), at every K; without it the delay leaves a floor. The Table 4
// VCM design at 50 kHz, zeta_d of every section scaled by 1, 1e-2, 1e-4, both methods (the
// ZOH sections' poles tend to e^{+-j w_i T} as well).
TEST(Predictor, CancelsASinusoidAtTheResonanceAsZetaDTendsToZero) {
  for (Method m : {Method::tustin, Method::zoh})
    for (int K : {1, 2, 3}) {
      std::vector<std::vector<double>> g_pred, g_none;
      for (double scale : {1.0, 1e-2, 1e-4}) {
        ObserverDesign des = test::table4_design();
        for (Resonance& r : des.resonances) r.zeta_d *= scale;
        const ClosedLoop loop(test::vcm_structure(), des);
        std::vector<double> gp, gn;
        for (Compensation comp : {Compensation::predictor, Compensation::none}) {
          const DiscreteController d = discretise(loop, 1.0 / 50000, m, K, comp);
          if (scale == 1.0) {
            EXPECT_TRUE(analyse_sampled(loop, analyse(loop), d).stable) << "K " << K;  // a steady state exists
          }
          const SampledLoop sl = sampled_loop(d, loop.structure());
          for (const Resonance& r : des.resonances) (comp == Compensation::predictor ? gp : gn).push_back(std::abs(sl.gdy(r.omega)));
        }
        g_pred.push_back(gp);
        g_none.push_back(gn);
      }
      for (std::size_t i = 0; i < 3; ++i) {
        // Linear in zeta_d: each factor 100 of zeta_d a factor 100 of |G_d^y| (within 10 %).
        EXPECT_TRUE(Close(g_pred[1][i] / g_pred[0][i], 1e-2, 0.1)) << to_string(m) << " K " << K << " i " << i;
        EXPECT_TRUE(Close(g_pred[2][i] / g_pred[1][i], 1e-2, 0.1)) << to_string(m) << " K " << K << " i " << i;
        // Without the predictor: the floor of the delay (no gain from a smaller zeta_d).
        EXPECT_GT(g_none[2][i] / g_none[0][i], 0.5) << "K " << K << " i " << i;
        EXPECT_LT(g_pred[0][i], g_none[0][i]) << "K " << K << " i " << i;
      }
    }
}

// The predictor's controller is stable in the loop and restores the continuous design's
// attenuation: the Table 4 VCM at 20 kHz with one sample of delay, |G_d^y| at w_i against
// the continuous loop's (0.1 dB), where the uncompensated controller loses > 20 dB.
TEST(Predictor, RestoresTheContinuousAttenuationAtTwentyKilohertz) {
  const ClosedLoop loop = test::vcm_loop();
  const LoopAnalysis cont = analyse(loop);
  const DiscreteController pred = discretise(loop, 1.0 / 20000, Method::tustin, 1, Compensation::predictor);
  const DiscreteController none = discretise(loop, 1.0 / 20000, Method::tustin, 1, Compensation::none);
  EXPECT_TRUE(analyse_sampled(loop, cont, pred).stable);
  const SampledLoop sp = sampled_loop(pred, loop.structure()), sn = sampled_loop(none, loop.structure());
  for (const Resonance& r : loop.design().resonances) {
    const double c = 20 * std::log10(std::abs(loop.gdy(r.omega)));
    EXPECT_NEAR(20 * std::log10(std::abs(sp.gdy(r.omega))), c, 0.1) << r.omega;
    EXPECT_GT(20 * std::log10(std::abs(sn.gdy(r.omega))), c + 20) << r.omega;
  }
}

// set_frequency moves the section and the predictor's taps: equal to a fresh
// discretisation at the new frequency.
TEST(Predictor, SetFrequencyEqualsAFreshDiscretisation) {
  DiscreteController c = discretise(test::vcm_loop(), 1.0 / 20000, Method::tustin, 2, Compensation::predictor, 0.4);
  set_frequency(c, 1, 437.5);
  const DiscreteController fresh =
      discretise(test::vcm_loop(712.19, {200, 437.5, 600}), 1.0 / 20000, Method::tustin, 2, Compensation::predictor, 0.4);
  ASSERT_EQ(c.predictor.size(), fresh.predictor.size());
  for (std::size_t k = 0; k < c.predictor.size(); ++k) EXPECT_EQ(c.predictor[k], fresh.predictor[k]) << k;
  EXPECT_TRUE(c.assembled.A.isApprox(fresh.assembled.A, 1e-14));
  EXPECT_TRUE(c.assembled.C.isApprox(fresh.assembled.C, 1e-14));
}

TEST(DiscreteController, BadInputNamesTheKey) {
  const ClosedLoop loop = test::vcm_loop();
  auto field = [&](double T, int K, Method m = Method::tustin) {
    try {
      (void)discretise(loop, T, m, K);
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field(0.0, 1), "implementation.sampling_frequency_hz");
  EXPECT_EQ(field(-1e-3, 1), "implementation.sampling_frequency_hz");
  EXPECT_EQ(field(1e-3, -1), "implementation.delay_samples");
  EXPECT_EQ(field(kPi / 599.0, 1), "implementation.sampling_frequency_hz");  // Nyquist at the resonance
  EXPECT_EQ(field(1e-4, 1), "none");
}

}  // namespace
}  // namespace rgeso::implementation
