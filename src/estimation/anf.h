// Adaptive notch filters (ANF): the common interface and the shared options.
//
// Conventions (every header of src/estimation):
// - Discrete time with sample time dT [s]; normalised notch frequencies
//   theta_i = omega_i dT [rad/sample]; omega in rad/s.
// - Polynomials in z^-1 are stored in ASCENDING powers of z^-1: c[k] multiplies z^-k.
// - Reported frequencies are folded into [0, pi/dT]: theta, -theta and theta + 2 pi give
//   the same notch, so fold(theta) = |theta mod 2 pi| mapped into [0, pi].
// - Equation numbers without a prefix are those of Piao et al. 2024 (RGESO paper,
//   Section 4); "A(..)" marks Airimitoaie & Landau 2014 (cascaded ANF, Section V).
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "estimation/prefilter.h"

namespace rgeso::estimation {

// The three estimators of issue 5.
enum class Method {
  rlm,           // direct frequency ANF, recursive Levenberg-Marquardt (24)-(46)
  sgn,           // the same with the LM term off (delta = 0): stochastic Gauss-Newton
  cascaded_rpe,  // cascade of second-order ANFs with RPE adaptation, A(33)-(38)
};
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Method> kMethodNames[] = {{Method::rlm, "rlm"}, {Method::sgn, "sgn"}, {Method::cascaded_rpe, "cascaded_rpe"}};
constexpr const auto& enum_names(Method) { return kMethodNames; }
inline std::string to_string(Method v) { return enum_name(kMethodNames, v); }
// Throws rgeso::InvalidArgument("anf.methods", ...) for an unknown name.
Method method_from_string(const std::string& name);

// Gradient of the cascaded RPE cell, A(36).
enum class CascadedGradient {
  // -d eps(t)/d a^{f_j}, the definition on the left of A(36), computed exactly:
  // z^-1 (1 - rho)(1 - rho z^-2) / D_j(rho z^-1)^2 applied to p^j(t) (docs/anf.md).
  exact,
  // The closed form printed on the right of A(36), (1 - rho)(1 - rho z^-2)/D_j p^j(t),
  // taken literally. DEVIATES from the gradient it claims to be (sign and phase); kept
  // only to document that it does not converge. Off by default.
  printed,
};
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<CascadedGradient> kCascadedGradientNames[] = {{CascadedGradient::exact, "exact"}, {CascadedGradient::printed, "printed"}};
constexpr const auto& enum_names(CascadedGradient) { return kCascadedGradientNames; }
inline std::string to_string(CascadedGradient v) { return enum_name(kCascadedGradientNames, v); }
CascadedGradient cascaded_gradient_from_string(const std::string& name);

// Parameters of the estimators. Defaults are the paper's Table 1 (identical for the RLM
// and the SGN ANF); the cascaded RPE uses the same lambda and gamma schedules (gamma is
// its pole radius rho) and F(0) = p_0.
struct AnfOptions {
  double sample_time = 1e-3;   // s; dT of theta = omega dT. The paper does not state it for Tables 2-3
  double lambda_0 = 0.7;       // 1; forgetting factor lambda(0), (28) and (45)
  double lambda_r = 0.99;      // 1; time constant lambda_r of the lambda transient (45), in [0, 1]
  double lambda_inf = 0.992;   // 1; steady forgetting factor lambda(inf) (45), in (0, 1]
  double gamma_0 = 0.8;        // 1; notch pole radius gamma(0), (23) and (45)
  double gamma_r = 0.99;       // 1; time constant gamma_r of the gamma transient (45), in [0, 1]
  double gamma_inf = 0.95;     // 1; steady pole radius gamma(inf) (45), in [0, 1)
  double p_0 = 1000.0;         // 1; P(0) = p_0 I (39); the cascaded cells use F(0) = p_0, A(38)
  double delta_0 = 1e-4;       // 1; LM damping delta(0) (41); RLM only (SGN has delta = 0)
  double epsilon = 0.25;       // 1; threshold epsilon of the delta rule (44), in (0, 0.5)
  double kappa = 2.0;          // 1; factor kappa of the delta rule (44), > 1
  // 1; DEVIATION from the paper (no bound in (44)): delta is kept <= delta_max.
  // Default +infinity = off (the faithful algorithm).
  double delta_max = std::numeric_limits<double>::infinity();
  // DEVIATION from the paper (off by default): delta is taken relative to the regressor's
  // power, Lambda^-1 = diag(1, d_m delta q(t)) in (41) with q(t) the running mean of
  // |psi_theta|^2 / N (forgetting lambda), so delta is dimensionless: the same delta damps
  // a signal of amplitude 1e-3 and of 1e3 alike, and delta_max = 1 bounds the LM term to
  // the data's own information per sample (at most about half the Gauss-Newton gain).
  bool delta_normalised = false;
  CascadedGradient cascaded_gradient = CascadedGradient::exact;  // A(36), see above
  bool supervision = false;    // clamp theta_i into [omega_i^- dT, omega_i^+ dT] after each update (46)
  PrefilterOptions prefilter;  // optional band-pass before the ANF (Section 4)

