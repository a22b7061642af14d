#include "robust/value_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algebra/errors.h"

namespace rgeso::robust {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Polynomial absolute(const Polynomial& p) {
  std::vector<double> c = p.coefficients();
  for (double& x : c) x = std::abs(x);
  return Polynomial(c);
}

// Horner error bound for p(jv): |fl(p) - p| <= 2 deg eps sum |c_k| v^k (Higham 5.1).
double horner_error(const Polynomial& abs_p, double v) {
  return 2.0 * std::max(1, abs_p.degree()) * kEps * abs_p(v);
}

}  // namespace

std::vector<double> FrequencyBox::vertex(std::size_t k) const {
  std::vector<double> w(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) w[i] = (k >> i) & 1u ? hi[i] : lo[i];
  return w;
}

std::vector<double> FrequencyBox::centre() const {
  std::vector<double> w(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) w[i] = 0.5 * (lo[i] + hi[i]);
  return w;
}

std::pair<FrequencyBox, FrequencyBox> FrequencyBox::split(std::size_t i) const {
  FrequencyBox a = *this, b = *this;
  const double mid = 0.5 * (lo[i] + hi[i]);
  a.hi[i] = mid;
  b.lo[i] = mid;
  return {a, b};
}

void FrequencyBox::validate() const {
  if (lo.size() != hi.size()) throw InvalidArgument("box", "lower and upper bounds differ in length");
  if (lo.size() > 20) throw InvalidArgument("box", "at most 20 resonances (2^20 vertices), got " + std::to_string(lo.size()));
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const std::string idx = std::to_string(i);
    if (!std::isfinite(lo[i]) || !(lo[i] > 0)) throw InvalidArgument("disturbances." + idx + ".min", "must be finite and positive");
    if (!std::isfinite(hi[i]) || !(hi[i] >= lo[i]))
      throw InvalidArgument("disturbances." + idx + ".max", "must be finite and at least min");
  }
}

ValueSetEvaluator::ValueSetEvaluator(const ClosedLoop& loop, std::vector<double> nominal)
    : nominal_(std::move(nominal)) {
  if (loop.has_resonance())
    for (const auto& r : loop.design().resonances) {
      zeta_n_.push_back(r.zeta_n);
      zeta_d_.push_back(r.zeta_d);
    }
  if (nominal_.size() != zeta_n_.size())
    throw InvalidArgument("nominal", "needs one frequency per resonance (" + std::to_string(zeta_n_.size()) + "), got " +
                                         std::to_string(nominal_.size()));
  cd_ = loop.cd_polynomial();
  cn_ = loop.cn_polynomial();
  cd_abs_ = absolute(cd_);
  cn_abs_ = absolute(cn_);
}

cplx ValueSetEvaluator::value(double v, const std::vector<double>& w, double* rel_error) const {
  const cplx s(0.0, v);
  const cplx cd = cd_(s), cn = cn_(s);
  if (zeta_n_.empty()) {
    if (rel_error) *rel_error = horner_error(cd_abs_, v) / std::abs(cd);
    return cd;
  }
  cplx rd(1.0), rn(1.0);
  for (std::size_t i = 0; i < w.size(); ++i) {
    rd *= quadratic_factor(s, zeta_d_[i], w[i]);
    rn *= quadratic_factor(s, zeta_n_[i], w[i]);
  }
  const cplx g = rd * cd + rn * cn;
  if (rel_error) {
    // Each factor and each complex product contributes a few eps relative error; the
    // Horner errors of Cd, Cn and the cancellation in the sum are explicit.
    const double nf = 4.0 * static_cast<double>(2 * w.size() + 2) * kEps;
    const double e = std::abs(rd) * (nf * std::abs(cd) + horner_error(cd_abs_, v)) +
                     std::abs(rn) * (nf * std::abs(cn) + horner_error(cn_abs_, v));
    *rel_error = e / std::abs(g);
  }
  return g;
}

Polynomial ValueSetEvaluator::polynomial(const std::vector<double>& w) const {
  if (zeta_n_.empty()) return cd_;
  Polynomial rd = Polynomial::constant(1.0), rn = Polynomial::constant(1.0);
  for (std::size_t i = 0; i < w.size(); ++i) {
    rd = rd * Polynomial({w[i] * w[i], zeta_d_[i], 1.0});
    rn = rn * Polynomial({w[i] * w[i], zeta_n_[i], 1.0});
  }
  return rd * cd_ + rn * cn_;
}

