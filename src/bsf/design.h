// Landau's band-stop-filter (BSF) design of an RST controller and its Youla-Kucera (YK)
// form (Airimitoaie and Landau 2014, Sections III-IV; docs/bsf.md).
//
// Conventions: discrete time, every polynomial in x = z^-1 in ASCENDING powers (c[k]
// multiplies z^-k). The plant is z^-d B(z^-1) / A(z^-1) with A monic (A(0) = 1) and
// B = b_1 z^-1 + ... (B(0) = 0: the hold's delay is inside B). Frequencies in rad/s,
// the sample time T in seconds, attenuations M_i in dB (positive = attenuation).
// The controller is u = -(R / S) y with S monic; the closed-loop characteristic
// polynomial is A S + z^-d B R.
#pragma once

#include <vector>

#include "algebra/fields.h"
#include "algebra/polynomial.h"
#include "lti/discrete.h"

namespace rgeso::bsf {

// The additional real closed-loop poles of P_0 (the paper's "15 real poles at 0.42").
struct ExtraPoles {
  int count = 0;        // how many
  double radius = 0.0;  // their common position on the real axis

  template <class Archive>
  void visit(Archive& a) {
    a("count", count, "number of additional real poles of P_0 = A (1 - radius z^-1)^count", "",
      in(0, 200).note("an integer"));
    a("radius", radius, "their position on the real axis of the z-plane, inside the unit disc", "", in_open(-1, 1));
  }
};

// The config's "bsf" section, plus the frequencies that come from the disturbances.
struct BsfOptions {
  double sampling_frequency_hz = 0.0;      // f_s = 1 / T; 0: the one of plant.discrete
  std::vector<double> attenuation_db;      // M_i of (12), one per disturbance
  double zeta_d = 0.04;                    // damping ratio of the BSF denominators (11)
  int delay = 0;                           // extra samples of delay added to the plant's d
  ExtraPoles extra_poles;                  // of P_0
  std::vector<double> hr1{1.0}, hs1{1.0};  // fixed parts H_R1, H_S1, ascending powers of z^-1
  // Not in the section: from the disturbances.
  std::vector<double> frequencies;  // w_i of the BSFs (the disturbances' frequency), rad/s
  std::vector<double> highest;      // the top of each disturbance's range (its max), rad/s

  template <class Archive>
  void visit(Archive& a) {
    a("sampling_frequency_hz", sampling_frequency_hz,
      "f_s of the ZOH discretisation; its Nyquist pi f_s must exceed every disturbance's max", "Hz",
      at_least(0).note("0 = the sampling frequency of plant.discrete"));
    a.per_disturbance("attenuation_db", attenuation_db,
                      "M_i of (12): attenuation of the BSF at w_i, one per disturbance (a number: the same for all)",
                      "dB", above(0).required().non_empty());
    a("zeta_d", zeta_d, "damping ratio of the BSF denominators (11), sets the width of each band", "1", in_open(0, 1));
    a("delay", delay, "extra samples of delay added to the plant's d", "samples", in(0, 1000).note("an integer"));
    a.section("extra_poles", extra_poles, "the additional real poles of P_0");
    a("hr1", hr1, "fixed part H_R1 of R, ascending powers of z^-1 (e.g. [1, 0, -1] = 1 - z^-2)", "",
      any_value().non_empty());
    a("hs1", hs1, "fixed part H_S1 of S, ascending powers of z^-1, hs1[0] = 1", "", any_value().non_empty());
  }