  // The config keys (section `anf`; `supervision` is set per case, not a key).
  template <class Archive>
  void visit(Archive& a) {
    a("sample_time", sample_time, "dT; every frequency and bound must be below pi/dT", "s", above(0));
    a("lambda_0", lambda_0, "forgetting factor lambda(0), (28) and (45), Table 1", "1", in_left_open(0, 1));
    a("lambda_r", lambda_r, "time constant of the lambda transient (45), Table 1", "1", in(0, 1));
    a("lambda_inf", lambda_inf, "steady forgetting factor lambda(inf) (45), Table 1", "1", in_left_open(0, 1));
    a("gamma_0", gamma_0, "notch pole radius gamma(0), (23) and (45), Table 1 (rho of the cascade)", "1",
      in_right_open(0, 1));
    a("gamma_r", gamma_r, "time constant of the gamma transient (45), Table 1", "1", in(0, 1));
    a("gamma_inf", gamma_inf, "steady pole radius gamma(inf) (45), Table 1", "1", in_right_open(0, 1));
    a("p_0", p_0, "P(0) = p_0 I (39); F_j(0) of the cascade A(38)", "1", above(0));
    a("delta_0", delta_0, "LM damping delta(0) (41), RLM only", "1", at_least(0));
    a("epsilon", epsilon, "threshold of the delta rule (44)", "1", in_open(0, 0.5));
    a("kappa", kappa, "factor of the delta rule (44)", "1", above(1));
    a("delta_max", delta_max, "DEVIATION, off by default: upper bound on delta, not in (44); null = no bound", "1",
      above(0).infinity_allowed());
    a("delta_normalised", delta_normalised,
      "DEVIATION, off by default: delta relative to the running power of psi_theta (dimensionless, scale-free)");
    a("cascaded_gradient", cascaded_gradient,
      "A(36): exact = -d eps/d a; printed = the literal closed form (deviation)");
    a.section("prefilter", prefilter, "optional band-pass before the ANF (Section 4)");
  }

  // The declared rules (visit) and the prefilter's; throws
  // rgeso::InvalidArgument("anf.<key>", rule) naming the first field that breaks a rule.
  void validate() const;
};

// Supervision bounds (46) in rad/s, one pair per notch (estimator order).
struct FrequencyBounds {
  std::vector<double> omega_min;  // rad/s; omega_i^-
  std::vector<double> omega_max;  // rad/s; omega_i^+
};

// theta folded into [0, pi] (see the conventions above); NaN stays NaN.
double fold_theta(double theta);

// Common interface: feed one sample at a time, read the frequency estimates.
class FrequencyEstimator {
 public:
  virtual ~FrequencyEstimator() = default;
  virtual Method method() const = 0;
  // Number of notches N.
  virtual std::size_t size() const = 0;
  // Raw normalised estimates theta_i [rad/sample], estimator order (not folded).
  virtual std::vector<double> theta() const = 0;

  // One input sample v(t) (before the optional prefilter).
  void update(double v);
  // Estimates in rad/s, folded into [0, pi/dT], estimator order.
  std::vector<double> frequencies() const;
  // The same, sorted ascending (what convergence is judged on).
  std::vector<double> sorted_frequencies() const;
  double sample_time() const { return sample_time_; }
  // Number of samples fed so far.
  std::size_t samples() const { return samples_; }
  // While frozen, the filters run but the parameters are not adapted.
  void set_adaptation(bool on) { adapt_ = on; }

 protected:
  // Validates options, omega_initial (non-empty, finite) and, with supervision, bounds
  // (one pair per notch, 0 <= omega_min <= omega_max <= pi/dT); throws InvalidArgument.
  FrequencyEstimator(const AnfOptions& options, const std::vector<double>& omega_initial,
                     const FrequencyBounds& bounds);
  // One sample after the prefilter.
  virtual void step(double v) = 0;
  bool adapting() const { return adapt_; }

 private:
  double sample_time_;
  std::unique_ptr<BandPassPrefilter> prefilter_;
  std::size_t samples_ = 0;
  bool adapt_ = true;
};

// Builds the estimator of `method` started at omega_initial [rad/s]. `bounds` are used
// when options.supervision is true (then they are required, one pair per notch, with
// 0 <= omega_min <= omega_max <= pi/dT). Validates everything it is given.
std::unique_ptr<FrequencyEstimator> make_estimator(Method method, const AnfOptions& options,
                                                   const std::vector<double>& omega_initial,
                                                   const FrequencyBounds& bounds = {});

}  // namespace rgeso::estimation
