// Closed loop of GESO/RGESO-based control (docs/paper-notes.md sections 1-2; docs/model.md).
//
// Conventions: s in rad/s; polynomials in ascending powers (algebra/polynomial.h);
// responses are complex values at s = j w; magnitudes in reports are dB = 20 log10|G|.
//
// Structure used everywhere (derived in docs/model.md from (9), (13), (19), (48)-(54)):
//   R = Rn/Rd = prod_i R_i                                   (7)
//   D_L = (s + w_o)^(n_o+m),  N_L = sum_{j>n_o} l_j s^(n_o+m-j)
//   P_j = s^(j-1) + sum_{k<j} l_k s^(j-1-k)                  (5), (17)
//   Pa  = P_{n_o+1} + sum_{i>p} k_i P_{i-(n-n_o)}            (1 - W = s^m Rd Pa / Dq)
// (p = measured_feedback(): states x_1..x_p fed back from measurements)
//   C_F = (Rd Bd + Rn Bn) / (b0 s^m Rd Pa)                   (50)
//   Gc  = Rd Cd + Rn Cn,  Cd = b0 s^m Pa Dp + Bd Np,  Cn = Bn Np   (54)
// so that G_d^y = b0 Np s^m Pa / (Cd + R Cn), L = (Bd + R Bn) Np / (b0 s^m Pa Dp).
// Every quantity is evaluated from these low-degree pieces and the factors of R,
// never from the expanded degree-(2N + ...) polynomials.
#pragma once

#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "algebra/polynomial.h"
#include "lti/frequency_response.h"

namespace rgeso {

enum class ObserverType { geso, rgeso };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<ObserverType> kObserverTypeNames[] = {{ObserverType::rgeso, "rgeso"}, {ObserverType::geso, "geso"}};
constexpr const auto& enum_names(ObserverType) { return kObserverTypeNames; }
inline std::string to_string(ObserverType v) { return enum_name(kObserverTypeNames, v); }

// Where the control law (19) takes x_hat_1..x_hat_n from.
//   measured: x_hat_i = y^(i-1) for the measured i <= q, the observer for i > q
//             (the paper's VCM, Section 6.2; reproduces (64) and Table 6);
//   observer: every state the observer carries (i > n - n_o) from the observer, as in
//             (48)-(50) and the realisation (11)-(12); the others measured.
enum class StateFeedback { measured, observer };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<StateFeedback> kStateFeedbackNames[] = {{StateFeedback::measured, "measured"}, {StateFeedback::observer, "observer"}};
constexpr const auto& enum_names(StateFeedback) { return kStateFeedbackNames; }
inline std::string to_string(StateFeedback v) { return enum_name(kStateFeedbackNames, v); }

// The reference path of (19)/(50): `derivatives` uses r, r', ..., r^(n-1) with the gains
// k_1..k_n (C_R of (50) as printed); `position` uses k_1 r only, which gives the desired
// closed loop (47) k_1/(s^2 + k_2 s + k_1) that the paper's Figs. 3 and 7 show.
enum class ReferencePath { derivatives, position };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<ReferencePath> kReferencePathNames[] = {{ReferencePath::derivatives, "derivatives"}, {ReferencePath::position, "position"}};
constexpr const auto& enum_names(ReferencePath) { return kReferencePathNames; }
inline std::string to_string(ReferencePath v) { return enum_name(kReferencePathNames, v); }

// What the user fixes: plant, nominal input gain, structure of observer and control law.
struct LoopStructure {
  Polynomial plant_num;         // true plant Gp = plant_num / plant_den
  Polynomial plant_den;
  double b0 = 1.0;              // nominal input gain of (1)
  int n = 1;                    // relative order of (1)
  int q = 1;                    // measured derivatives: y, ..., y^(q-1)
  std::vector<double> k;        // control gains k_1..k_n of (19)
  ObserverType observer = ObserverType::rgeso;
  int n_o = 0;                  // plant states carried by the observer
  int m = 1;                    // extended (disturbance) states
  StateFeedback feedback = StateFeedback::measured;
  ReferencePath reference = ReferencePath::derivatives;

  // p: x_hat_1..x_hat_p are measured derivatives, x_hat_{p+1}..x_hat_n observer estimates.
  int measured_feedback() const { return feedback == StateFeedback::measured ? q : n - n_o; }