  // Every declared rule, the lengths against the disturbances and f_s against them:
  // InvalidArgument naming bsf.<key> (bsf.frequencies for the disturbances). T > 0 is
  // the design's sample time (f_s = 0 only with a discrete plant that brings its own).
  void validate(double sample_time) const;
};

// z^-d B / A, sample time T.
struct DiscretePlant {
  Polynomial a, b;  // ascending powers of z^-1, a[0] = 1, b[0] = 0
  int d = 0;
  double sample_time = 0.0;
  int na() const { return a.degree(); }
  int nb() const { return b.degree(); }
  Polynomial delayed_b() const { return b.shifted_up(d); }  // z^-d B
};

// The continuous plant num(s) / den(s) (ascending powers of s, strictly proper) by ZOH
// at T with `delay` extra samples: B = the ZOH numerator (its z^0 term is zero), d =
// delay. Throws InvalidArgument("plant.den") for a plant that is not strictly proper.
DiscretePlant discretise(const Polynomial& num, const Polynomial& den, double sample_time, int delay);

// A plant given in z^-1 (a[0] = 1, b[0] = 0, d >= 0): checks and trims it.
DiscretePlant discrete_plant(const Polynomial& a, const Polynomial& b, int d, double sample_time);

// One BSF (10)-(12): F_i(s) = (s^2 + 2 zeta_n w s + w^2) / (s^2 + 2 zeta_d w s + w^2) with
// zeta_n = zeta_d 10^(-M/20), by Tustin prewarped at w (so |F(e^{j w T})| = 10^(-M/20)
// exactly); den = P_BSF_i is monic, num = S_BSF_i keeps the Tustin gain.
struct BandStopFilter {
  double omega = 0.0, attenuation_db = 0.0, zeta_n = 0.0, zeta_d = 0.0;
  double sample_time = 0.0;
  Polynomial num, den;  // S_BSF_i, P_BSF_i: degree 2 in z^-1
  // Its report keys (io/result_fields.h) but num and den, which the report writes as
  // coefficient lists beside them.
  template <class A>
  void visit(A& a) {
    a("frequency", omega, "w_i, the filter's centre", "rad/s");
    a("attenuation_db", attenuation_db, "M_i, the attenuation asked for", "dB");
    a("zeta_n", zeta_n, "zeta_n of (11), numerator damping");
    a("zeta_d", zeta_d, "zeta_d of (11), denominator damping");
  }
  // S_BSF_i and P_BSF_i at z = e^{j w T} from the factors of (11), not the expanded
  // quadratics (whose value cancels to ~eps / zeta_n relative at the notch): with
  // h = w T / 2, h_i = w_i T / 2 and c = w_i / tan h_i, (1 + x)^2 (s^2 + 2 zeta w_i s + w_i^2)
  // = 4 e^{-2jh} (w_i^2 sin(h_i - h) sin(h_i + h) / sin^2 h_i + 2j zeta w_i c sin h cos h).
  cplx num_at(double w) const;
  cplx den_at(double w) const;
};
BandStopFilter band_stop_filter(double omega, double attenuation_db, double zeta_d, double sample_time);
std::vector<BandStopFilter> band_stop_filters(const BsfOptions& o, double sample_time);

// The solution of X U + Y V = P with deg U <= deg Y - 1, deg V <= deg X - 1 (the unique
// minimal one when X, Y are coprime and deg P <= deg X + deg Y - 1): the Sylvester
// system of dimension deg X + deg Y, columns scaled to unit norm, solved by
// column-pivoted Householder QR with one step of iterative refinement.
struct BezoutSolution {
  Polynomial u, v;
  int dimension = 0;                // deg X + deg Y unknowns and equations
  double relative_residual = 0;     // ||X U + Y V - P||_inf / (||X|| ||U|| + ||Y|| ||V|| + ||P||)_inf, coefficients
  double reciprocal_condition = 0;  // |r_min| / |r_max| of the pivoted R (an estimate of 1 / cond)
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h); not u and v
    a("dimension", dimension, "unknowns and equations, deg X + deg Y");
    a("relative_residual", relative_residual, "||X U + Y V - P||_inf / (||X|| ||U|| + ||Y|| ||V|| + ||P||)_inf");
    a("reciprocal_condition", reciprocal_condition, "reciprocal condition estimate of the scaled Sylvester matrix");
  }
};
// The Sylvester system is singular to working precision (X and Y have a nearly common
// root); design() turns it into InvalidArgument naming the closest pair of roots.
class SingularSylvester : public NumericalError {
 public:
  using NumericalError::NumericalError;
};
// Throws SingularSylvester when the system is singular to working precision, and
// NumericalError when the identity does not hold after refinement.
BezoutSolution solve_bezout(const Polynomial& X, const Polynomial& Y, const Polynomial& P);

// The central controller (20)-(22): A S_0 + z^-d B R_0 = P_0, S_0 = H_S1 S'', R_0 = H_R1 R''.
struct CentralController {
  Polynomial hr1, hs1, p0, r0, s0;
  BezoutSolution bezout;
};

// A designed RST controller (direct (14)-(19) or YK (23)-(28)).
struct RstController {
  Polynomial r, s;
  Polynomial r_prime, s_prime;  // R = H_R1 R', S = H_S1 S_BSF S'
  Polynomial q;                 // YK only: the FIR filter Q of order 2n - 1
  BezoutSolution bezout;
  int paper_size = 0;  // n_Bez of (19) or n_Bez_YK of (28)
};

// P_0 = A (1 - radius z^-1)^count.
Polynomial central_poles(const DiscretePlant& plant, const ExtraPoles& extra);
CentralController central_controller(const DiscretePlant& plant, const Polynomial& hr1, const Polynomial& hs1,
                                     const Polynomial& p0);

// S_BSF, P_BSF of (13).
Polynomial filter_numerator(const std::vector<BandStopFilter>& f);
Polynomial filter_denominator(const std::vector<BandStopFilter>& f);

// Direct design (18): A H_S1 S_BSF S' + z^-d B H_R1 R' = P_0 P_BSF; R = H_R1 R', S = H_S1 S_BSF S'.
RstController direct_design(const DiscretePlant& plant, const CentralController& c, const std::vector<BandStopFilter>& f);

// YK design (27): S'' P_BSF = S_BSF S' + z^-d B H_R1 Q, then R, S by (23), (24).
RstController yk_design(const DiscretePlant& plant, const CentralController& c, const std::vector<BandStopFilter>& f);

// (19) and (28).
int bezout_size_direct(const DiscretePlant& plant, const CentralController& c, int n);
int bezout_size_yk(const DiscretePlant& plant, const CentralController& c, int n);

// The whole design of the `bsf` command.
struct Design {
  DiscretePlant plant;
  std::vector<BandStopFilter> filters;
  Polynomial s_bsf, p_bsf, p;  // S_BSF, P_BSF, P = P_0 P_BSF
  ExtraPoles extra;            // of P_0
  CentralController central;
  RstController direct, yk;
  double yk_direct_difference = 0;  // max |coefficient of R or S, direct - YK|
};

// Checks the plant against what the design can handle (InvalidArgument: "plant.a" for a
// plant pole on or outside the unit circle, which P_0 = A ... would keep as a closed-loop
// pole; "bsf.extra_poles.count" when P_0 is too long for a minimal solution; "bsf.hr1" /
// "bsf.hs1" for a fixed part sharing a root with A or z^-d B, which makes (18) unsolvable;
// "plant.b" for a plant zero on the unit circle at a w_i), then designs both ways.
Design design(const DiscretePlant& plant, const BsfOptions& o);

// The largest coefficient difference of two polynomials.
double max_coefficient_difference(const Polynomial& x, const Polynomial& y);

}  // namespace rgeso::bsf
