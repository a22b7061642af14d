#include "observer/loop.h"

#include <cmath>
#include <sstream>

#include "algebra/errors.h"

namespace rgeso {


namespace {

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }


double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

void LoopStructure::validate() const {
  if (plant_den.is_zero()) throw InvalidArgument("plant.den", "must not be the zero polynomial");
  if (plant_num.is_zero()) throw InvalidArgument("plant.num", "must not be the zero polynomial");
  for (double c : plant_num.coefficients())
    if (!std::isfinite(c)) throw InvalidArgument("plant.num", "coefficients must be finite");
  for (double c : plant_den.coefficients())
    if (!std::isfinite(c)) throw InvalidArgument("plant.den", "coefficients must be finite");
  if (plant_num.degree() > plant_den.degree())
    throw InvalidArgument("plant", "improper plant: degree of num (" + std::to_string(plant_num.degree()) +
                                       ") exceeds degree of den (" + std::to_string(plant_den.degree()) + ")");
  if (!std::isfinite(b0) || b0 == 0.0) throw InvalidArgument("b0", "must be finite and non-zero, got " + format_value(b0));
  if (n < 1) throw InvalidArgument("relative_order", "must be at least 1, got " + std::to_string(n));
  if (q < 1 || q > n)
    throw InvalidArgument("measured_derivatives",
                          "must satisfy 1 <= q <= relative_order (" + std::to_string(n) + "), got " + std::to_string(q));
  const int rel = plant_den.degree() - plant_num.degree();
  if (rel < q)
    throw InvalidArgument("measured_derivatives",
                          "the plant's relative degree (" + std::to_string(rel) +
                              ") must be at least the number of measured derivatives (" + std::to_string(q) +
                              "), or y^(q-1) would depend on u directly");
  if (static_cast<int>(k.size()) != n)
    throw InvalidArgument("controller.gains", "needs relative_order = " + std::to_string(n) + " gains, got " +
                                                  std::to_string(k.size()));
  for (std::size_t i = 0; i < k.size(); ++i)
    if (!std::isfinite(k[i])) throw InvalidArgument("controller.gains." + std::to_string(i), "must be finite");
  if (m < 1) throw InvalidArgument("observer.disturbance_states", "must be at least 1, got " + std::to_string(m));
  if (n_o < n - q || n_o > n)
    throw InvalidArgument("observer.plant_states",
                          "must satisfy n - q <= n_o <= n (" + std::to_string(n - q) + " <= n_o <= " +
                              std::to_string(n) + ") so that f_hat needs only measured derivatives, got " +
                              std::to_string(n_o));
}

void ObserverDesign::validate(ObserverType type) const {
  if (!finite_positive(omega_o)) throw InvalidArgument("design.omega_o", "must be finite and positive, got " + format_value(omega_o));
  if (type == ObserverType::geso && !resonances.empty())
    throw InvalidArgument("design", "a geso observer has no resonant terms");
  for (std::size_t i = 0; i < resonances.size(); ++i) {
    const auto& r = resonances[i];
    const std::string idx = std::to_string(i);
    if (!finite_positive(r.omega)) throw InvalidArgument("disturbances." + idx + ".frequency", "must be finite and positive");
    if (!finite_positive(r.zeta_n)) throw InvalidArgument("design.zeta_n." + idx, "must be finite and positive, got " + format_value(r.zeta_n));
    if (!finite_positive(r.zeta_d)) throw InvalidArgument("design.zeta_d." + idx, "must be finite and positive, got " + format_value(r.zeta_d));
  }
}

std::vector<double> controller_gains_from_bandwidth(int n, double omega_c, double damping) {
  if (!finite_positive(omega_c)) throw InvalidArgument("controller.bandwidth", "must be finite and positive");
  if (n == 2) {
    if (!finite_positive(damping)) throw InvalidArgument("controller.damping", "must be finite and positive");
    return {omega_c * omega_c, 2.0 * damping * omega_c};
  }
  // (s + w_c)^n = s^n + k_n s^(n-1) + ... + k_1.
  std::vector<double> k(static_cast<std::size_t>(n));
  for (int i = 1; i <= n; ++i) k[static_cast<std::size_t>(i - 1)] = binomial(n, n - i + 1) * std::pow(omega_c, n - i + 1);
  return k;
}

cplx ipow(cplx s, int k) {
  cplx r(1.0);
  for (; k > 0; --k) r *= s;
  return r;
}

cplx quadratic_factor(cplx s, double z, double w) {
  if (s.real() == 0.0) {
    const double x = s.imag();
    return cplx((w - x) * (w + x), z * x);
  }
  return s * s + z * s + w * w;
}

ClosedLoop::ClosedLoop(LoopStructure structure, ObserverDesign design)
    : st_(std::move(structure)), ds_(std::move(design)) {
  st_.validate();
  ds_.validate(st_.observer);
  const int n = st_.n, q = st_.measured_feedback(), no = st_.n_o, m = st_.m, M = no + m;
  const double w = ds_.omega_o;
  l_.assign(static_cast<std::size_t>(M) + 1, 0.0);   // 1-based, l_[0] unused
  dl_.assign(static_cast<std::size_t>(M) + 1, 0.0);
  for (int kk = 1; kk <= M; ++kk) {
    l_[static_cast<std::size_t>(kk)] = binomial(M, kk) * std::pow(w, kk);
    dl_[static_cast<std::size_t>(kk)] = kk * binomial(M, kk) * std::pow(w, kk - 1);
  }
  auto L = [](const std::vector<double>& v, int kk) { return v[static_cast<std::size_t>(kk)]; };
  // P_j(s) = s^(j-1) + sum_{k<j} l_k s^(j-1-k); `unit` = 0 drops the l-free leading term.
  auto P = [&](const std::vector<double>& lv, int j, double unit) {
    std::vector<double> c(static_cast<std::size_t>(j), 0.0);
    c[static_cast<std::size_t>(j - 1)] = unit;
    for (int kk = 1; kk < j; ++kk) c[static_cast<std::size_t>(j - 1 - kk)] = L(lv, kk);
    return Polynomial(c);
  };
  auto T = [&](const std::vector<double>& lv, int j) {  // sum_{k=j}^{n_o} l_k s^(n_o-k)
    std::vector<double> c(static_cast<std::size_t>(no + 1), 0.0);
    for (int kk = j; kk <= no; ++kk) c[static_cast<std::size_t>(no - kk)] = L(lv, kk);
    return Polynomial(c);
  };
  auto NL = [&](const std::vector<double>& lv) {  // sum_{j>n_o} l_j s^(M-j)
    std::vector<double> c(static_cast<std::size_t>(m), 0.0);
    for (int j = no + 1; j <= M; ++j) c[static_cast<std::size_t>(M - j)] = L(lv, j);
    return Polynomial(c);
  };
  std::vector<double> kq(static_cast<std::size_t>(std::max(q, 1)), 0.0), kh(static_cast<std::size_t>(n), 0.0);
  for (int i = 1; i <= q; ++i) kq[static_cast<std::size_t>(i - 1)] = st_.k[static_cast<std::size_t>(i - 1)];
  for (int i = q + 1; i <= n; ++i) kh[static_cast<std::size_t>(i - 1)] = st_.k[static_cast<std::size_t>(i - 1)];
  kq_ = Polynomial(kq);
  kpoly_ = Polynomial(st_.k);
  const Polynomial khp(kh);
  pa_ = P(l_, no + 1, 1.0);
  dpa_ = P(dl_, no + 1, 0.0);
  Polynomial u, du;
  for (int i = q + 1; i <= n; ++i) {
    const int j = i - (n - no);
    const double ki = st_.k[static_cast<std::size_t>(i - 1)];
    pa_ += P(l_, j, 1.0) * ki;
    dpa_ += P(dl_, j, 0.0) * ki;
    tj_.push_back(T(l_, j));
    dtj_.push_back(T(dl_, j));
    u += tj_.back().shifted_up(i - 1 + m) * ki;
    du += dtj_.back().shifted_up(i - 1 + m) * ki;
  }
  nl_ = NL(l_);
  dnl_ = NL(dl_);
  std::vector<double> dlc(static_cast<std::size_t>(M) + 1, 0.0);
  dlc[static_cast<std::size_t>(M)] = 1.0;
  for (int kk = 1; kk <= M; ++kk) dlc[static_cast<std::size_t>(M - kk)] = L(l_, kk);
  const Polynomial dl_poly(dlc);
  const Polynomial sn = Polynomial::monomial(n);
  bd_ = kq_ * dl_poly + u + (khp + sn) * nl_;
  bn_ = kpoly_ + sn;
  cd_ = pa_.shifted_up(m) * st_.plant_den * st_.b0 + bd_ * st_.plant_num;
  cn_ = bn_ * st_.plant_num;
  (void)du;
  np_roots_ = st_.plant_num.roots();
  dp_roots_ = st_.plant_den.roots();
  np_lead_ = st_.plant_num.leading();
  dp_lead_ = st_.plant_den.leading();
}

cplx ClosedLoop::plant_num(cplx s) const {
  cplx p(np_lead_);
  for (const cplx& r : np_roots_) p *= (s - r);
  return p;
}

cplx ClosedLoop::plant_den(cplx s) const {
  cplx p(dp_lead_);
  for (const cplx& r : dp_roots_) p *= (s - r);
  return p;
}

cplx ClosedLoop::resonant(cplx s) const {
  if (!has_resonance()) return cplx(0.0);
  cplx r(1.0);
  for (const auto& res : ds_.resonances)
    r *= quadratic_factor(s, res.zeta_n, res.omega) / quadratic_factor(s, res.zeta_d, res.omega);
  return r;
}

LoopTerms ClosedLoop::terms(cplx s) const {
  LoopTerms t = terms_without_resonance(s);
  t.R = resonant(s);
  return t;
}

LoopTerms ClosedLoop::terms_without_resonance(cplx s) const {
  LoopTerms t;
  const int n = st_.n, m = st_.m;
  t.sm = ipow(s, m);
  const cplx sn = ipow(s, n);
  t.DL = ipow(s + ds_.omega_o, order_observer());
  t.NL = nl_(s);
  t.Pa = pa_(s);
  t.K = kpoly_(s);
  cplx u(0.0), kh(0.0);
  for (int i = st_.measured_feedback() + 1; i <= n; ++i) {
    const double ki = st_.k[static_cast<std::size_t>(i - 1)];
    u += ki * ipow(s, i - 1 + m) * tj_[static_cast<std::size_t>(i - st_.measured_feedback() - 1)](s);
    kh += ki * ipow(s, i - 1);
  }
  t.Bd = kq_(s) * t.DL + u + (kh + sn) * t.NL;
  t.Bn = t.K + sn;
  t.Np = plant_num(s);
  t.Dp = plant_den(s);
  t.Cd = st_.b0 * t.sm * t.Pa * t.Dp + t.Bd * t.Np;
  t.Cn = t.Bn * t.Np;
  t.R = 0.0;
  return t;
}

cplx ClosedLoop::loop(double w) const {
  // The pieces of terms() that L needs (the margins' hot path), in real arithmetic on
  // the imaginary axis where possible.
  const cplx s(0.0, w);
  const int n = st_.n, m = st_.m, p = st_.measured_feedback();
  const cplx sn = ipow(s, n), DL = ipow(s + ds_.omega_o, order_observer()), NL = nl_.at_jw(w);
  cplx u(0.0), kh(0.0);
  for (int i = p + 1; i <= n; ++i) {
    const double ki = st_.k[static_cast<std::size_t>(i - 1)];
    u += ki * ipow(s, i - 1 + m) * tj_[static_cast<std::size_t>(i - p - 1)].at_jw(w);
    kh += ki * ipow(s, i - 1);
  }
  const cplx Bd = kq_.at_jw(w) * DL + u + (kh + sn) * NL;
  const cplx Bn = kpoly_.at_jw(w) + sn;
  // (Rd Bd + Rn Bn) Np / (b0 s^m Pa Dp Rd): one complex division per evaluation.
  cplx rd(1.0), rn(0.0);
  resonant_parts(s, rd, rn);
  return (rd * Bd + rn * Bn) * plant_num(s) / (st_.b0 * ipow(s, m) * pa_.at_jw(w) * plant_den(s) * rd);
}

void ClosedLoop::resonant_parts(cplx s, cplx& rd, cplx& rn) const {
  rd = 1.0;
  rn = 0.0;
  if (!has_resonance()) return;
  rn = 1.0;
  for (const auto& r : ds_.resonances) {
    rd *= quadratic_factor(s, r.zeta_d, r.omega);
    rn *= quadratic_factor(s, r.zeta_n, r.omega);
  }
}

cplx ClosedLoop::controller(double w) const {
  const LoopTerms t = terms(cplx(0.0, w));
  return (t.Bd + t.R * t.Bn) / (st_.b0 * t.sm * t.Pa);
}

cplx ClosedLoop::over_characteristic(double w, LoopTerms& t) const {
  // b0 s^m Pa / (Cd + R Cn), multiplied through by Rd: one complex division.
  const cplx s(0.0, w);
  t = terms_without_resonance(s);
  cplx rd, rn;
  resonant_parts(s, rd, rn);
  return st_.b0 * t.sm * t.Pa * rd / (rd * t.Cd + rn * t.Cn);
}

cplx ClosedLoop::gdy(double w) const {
  LoopTerms t;
  return over_characteristic(w, t) * t.Np;
}

cplx ClosedLoop::sensitivity(double w) const {
  // 1 + L = (Cd + R Cn) / (b0 s^m Pa Dp)
  LoopTerms t;
  return over_characteristic(w, t) * t.Dp;
}

cplx ClosedLoop::gry(double w) const {
  const LoopTerms t = terms(cplx(0.0, w));
  const cplx kr = st_.reference == ReferencePath::derivatives ? t.K : cplx(st_.k[0]);
  return kr * (t.DL + t.R) * t.Np / (t.Cd + t.R * t.Cn);
}

cplx ClosedLoop::gnu(double w) const {
  const LoopTerms t = terms(cplx(0.0, w));
  return -(t.Bd + t.R * t.Bn) * t.Dp / (t.Cd + t.R * t.Cn);
}

cplx ClosedLoop::q_filter(double w) const {
  const LoopTerms t = terms(cplx(0.0, w));
  return (t.NL + t.R) / (t.DL + t.R);
}

cplx ClosedLoop::characteristic(cplx s) const {
  const LoopTerms t = terms(s);
  if (!has_resonance()) return t.Cd;
  cplx rd(1.0), rn(1.0);
  for (const auto& r : ds_.resonances) {
    rd *= quadratic_factor(s, r.zeta_d, r.omega);
    rn *= quadratic_factor(s, r.zeta_n, r.omega);
  }
  return rd * t.Cd + rn * t.Cn;
}

cplx ClosedLoop::characteristic_with(cplx s, const std::vector<double>& omega) const {
  if (omega.size() != ds_.resonances.size())
    throw InvalidArgument("omega", "needs one frequency per resonance");
  const cplx cd = cd_(s), cn = cn_(s);
  if (!has_resonance()) return cd;
  cplx rd(1.0), rn(1.0);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    rd *= quadratic_factor(s, ds_.resonances[i].zeta_d, omega[i]);
    rn *= quadratic_factor(s, ds_.resonances[i].zeta_n, omega[i]);
  }
  return rd * cd + rn * cn;
}