  // Throws InvalidArgument naming the field and the rule it breaks.
  void validate() const;
};

// One resonant term (7): (s^2 + zeta_n s + omega^2) / (s^2 + zeta_d s + omega^2).
// zeta_n, zeta_d are coefficients in rad/s, not relative damping ratios.
struct Resonance {
  double omega = 0.0;   // rad/s
  double zeta_n = 0.0;  // rad/s
  double zeta_d = 0.0;  // rad/s
};

struct ObserverDesign {
  double omega_o = 0.0;                // observer bandwidth, rad/s
  std::vector<Resonance> resonances;   // empty for GESO
  void validate(ObserverType type) const;
};

// Gains of the control law (47) for n = 2 (k1 = w_c^2, k2 = 2 zeta w_c); for other n,
// all n closed-loop poles at -w_c: K from (s + w_c)^n.
std::vector<double> controller_gains_from_bandwidth(int n, double omega_c, double damping);

// The pieces of the closed loop at one complex s.
struct LoopTerms {
  cplx R;          // prod R_i (0 without resonance, GESO)
  cplx Pa, Cd, Cn, Bd, Bn, DL, NL, K, Np, Dp, sm;
};

class ClosedLoop {
 public:
  ClosedLoop(LoopStructure structure, ObserverDesign design);

  const LoopStructure& structure() const { return st_; }
  const ObserverDesign& design() const { return ds_; }
  bool has_resonance() const { return st_.observer == ObserverType::rgeso && !ds_.resonances.empty(); }
  int order_observer() const { return st_.n_o + st_.m; }  // n_o + m

  // l_1..l_{n_o+m} of the bandwidth parameterisation (s + w_o)^(n_o+m).
  const std::vector<double>& observer_gains() const { return l_; }

  LoopTerms terms(cplx s) const;
  // Rd(s) and Rn(s) as products of their factors (Rd = 1, Rn = 0 without resonance).
  void resonant_parts(cplx s, cplx& rd, cplx& rn) const;
  // R(s) for the current resonances, or with other resonance frequencies.
  cplx resonant(cplx s) const;

  cplx loop(double w) const;      // L = C_F Gp, loop broken at the plant input
  cplx gdy(double w) const;       // G_d^y, input disturbance to output
  cplx gry(double w) const;       // G_r^y
  cplx gnu(double w) const;       // G_n^u, measurement noise to control input
  cplx sensitivity(double w) const;  // S = 1 / (1 + L) at the plant input
  cplx q_filter(double w) const;  // (9) f -> f_hat
  cplx controller(double w) const;  // C_F

  // (54) numerator Gc(s) = Rd Cd + Rn Cn (for the VCM: b0 times (61)).
  cplx characteristic(cplx s) const;
  // Same with the resonance frequencies replaced by `omega` (value sets, Section 5.2).
  cplx characteristic_with(cplx s, const std::vector<double>& omega) const;
  Polynomial characteristic_polynomial() const;
  Polynomial cd_polynomial() const { return cd_; }
  Polynomial cn_polynomial() const { return cn_; }
  // Rd, Rn multiplied out (degree 2N).
  Polynomial rd_polynomial() const;
  Polynomial rn_polynomial() const;
  // C_F = (Rd Bd + Rn Bn) / (b0 s^m Rd Pa) as polynomials.
  Polynomial controller_numerator() const;
  Polynomial controller_denominator() const;

  // log|G_d^y(jw)| (natural log) and its gradient with respect to
  // (omega_o, zeta_n[0..N), zeta_d[0..N)) in that order (closed form per factor).
  double log_abs_gdy(double w, std::vector<double>* grad = nullptr) const;
  // The complex derivatives behind it: d log G_d^y(jw) / d(omega_o, zeta_n.., zeta_d..)
  // into `grad` (the same as those of log S: G_d^y = Gp S, Gp fixed) and, when `dlogs_dlnw`
  // is given, d log S(jw) / d ln w (closed form per factor). Returns log|G_d^y(jw)|.
  double log_gdy_derivatives(double w, std::vector<cplx>& grad, cplx* dlogs_dlnw = nullptr) const;

  // Natural frequencies of every pole, zero and resonance of the loop's pieces, plus
  // the half-widths of the resonances: where frequency grids must be dense.
  std::vector<FrequencyFeature> features() const;

 private:
  LoopTerms terms_without_resonance(cplx s) const;  // R left 0
  cplx over_characteristic(double w, LoopTerms& t) const;  // b0 s^m Pa / (Cd + R Cn) at jw; t filled
  Polynomial resonance_product(bool numerator) const;  // prod of the factors of Rn or Rd
  cplx plant_num(cplx s) const;
  cplx plant_den(cplx s) const;

  LoopStructure st_;
  ObserverDesign ds_;
  std::vector<double> l_, dl_;     // l_k and d l_k / d w_o
  Polynomial pa_, dpa_, kq_, kpoly_, nl_, dnl_;
  std::vector<Polynomial> tj_, dtj_;   // T_j for the states i > p
  Polynomial cd_, cn_, bd_, bn_;
  std::vector<cplx> np_roots_, dp_roots_;
  double np_lead_ = 1.0, dp_lead_ = 1.0;
};

// s^k by repeated multiplication (std::pow on complex goes through exp/log).
cplx ipow(cplx s, int k);

// Factor s^2 + z s + w^2 evaluated accurately on the imaginary axis.
cplx quadratic_factor(cplx s, double z, double w);

}  // namespace rgeso
