#include "estimation/direct_anf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "algebra/errors.h"

namespace rgeso::estimation {
namespace {

// Full product prod_i (1 - 2 cos theta_i z^-1 + z^-2) into f[0..2N] (ascending powers),
// from cos_theta[i] = cos theta_i.
void product_coefficients(const double* cos_theta, std::size_t n, double* f) {
  f[0] = 1.0;
  for (std::size_t k = 1; k <= 2 * n; ++k) f[k] = 0.0;
  for (std::size_t m = 0; m < n; ++m) {
    const double c = -2.0 * cos_theta[m];
    // Multiply the degree-2m polynomial f by (1 + c z^-1 + z^-2), in place from the top.
    for (std::size_t k = 2 * m + 2; k >= 1; --k) f[k] += c * f[k - 1] + (k >= 2 ? f[k - 2] : 0.0);
  }
}

void cos_sin(const std::vector<double>& theta, std::vector<double>& c, std::vector<double>& s) {
  for (std::size_t i = 0; i < theta.size(); ++i) {
    c[i] = std::cos(theta[i]);
    s[i] = std::sin(theta[i]);
  }
}

// (33)-(34) into jac (row-major, jac[(i-1) n + j] = d a_i / d theta_j), from cos/sin theta.
void jacobian_raw(const double* cos_theta, const double* sin_theta, const double* a, std::size_t n, double* jac) {
  for (std::size_t j = 0; j < n; ++j) {
    const double c = cos_theta[j], s = sin_theta[j];
    double d_prev2 = 0.0;     // d a_0 / d theta_j (34)
    double d_prev = 2.0 * s;  // d a_1 / d theta_j (34)
    jac[j] = d_prev;
    for (std::size_t i = 2; i <= n; ++i) {
      const double d = 2.0 * c * d_prev - d_prev2 + 2.0 * a[i - 1] * s;  // (33)
      jac[(i - 1) * n + j] = d;
      d_prev2 = d_prev;
      d_prev = d;
    }
  }
}

// (39)-(41) on a row-major symmetric P; u, w scratch of size n; gain = P(t) psi.
void lm_update_raw(double* p, const double* psi, std::size_t n, std::size_t k, double lambda, double delta, double* u,
                   double* w, double* gain) {
  double psi_u = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += p[i * n + j] * psi[j];
    u[i] = s;  // P psi (first column of P psi*)
    psi_u += psi[i] * s;
  }
  const double dm = static_cast<double>(n);
  const double lambda22 = 1.0 / (dm * delta);  // (41): Lambda = diag(1, 1/(d_m delta))
  if (delta > 0.0 && std::isfinite(lambda22)) {
    for (std::size_t i = 0; i < n; ++i) w[i] = p[i * n + k];  // P e_k (second column of P psi*)
    // (39): S = psi*^T P psi* + lambda Lambda, 2 x 2 symmetric.
    const double s11 = psi_u + lambda, s12 = u[k], s22 = p[k * n + k] + lambda * lambda22;
    const double det = s11 * s22 - s12 * s12;
    const double i11 = s22 / det, i12 = -s12 / det, i22 = s11 / det;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j) {
        const double x =
            (p[i * n + j] - (i11 * u[i] * u[j] + i12 * (u[i] * w[j] + w[i] * u[j]) + i22 * w[i] * w[j])) / lambda;
        p[i * n + j] = x;
        p[j * n + i] = x;
      }
  } else {
    const double s = lambda + psi_u;  // rank-one RLS limit (Lambda_22 -> infinity)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j) {
        const double x = (p[i * n + j] - u[i] * u[j] / s) / lambda;
        p[i * n + j] = x;
        p[j * n + i] = x;
      }
  }
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += p[i * n + j] * psi[j];
    gain[i] = s;
  }
}

}  // namespace

std::vector<double> notch_coefficients(const std::vector<double>& theta) {
  // The product form multiplied out; it is mirror symmetric, so its first N + 1
  // coefficients are a_0..a_N of (24).
  std::vector<double> f(2 * theta.size() + 1), c(theta.size()), sn(theta.size());
  cos_sin(theta, c, sn);
  product_coefficients(c.data(), theta.size(), f.data());
  f.resize(theta.size() + 1);
  return f;
}

std::complex<double> evaluate_mirror_symmetric(const std::vector<double>& a, std::complex<double> zinv) {
  const std::size_t n = a.size() - 1;
  std::complex<double> sum = a[n] * std::pow(zinv, static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i)
    sum += a[i] * (std::pow(zinv, static_cast<int>(i)) + std::pow(zinv, static_cast<int>(2 * n - i)));
  return sum;
}