Polynomial ClosedLoop::resonance_product(bool numerator) const {
  Polynomial p = Polynomial::constant(1.0);
  for (const auto& r : ds_.resonances) p = p * Polynomial({r.omega * r.omega, numerator ? r.zeta_n : r.zeta_d, 1.0});
  return p;
}

Polynomial ClosedLoop::rd_polynomial() const { return has_resonance() ? resonance_product(false) : Polynomial::constant(1.0); }

Polynomial ClosedLoop::rn_polynomial() const { return has_resonance() ? resonance_product(true) : Polynomial(); }

Polynomial ClosedLoop::characteristic_polynomial() const {
  if (!has_resonance()) return cd_;
  return rd_polynomial() * cd_ + rn_polynomial() * cn_;
}

Polynomial ClosedLoop::controller_numerator() const {
  if (!has_resonance()) return bd_;
  return rd_polynomial() * bd_ + rn_polynomial() * bn_;
}

Polynomial ClosedLoop::controller_denominator() const {
  return rd_polynomial() * pa_.shifted_up(st_.m) * st_.b0;
}

double ClosedLoop::log_abs_gdy(double w, std::vector<double>* grad) const {
  if (!grad) {
    const LoopTerms t = terms(cplx(0.0, w));
    return std::log(std::abs(st_.b0 * t.Np * t.sm * t.Pa)) - std::log(std::abs(t.Cd + t.R * t.Cn));
  }
  std::vector<cplx> g;
  const double value = log_gdy_derivatives(w, g);
  grad->resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) (*grad)[k] = g[k].real();
  return value;
}

