// Direct frequency ANF of the RGESO paper, Section 4: the mirror-symmetric notch
// polynomial F(z^-1) (24), prediction and posterior errors (25)-(27), (35)-(37), the
// gradient through filtered variables (29)-(34), the recursive Levenberg-Marquardt
// update (38) in its inversion-free form (39)-(41), delta adaptation (42)-(44), the
// lambda/gamma transients (45) and the supervision (46). SGN is the same with delta = 0.
// Conventions: see estimation/anf.h (theta in rad/sample, ascending powers of z^-1).
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "estimation/anf.h"

namespace rgeso::estimation {

// (24): a_0..a_N of F(z^-1) = prod_i (1 - 2 cos theta_i z^-1 + z^-2)
//       = sum_{i<N} a_i (z^-i + z^-(2N-i)) + a_N z^-N, a_0 = 1 (returned size N + 1).
std::vector<double> notch_coefficients(const std::vector<double>& theta);

// F(z^-1) evaluated from a_0..a_N by the mirror-symmetric sum (24) at z^-1 = zinv.
std::complex<double> evaluate_mirror_symmetric(const std::vector<double>& a, std::complex<double> zinv);

// (32)-(34): J(i-1, j) = d a_i / d theta_j for i = 1..N by the recursion
// d a_i/d theta_j = 2 cos theta_j d a_{i-1}/d theta_j - d a_{i-2}/d theta_j + 2 a_{i-1} sin theta_j.
// `a` = notch_coefficients(theta).
Eigen::MatrixXd coefficient_jacobian(const std::vector<double>& theta, const std::vector<double>& a);

// (45): x(t+1) = x_r x(t) + (1 - x_r) x(inf).
struct Transient {
  double value;   // x(t)
  double rate;    // x_r, in [0, 1]
  double target;  // x(inf)
  // Advances to x(t+1) and returns it.
  double advance() { return value = rate * value + (1.0 - rate) * target; }
};

// (39)-(41): one inversion-free RLM step. psi_star = [psi, e_k] with k = column
// (t mod d_m) (40); Lambda^-1 = diag(1, d_m delta) (41); S = psi*^T P psi* + lambda Lambda;
// P <- (P - P psi* S^-1 psi*^T P) / lambda. With delta = 0 (SGN), Lambda_22 = infinity and
// the step is the rank-one RLS update. Returns P(t) psi (the gain of the theta update).
Eigen::VectorXd lm_inversion_free_update(Eigen::MatrixXd& p, const Eigen::VectorXd& psi, std::size_t column,
                                         double lambda, double delta);

// (42): predicted reduction r_p = Xi^T P Xi with Xi = psi e.
double predicted_reduction(const Eigen::MatrixXd& p, const Eigen::VectorXd& psi, double e);

// (43): actual reduction from the last 2 d_m squared posterior errors, oldest first:
// r_a = [sum of the older d_m - sum of the newer d_m] / (2 d_m).
double actual_reduction(const std::vector<double>& ebar_squared_oldest_first);

// (44): delta(t) from delta(t-1).
double adapt_delta(double delta_prev, double r_a, double r_p, double epsilon, double kappa);

// RLM and SGN share this implementation; `levenberg_marquardt` selects the LM term.
class DirectFrequencyAnf : public FrequencyEstimator {
 public:
  std::size_t size() const override { return n_; }
  std::vector<double> theta() const override { return theta_; }

  // Diagnostics of the last step (for tests and traces).
  double prediction_error() const { return e_; }                   // e(t) (25) with ebar history
  double posterior_error() const { return ebar_hist_[0]; }         // ebar(t) (35)
  Eigen::VectorXd gradient() const;                                // psi_theta(t) (29)
  double delta() const { return delta_; }                          // delta(t) (44)
  double lambda() const { return lambda_.value; }                  // lambda for the next step (45)
  double gamma() const { return gamma_.value; }                    // gamma for the next step (45)

 protected:
  DirectFrequencyAnf(const AnfOptions& options, const std::vector<double>& omega_initial,
                     const FrequencyBounds& bounds, bool levenberg_marquardt);
  void step(double v) override;

 private:
  void push(std::vector<double>& hist, double x);

  std::size_t n_;
  bool lm_;
  AnfOptions opt_;
  std::vector<double> theta_;       // theta(t)
  std::vector<double> cos_, sin_;   // cos theta(t), sin theta(t)
  std::vector<double> f_;           // F(z^-1) of theta(t), z^-0..z^-2N; f_[0..N] = a_0..a_N (24)
  std::vector<double> theta_min_;   // theta_i^- (46)
  std::vector<double> theta_max_;   // theta_i^+ (46)
  std::vector<double> p_;           // P(t) (39), row-major N x N
  double delta_;                    // delta(t) (41), (44)
  double psi_power_ = 0.0;          // q(t): running mean of |psi_theta|^2 / N (delta_normalised)
  Transient lambda_;                // (45)
  Transient gamma_;                 // (45)
  std::size_t t_ = 0;               // samples processed
  double e_ = 0.0;                  // e(t)
  std::vector<double> psi_theta_;   // psi_theta(t) (29)
  // Histories, index k = value at t - 1 - k before a step (k = 0..2N-1).
  std::vector<double> v_hist_, ebar_hist_, vf_hist_, ef_hist_;
  std::vector<double> ebar2_window_;  // last 2 d_m squared posterior errors, oldest first (43)
  std::vector<double> gpow_;          // gamma^k, k = 0..2N
  std::vector<double> phibar_, psi_a_;  // index 1..N
  std::vector<double> jac_, u_, w_, gain_;  // scratch
};

// The paper's proposed ANF: recursive Levenberg-Marquardt (38)-(44).
class RlmAnf : public DirectFrequencyAnf {
 public:
  RlmAnf(const AnfOptions& options, const std::vector<double>& omega_initial, const FrequencyBounds& bounds = {})
      : DirectFrequencyAnf(options, omega_initial, bounds, true) {}
  Method method() const override { return Method::rlm; }
};

// The paper's baseline: (38) with delta = 0, i.e. the SGN (recursive Gauss-Newton).
class SgnAnf : public DirectFrequencyAnf {
 public:
  SgnAnf(const AnfOptions& options, const std::vector<double>& omega_initial, const FrequencyBounds& bounds = {})
      : DirectFrequencyAnf(options, omega_initial, bounds, false) {}
  Method method() const override { return Method::sgn; }
};

}  // namespace rgeso::estimation