Eigen::MatrixXd coefficient_jacobian(const std::vector<double>& theta, const std::vector<double>& a) {
  const std::size_t n = theta.size();
  std::vector<double> jac(n * n), c(n), sn(n);
  cos_sin(theta, c, sn);
  jacobian_raw(c.data(), sn.data(), a.data(), n, jac.data());
  Eigen::MatrixXd out(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = jac[i * n + j];
  return out;
}

Eigen::VectorXd lm_inversion_free_update(Eigen::MatrixXd& p, const Eigen::VectorXd& psi, std::size_t column,
                                         double lambda, double delta) {
  const std::size_t n = static_cast<std::size_t>(psi.size());
  std::vector<double> pr(n * n), u(n), w(n), gain(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      pr[i * n + j] = p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  lm_update_raw(pr.data(), psi.data(), n, column, lambda, delta, u.data(), w.data(), gain.data());
  Eigen::VectorXd g(psi.size());
  for (std::size_t i = 0; i < n; ++i) {
    g(static_cast<Eigen::Index>(i)) = gain[i];
    for (std::size_t j = 0; j < n; ++j)
      p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = pr[i * n + j];
  }
  return g;
}

double predicted_reduction(const Eigen::MatrixXd& p, const Eigen::VectorXd& psi, double e) {
  const Eigen::VectorXd xi = psi * e;  // (42): Xi = psi_theta e
  return xi.dot(p * xi);
}

double actual_reduction(const std::vector<double>& ebar_squared_oldest_first) {
  const std::size_t dm = ebar_squared_oldest_first.size() / 2;
  double older = 0.0, newer = 0.0;
  for (std::size_t k = 0; k < dm; ++k) older += ebar_squared_oldest_first[k];
  for (std::size_t k = dm; k < 2 * dm; ++k) newer += ebar_squared_oldest_first[k];
  return (older - newer) / (2.0 * static_cast<double>(dm));  // (43)
}

double adapt_delta(double delta_prev, double r_a, double r_p, double epsilon, double kappa) {
  if (r_a < epsilon * r_p) return kappa * delta_prev;          // (44), poor agreement: more damping
  if (r_a > (1.0 - epsilon) * r_p) return delta_prev / kappa;  // (44), good agreement: less damping
  return delta_prev;
}

DirectFrequencyAnf::DirectFrequencyAnf(const AnfOptions& options, const std::vector<double>& omega_initial,
                                       const FrequencyBounds& bounds, bool levenberg_marquardt)
    : FrequencyEstimator(options, omega_initial, bounds),
      n_(omega_initial.size()),
      lm_(levenberg_marquardt),
      opt_(options),
      delta_(levenberg_marquardt ? options.delta_0 : 0.0),
      lambda_{options.lambda_0, options.lambda_r, options.lambda_inf},
      gamma_{options.gamma_0, options.gamma_r, options.gamma_inf} {
  const double dt = options.sample_time;
  theta_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) theta_[i] = omega_initial[i] * dt;
  f_.assign(2 * n_ + 1, 0.0);
  cos_.assign(n_, 0.0);
  sin_.assign(n_, 0.0);
  cos_sin(theta_, cos_, sin_);
  product_coefficients(cos_.data(), n_, f_.data());
  if (options.supervision) {
    for (std::size_t i = 0; i < n_; ++i) {
      theta_min_.push_back(bounds.omega_min[i] * dt);
      theta_max_.push_back(bounds.omega_max[i] * dt);
    }
  }
  p_.assign(n_ * n_, 0.0);
  for (std::size_t i = 0; i < n_; ++i) p_[i * n_ + i] = options.p_0;
  psi_theta_.assign(n_, 0.0);
  jac_.assign(n_ * n_, 0.0);
  u_.assign(n_, 0.0);
  w_.assign(n_, 0.0);
  gain_.assign(n_, 0.0);
  v_hist_.assign(2 * n_, 0.0);
  ebar_hist_.assign(2 * n_, 0.0);
  vf_hist_.assign(2 * n_, 0.0);
  ef_hist_.assign(2 * n_, 0.0);
  ebar2_window_.assign(2 * n_, 0.0);
  gpow_.assign(2 * n_ + 1, 1.0);
  phibar_.assign(n_ + 1, 0.0);
  psi_a_.assign(n_ + 1, 0.0);
}

Eigen::VectorXd DirectFrequencyAnf::gradient() const {
  return Eigen::Map<const Eigen::VectorXd>(psi_theta_.data(), static_cast<Eigen::Index>(n_));
}

void DirectFrequencyAnf::push(std::vector<double>& hist, double x) {
  for (std::size_t k = hist.size() - 1; k > 0; --k) hist[k] = hist[k - 1];
  hist[0] = x;
}

void DirectFrequencyAnf::step(double v) {
  ++t_;
  const std::size_t n = n_, n2 = 2 * n_;
  const double lambda = lambda_.value, gamma = gamma_.value;
  for (std::size_t k = 1; k <= n2; ++k) gpow_[k] = gpow_[k - 1] * gamma;
  // Past values at t - i, i = 1..2N: hist[i - 1].
  auto past = [](const std::vector<double>& h, std::size_t i) { return h[i - 1]; };

  // (37): phibar(t) from past posterior errors; (27) is the same with e, which the paper
  // replaces by ebar in (25) ("the posteriori error is used for the error prediction").
  // psi_a (30) is the same regression built from the filtered variables (31).
  for (std::size_t i = 1; i < n; ++i) {
    phibar_[i] = gpow_[i] * past(ebar_hist_, i) + gpow_[n2 - i] * past(ebar_hist_, n2 - i) - past(v_hist_, i) -
                 past(v_hist_, n2 - i);
    psi_a_[i] = gpow_[i] * past(ef_hist_, i) + gpow_[n2 - i] * past(ef_hist_, n2 - i) - past(vf_hist_, i) -
                past(vf_hist_, n2 - i);
  }
  phibar_[n] = gpow_[n] * past(ebar_hist_, n) - past(v_hist_, n);
  psi_a_[n] = gpow_[n] * past(ef_hist_, n) - past(vf_hist_, n);

  const double y0 = v + past(v_hist_, n2) - gpow_[n2] * past(ebar_hist_, n2);
  double phi_a = 0.0;
  for (std::size_t i = 1; i <= n; ++i) phi_a += phibar_[i] * f_[i];
  e_ = y0 - phi_a;  // (25) with a(t-1)

  // (29): psi_theta = (d a / d theta^T)^T psi_a, Jacobian (32)-(34) at theta(t-1).
  jacobian_raw(cos_.data(), sin_.data(), f_.data(), n, jac_.data());
  for (std::size_t j = 0; j < n; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += jac_[i * n + j] * psi_a_[i + 1];
    psi_theta_[j] = s;
  }

  if (adapting()) {
    // (39)-(41): P(t), then theta(t) = theta(t-1) + P(t) psi_theta(t) e(t).
    double delta = delta_;
    if (opt_.delta_normalised) {
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) s += psi_theta_[i] * psi_theta_[i];
      s /= static_cast<double>(n);
      psi_power_ = t_ == 1 ? s : lambda * psi_power_ + (1.0 - lambda) * s;
      delta *= psi_power_;
    }
    lm_update_raw(p_.data(), psi_theta_.data(), n, t_ % n, lambda, delta, u_.data(), w_.data(), gain_.data());
    for (std::size_t i = 0; i < n; ++i) {
      theta_[i] += gain_[i] * e_;
      if (opt_.supervision) theta_[i] = std::min(std::max(theta_[i], theta_min_[i]), theta_max_[i]);  // (46)
    }
    cos_sin(theta_, cos_, sin_);
    product_coefficients(cos_.data(), n, f_.data());  // a(t) (24)
  }

  // (35): posterior error with a(t).
  double phi_a_post = 0.0;
  for (std::size_t i = 1; i <= n; ++i) phi_a_post += phibar_[i] * f_[i];
  const double ebar = y0 - phi_a_post;

  // (42)-(44): delta adaptation once 2 d_m posterior errors are available.
  for (std::size_t k = 0; k + 1 < ebar2_window_.size(); ++k) ebar2_window_[k] = ebar2_window_[k + 1];
  ebar2_window_.back() = ebar * ebar;
  if (lm_ && adapting() && t_ >= n2) {
    double r_p = 0.0;  // (42): Xi^T P Xi, Xi = psi_theta e
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) r_p += psi_theta_[i] * p_[i * n + j] * psi_theta_[j];
    r_p *= e_ * e_;
    const double r_a = actual_reduction(ebar2_window_);  // (43)
    delta_ = std::min(adapt_delta(delta_, r_a, r_p, opt_.epsilon, opt_.kappa), opt_.delta_max);  // (44)
  }

  // (31): v_F = v / F(gamma z^-1), e_F = ebar / F(gamma z^-1), with a(t) and gamma(t).
  double vf = v, ef = ebar;
  for (std::size_t k = 1; k <= n2; ++k) {
    const double fk = f_[k] * gpow_[k];
    vf -= fk * past(vf_hist_, k);
    ef -= fk * past(ef_hist_, k);
  }
  push(v_hist_, v);
  push(ebar_hist_, ebar);
  push(vf_hist_, vf);
  push(ef_hist_, ef);

  lambda_.advance();  // (45)
  gamma_.advance();   // (45)
}

}  // namespace rgeso::estimation