double ClosedLoop::log_gdy_derivatives(double w, std::vector<cplx>& grad, cplx* dlogs_dlnw) const {
  const cplx s(0.0, w);
  const LoopTerms t = terms(s);
  const cplx den = t.Cd + t.R * t.Cn;
  const double value = std::log(std::abs(st_.b0 * t.Np * t.sm * t.Pa)) - std::log(std::abs(den));
  const std::size_t N = has_resonance() ? ds_.resonances.size() : 0;
  grad.assign(1 + 2 * N, cplx(0.0));
  // d/d w_o: Pa and Cd depend on w_o through the l_k; Cn does not.
  const int n = st_.n, m = st_.m, M = order_observer();
  const cplx sn = ipow(s, n);
  const cplx dDL = static_cast<double>(M) * ipow(s + ds_.omega_o, M - 1);
  cplx du(0.0), kh(0.0);
  for (int i = st_.measured_feedback() + 1; i <= n; ++i) {
    const double ki = st_.k[static_cast<std::size_t>(i - 1)];
    du += ki * ipow(s, i - 1 + m) * dtj_[static_cast<std::size_t>(i - st_.measured_feedback() - 1)](s);
    kh += ki * ipow(s, i - 1);
  }
  const cplx dBd = kq_(s) * dDL + du + (kh + sn) * dnl_(s);
  const cplx dPa = dpa_(s);
  const cplx dCd = st_.b0 * t.sm * dPa * t.Dp + dBd * t.Np;
  grad[0] = dPa / t.Pa - dCd / den;
  cplx dlogR(0.0);  // R'/R, only for d log S / d ln w (two complex divisions per resonance)
  for (std::size_t i = 0; i < N; ++i) {
    const auto& r = ds_.resonances[i];
    const cplx rn_i = quadratic_factor(s, r.zeta_n, r.omega);
    const cplx rd_i = quadratic_factor(s, r.zeta_d, r.omega);
    grad[1 + i] = -(t.Cn * t.R * s / rn_i) / den;
    grad[1 + N + i] = (t.Cn * t.R * s / rd_i) / den;
    if (dlogs_dlnw) dlogR += (2.0 * s + r.zeta_n) / rn_i - (2.0 * s + r.zeta_d) / rd_i;
  }
  if (!dlogs_dlnw) return value;
  // S = b0 s^m Pa Dp / (Cd + R Cn): d log S / ds from the factors, times s = d/d ln w.
  cplx pa, dpa, cd, dcd, cn, dcn;
  pa_.eval_with_derivative(s, pa, dpa);
  cd_.eval_with_derivative(s, cd, dcd);
  cn_.eval_with_derivative(s, cn, dcn);
  cplx dlogDp(0.0);
  for (const cplx& r : dp_roots_) dlogDp += 1.0 / (s - r);
  const cplx dden = dcd + t.R * dlogR * t.Cn + t.R * dcn;
  *dlogs_dlnw = s * (static_cast<double>(m) / s + dpa / pa + dlogDp - dden / den);
  return value;
}

