#include "simulation/stepper.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "lti/discrete.h"
#include "lti/state_space.h"

namespace rgeso::simulation {

using implementation::DiscretisationMethod;
using implementation::Section;

ControllerStepper::ControllerStepper(const ClosedLoop& loop, implementation::DiscreteController c) : c_(std::move(c)) {
  const LoopStructure& st = loop.structure();
  const int a = st.n_o + st.m, q = st.q;
  const double w_o = loop.design().omega_o, T = c_.sample_time;
  const Polynomial DL = Polynomial::from_roots(std::vector<cplx>(static_cast<std::size_t>(a), cplx(-w_o, 0.0)));
  std::vector<double> nl(static_cast<std::size_t>(st.m));
  for (int k = 0; k < st.m; ++k) nl[static_cast<std::size_t>(k)] = DL[k];
  const Polynomial NL(nl);
  // e = s^n y - b0 u_a - rho, s^n y split over the measured derivatives (s^k y = y^(k)).
  std::vector<Polynomial> num(static_cast<std::size_t>(q + 2));
  num[static_cast<std::size_t>(q - 1)] = NL * Polynomial::monomial(st.n - (q - 1), 1.0);
  num[static_cast<std::size_t>(q)] = NL * (-st.b0);
  num[static_cast<std::size_t>(q + 1)] = NL * -1.0;
  for (Polynomial& p : num) {
    if (p.degree() > a)
      throw InvalidArgument("measured_derivatives", "the observer's disturbance estimate is improper for q = " +
                                                         std::to_string(q));
    p = p.scaled(1.0 / T);  // in the time unit T, as the controller's core
  }
  const StateSpace f = observable_canonical(num, DL.scaled(1.0 / T));
  nl_ = c_.method == DiscretisationMethod::tustin ? tustin(f, 1.0) : zoh(f, 1.0);
  nl_.sample_time = T;
  x_ = Eigen::VectorXd::Zero(c_.core.A.rows());
  xn_ = x_;
  w_ = Eigen::VectorXd::Zero(q + 2);
  xf_ = Eigen::VectorXd::Zero(nl_.A.rows());
  s1_.assign(c_.sections.size(), 0.0);
  s2_.assign(c_.sections.size(), 0.0);
  r_past_.assign(c_.reference.empty() ? 0 : c_.reference.size() - 1, 0.0);
  u_past_.assign(c_.ua_taps.size() - 1, 0.0);
  v_past_.assign(c_.predictor.empty() ? 0 : c_.predictor.size() - 1, 0.0);
  loop_coefficients();
}

void ControllerStepper::reset() {
  x_.setZero();
  xf_.setZero();
  std::fill(s1_.begin(), s1_.end(), 0.0);
  std::fill(s2_.begin(), s2_.end(), 0.0);
  std::fill(r_past_.begin(), r_past_.end(), 0.0);
  std::fill(u_past_.begin(), u_past_.end(), 0.0);
  std::fill(v_past_.begin(), v_past_.end(), 0.0);
  fhat_ = 0.0;
}

void ControllerStepper::loop_coefficients() {
  const int q = c_.q;
  dR_ = c_.sections.empty() ? 0.0 : 1.0;
  for (const Section& s : c_.sections) dR_ *= s.b0;
  const Eigen::MatrixXd& D = c_.core.D;
  const bool pred = !c_.predictor.empty();
  const double a0 = c_.ua_taps[0], p0 = pred ? c_.predictor[0] : 1.0;
  // implementation::assemble's per-sample system.
  m11_ = 1 - D(1, q + 1) * dR_;
  m12_ = -D(1, q) * a0;
  m21_ = -D(0, q + 1) * (pred ? 1 + p0 * (dR_ - 1) : dR_);
  m22_ = 1 - D(0, q) * (pred ? 1.0 : a0);
  det_ = m11_ * m22_ - m12_ * m21_;
  if (!(std::abs(det_) > 1e-12 * (std::abs(m11_ * m22_) + std::abs(m12_ * m21_))))
    throw NumericalError("discrete controller: the per-sample loop (u, eta, rho) is singular");
}

void ControllerStepper::set_frequency(std::size_t i, double w) {
  implementation::set_frequency(c_, i, w);
  loop_coefficients();
}

double ControllerStepper::step(double r, const double* y) {
  const int q = c_.q;
  const Eigen::MatrixXd &C = c_.core.C, &D = c_.core.D;
  const bool pred = !c_.predictor.empty();
  double eta0 = C.row(1).dot(x_), u0 = C.row(0).dot(x_);
  for (int j = 0; j < q; ++j) {
    eta0 += D(1, j) * y[j];
    u0 += D(0, j) * y[j];
  }
  u0 += c_.reference[0] * r;
  for (std::size_t j = 1; j < c_.reference.size(); ++j) u0 += c_.reference[j] * r_past_[j - 1];
  double ua_past = 0.0, v_past = 0.0;
  for (std::size_t j = 1; j < c_.ua_taps.size(); ++j) ua_past += c_.ua_taps[j] * u_past_[j - 1];
  for (std::size_t j = 1; j < c_.predictor.size(); ++j) v_past += c_.predictor[j] * v_past_[j - 1];
  double rho0 = 0.0;
  for (std::size_t i = 0; i < c_.sections.size(); ++i) rho0 = c_.sections[i].b0 * rho0 + s1_[i];
  const double p0 = pred ? c_.predictor[0] : 1.0;
  const double rhs1 = eta0 + D(1, q) * ua_past + D(1, q + 1) * rho0;
  const double rhs2 = pred ? u0 + D(0, q + 1) * (p0 * rho0 + v_past) : u0 + D(0, q) * ua_past + D(0, q + 1) * rho0;
  const double eta = (m22_ * rhs1 - m12_ * rhs2) / det_;
  const double u = (m11_ * rhs2 - m21_ * rhs1) / det_;
  const double rho = rho0 + dR_ * eta;
  const double ua = c_.ua_taps[0] * u + ua_past;
  const double u_in = pred ? u : ua, rho_in = pred ? p0 * rho + (1 - p0) * eta + v_past : rho;
  for (int j = 0; j < q; ++j) w_(j) = y[j];
  w_(q) = ua;
  w_(q + 1) = rho;
  // The control law's states take (u_in, rho_in), the observer's (u_a, rho).
  const Eigen::Index ncu = c_.core_u_states;
  xn_.noalias() = c_.core.A * x_ + c_.core.B * w_;
  xn_.head(ncu) += c_.core.B.block(0, q, ncu, 1) * (u_in - ua) + c_.core.B.block(0, q + 1, ncu, 1) * (rho_in - rho);
  x_.swap(xn_);
  fhat_ = nl_.C.row(0).dot(xf_) + nl_.D.row(0).dot(w_) + rho;
  xf_ = nl_.A * xf_ + nl_.B * w_;
  double e = eta;
  for (std::size_t i = 0; i < c_.sections.size(); ++i) {
    const Section& s = c_.sections[i];
    const double out = s.b0 * e + s1_[i];
    s1_[i] = s.b1 * e - s.a1 * out + s2_[i];
    s2_[i] = s.b2 * e - s.a2 * out;
    e = out;
  }
  for (std::size_t j = r_past_.size(); j-- > 1;) r_past_[j] = r_past_[j - 1];
  if (!r_past_.empty()) r_past_[0] = r;
  for (std::size_t j = u_past_.size(); j-- > 1;) u_past_[j] = u_past_[j - 1];
  if (!u_past_.empty()) u_past_[0] = u;
  for (std::size_t j = v_past_.size(); j-- > 1;) v_past_[j] = v_past_[j - 1];
  if (!v_past_.empty()) v_past_[0] = rho - eta;
  return u;
}

}  // namespace rgeso::simulation
