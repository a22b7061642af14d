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
      for (int K : {0, 1, 2}) {
        const DiscreteController d = discretise(c.loop, 1.0 / 5000, m, K);
        for (double w : {1.0, 37.0, 199.0, 400.0, 1234.0, 9000.0, 15000.0}) {
          const cplx z = std::polar(1.0, w * d.sample_time);
          const std::vector<cplx> blocks = controller_response(d, z);
          for (int j = 0; j <= d.q; ++j) {
            const cplx ss = d.assembled.transfer(z, j);
            // Lightly damped sections put poles within ~1e-5 of |z| = 1: 1e-8 relative.
            EXPECT_TRUE(Close(ss, blocks[static_cast<std::size_t>(j)], 1e-8))
                << c.name << " " << to_string(m) << " K " << K << " w " << w << " input " << j;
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