std::vector<FrequencyFeature> ClosedLoop::features() const {
  std::vector<FrequencyFeature> f;
  auto add_roots = [&](const Polynomial& p) {
    if (p.degree() < 1) return;
    for (const cplx& r : p.roots()) {
      const double a = std::abs(r);
      if (a > 0 && std::isfinite(a)) f.push_back({a, std::abs(r.imag()) > 0 ? std::abs(r.real()) : 0.0});
    }
  };
  add_roots(st_.plant_num);
  add_roots(st_.plant_den);
  add_roots(pa_);
  add_roots(cd_);
  add_roots(cn_);
  add_roots(bd_);
  add_roots(bn_);
  f.push_back({ds_.omega_o, 0.0});
  if (has_resonance()) {
    for (const auto& r : ds_.resonances) {
      f.push_back({r.omega, 0.5 * r.zeta_d});
      f.push_back({r.omega, 0.5 * r.zeta_n});
      // Real roots of the factors when a coefficient exceeds 2 omega.
      for (double z : {r.zeta_n, r.zeta_d})
        if (z > 2.0 * r.omega) {
          const double disc = std::sqrt((z - 2.0 * r.omega) * (z + 2.0 * r.omega));
          f.push_back({0.5 * (z + disc), 0.0});
          f.push_back({r.omega * r.omega / (0.5 * (z + disc)), 0.0});
        }
    }
  }
  return f;
}

}  // namespace rgeso