VertexValues ValueSetEvaluator::vertex_values(double v, const FrequencyBox& box) const {
  const std::size_t N = box.size();
  const std::size_t K = box.vertex_count();
  const cplx s(0.0, v);
  const cplx cd = cd_(s), cn = cn_(s);
  const double ecd = horner_error(cd_abs_, v), ecn = horner_error(cn_abs_, v);
  double e0 = 0.0;
  const cplx g0 = value(v, nominal_, &e0);
  // Factor values at both ends of every range: 4N quadratic factors per frequency.
  std::vector<cplx> fd(2 * N), fn(2 * N);
  for (std::size_t i = 0; i < N; ++i) {
    fd[2 * i] = quadratic_factor(s, zeta_d_[i], box.lo[i]);
    fd[2 * i + 1] = quadratic_factor(s, zeta_d_[i], box.hi[i]);
    fn[2 * i] = quadratic_factor(s, zeta_n_[i], box.lo[i]);
    fn[2 * i + 1] = quadratic_factor(s, zeta_n_[i], box.hi[i]);
  }
  VertexValues out;
  out.v = v;
  out.value.resize(K);
  out.error.resize(K);
  const double nf = 4.0 * static_cast<double>(2 * N + 2) * kEps;
  // Prefix products over the bits from the highest down (level l covers bits N-1 ..
  // N-l): counting k upward changes only the low bits, so only the deep levels are
  // recomputed (2^(N+1) products in all instead of N 2^N).
  std::vector<cplx> pd(N + 1), pn(N + 1);
  pd[0] = cplx(1.0);
  pn[0] = cplx(N == 0 ? 0.0 : 1.0);  // GESO: Gc = Cd (no Rn Cn term)
  for (std::size_t k = 0; k < K; ++k) {
    std::size_t from = 1;  // first level to recompute
    if (k > 0) {
      std::size_t changed = k ^ (k - 1), h = 0;
      while (changed >>= 1) ++h;  // highest changed bit
      from = N - h;
    }
    for (std::size_t l = from; l <= N; ++l) {
      const std::size_t i = N - l;
      const std::size_t b = (k >> i) & 1u;
      pd[l] = pd[l - 1] * fd[2 * i + b];
      pn[l] = pn[l - 1] * fn[2 * i + b];
    }
    const cplx g = pd[N] * cd + pn[N] * cn;
    const double e = std::abs(pd[N]) * (nf * std::abs(cd) + ecd) + std::abs(pn[N]) * (nf * std::abs(cn) + ecn);
    const cplx f = g / g0;
    out.value[k] = f;
    // |f| (rel(g) + rel(g0)) plus the division's own rounding.
    out.error[k] = std::abs(f) * (e / std::abs(g) + e0 + 4.0 * kEps);
  }
  return out;
}

namespace {
// sum_p 1 / d_p^power, d_p the distance from root p to the segment j[a, b] less the
// root tolerance; infinite when a root may touch the segment.
double inverse_distance_sum(const std::vector<cplx>& roots, double a, double b, double root_tolerance, int power) {
  double sum = 0.0;
  for (const cplx& p : roots) {
    const double y = std::clamp(p.imag(), a, b);
    const double d = std::hypot(p.real(), p.imag() - y) - root_tolerance * std::max(1.0, std::abs(p));
    if (!(d > 0.0)) return INFINITY;
    sum += power == 1 ? 1.0 / d : 1.0 / (d * d);
  }
  return sum;
}
}  // namespace

double log_derivative_bound(const std::vector<cplx>& roots, double a, double b, double root_tolerance) {
  return inverse_distance_sum(roots, a, b, root_tolerance, 1);
}

double second_log_derivative_bound(const std::vector<cplx>& roots, double a, double b, double root_tolerance) {
  return inverse_distance_sum(roots, a, b, root_tolerance, 2);
}

double constant_term_bound(const std::vector<Polynomial>& polys, double safety) {
  if (polys.empty()) return 0.0;
  int deg = 0;
  for (const auto& p : polys) deg = std::max(deg, p.degree());
  double c0min = INFINITY;
  int sign = 0;
  std::vector<double> cmax(static_cast<std::size_t>(deg) + 1, 0.0);
  for (const auto& p : polys) {
    const double c0 = p[0];
    const int sg = c0 > 0 ? 1 : c0 < 0 ? -1 : 0;
    if (sg == 0 || (sign != 0 && sg != sign)) return 0.0;
    sign = sg;
    c0min = std::min(c0min, std::abs(c0));
    for (int j = 1; j <= deg; ++j) cmax[static_cast<std::size_t>(j)] = std::max(cmax[static_cast<std::size_t>(j)], std::abs(p[j]));
  }
  auto excess = [&](double v) {
    double s = 0.0, vp = 1.0;
    for (int j = 1; j <= deg; ++j) {
      vp *= v;
      s += cmax[static_cast<std::size_t>(j)] * vp;
    }
    return s - safety * c0min;
  };
  // excess is increasing in v >= 0 and negative at 0: bracket and bisect (in log v).
  double lo = 0.0, hi = 1.0;
  while (excess(hi) < 0.0 && hi < 1e15) {
    lo = hi;
    hi *= 2.0;
  }
  if (excess(hi) < 0.0) return hi;
  if (lo == 0.0) {
    lo = hi;
    while (excess(lo) >= 0.0 && lo > 1e-300) lo *= 0.5;
    if (excess(lo) >= 0.0) return 0.0;
    hi = 2.0 * lo;
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return lo;
}

double leading_term_bound(const Polynomial& g0, const std::vector<Polynomial>& polys, double start, double bound) {
  const int D = g0.degree();
  if (D < 1) return 0.0;
  std::vector<double> dmax(static_cast<std::size_t>(D) + 1, 0.0);
  for (const auto& p : polys) {
    if (p.degree() > D) return INFINITY;  // degree not invariant: no uniform certificate
    const Polynomial d = p - g0;
    for (int j = 0; j <= std::min(D, d.degree()); ++j)
      dmax[static_cast<std::size_t>(j)] = std::max(dmax[static_cast<std::size_t>(j)], std::abs(d[j]));
  }
  const double lead = std::abs(g0.leading());
  auto ratio = [&](double v) {
    // Both sums in powers v^(j - D) <= 1 computed from the top down.
    double num = 0.0, den = 0.0, vp = 1.0;
    for (int j = D; j >= 0; --j) {
      num += dmax[static_cast<std::size_t>(j)] * vp;
      if (j < D) den += std::abs(g0[j]) * vp;
      vp /= v;
    }
    const double lower = lead - den;
    return lower > 0.0 ? num / lower : INFINITY;
  };
  double v = std::max(start, 1e-300);
  while (v < 1e15) {
    if (ratio(v) <= bound) return v;
    v *= 2.0;
  }
  return INFINITY;
}

}  // namespace rgeso::robust
