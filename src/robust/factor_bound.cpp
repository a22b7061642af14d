#include "robust/factor_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "algebra/errors.h"

namespace rgeso::robust {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Widens a computed range outward by a few rounding units of its magnitude.
Range widened(double lo, double hi) {
  return {lo - 8.0 * kEps * (1.0 + std::abs(lo)), hi + 8.0 * kEps * (1.0 + std::abs(hi))};
}

void add(Range& acc, Range r, int times = 1) {
  acc.lo += times * r.lo;
  acc.hi += times * r.hi;
}

}  // namespace

std::vector<RootDisc> root_discs(const Polynomial& p) {
  std::vector<RootDisc> out;
  const int n = p.degree();
  if (n < 1) return out;
  int zeros = 0;
  while (p[zeros] == 0.0) ++zeros;
  if (zeros > 0) out.push_back({cplx(0.0), 0.0, zeros});
  const Polynomial q(std::vector<double>(p.coefficients().begin() + zeros, p.coefficients().begin() + n + 1));
  const int m = q.degree();
  if (m < 1) return out;
  const std::vector<cplx> z = q.roots();
  const double gamma = 2.0 * m * kEps / (1.0 - 2.0 * m * kEps);  // Higham (5.3): Horner's rounding
  std::vector<double> radius(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    double absolute_sum = 0.0, zk = 1.0;
    for (int k = 0; k <= m; ++k) {
      absolute_sum += std::abs(q[k]) * zk;
      zk *= std::abs(z[i]);
    }
    const double value = std::abs(q(z[i])) + gamma * absolute_sum;
    double denominator = std::abs(q.leading());
    for (std::size_t j = 0; j < z.size(); ++j)
      if (j != i) denominator *= std::abs(z[i] - z[j]);
    radius[i] = denominator > 0.0 ? m * value / denominator * (1.0 + 1e-12) : INFINITY;
  }
  // Connected groups of overlapping discs (union-find), each replaced by one disc that
  // holds the group: a group of k discs holds exactly k roots.
  std::vector<std::size_t> parent(z.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < z.size(); ++i)
    for (std::size_t j = i + 1; j < z.size(); ++j)
      if (!(std::abs(z[i] - z[j]) > radius[i] + radius[j])) parent[root(i)] = root(j);
  for (std::size_t g = 0; g < z.size(); ++g) {
    if (root(g) != g) continue;
    cplx centre(0.0);
    int k = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
      if (root(i) == g) {
        centre += z[i];
        ++k;
      }
    centre /= static_cast<double>(k);
    double r = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i)
      if (root(i) == g) r = std::max(r, std::abs(z[i] - centre) + radius[i]);
    out.push_back({centre, r * (1.0 + 1e-12), k});
  }
  return out;
}

PolarRange polynomial_range(double leading, const std::vector<RootDisc>& discs, double a, double b) {
  PolarRange out;
  out.log = widened(std::log(std::abs(leading)), std::log(std::abs(leading)));
  out.arg = leading < 0.0 ? Range{M_PI, M_PI} : Range{0.0, 0.0};
  const double c = 0.5 * (a + b);
  for (const RootDisc& d : discs) {
    const double x = d.centre.real(), y = d.centre.imag();
    const double dmin = std::hypot(x, y - std::clamp(y, a, b));
    const double dmax = std::max(std::hypot(x, a - y), std::hypot(x, b - y));
    const double lo = dmin - d.radius, hi = dmax + d.radius;
    if (!(lo > 0.0)) {
      // The disc meets j[a, b]: p may vanish there.
      out.log.lo = -INFINITY;
      out.log.hi += d.multiplicity * std::log(hi) * (1.0 + 8.0 * kEps);
      out.arg_valid = false;
      continue;
    }
    add(out.log, widened(std::log(lo), std::log(hi)), d.multiplicity);
    // jv - z turns monotonically (by less than pi) as v runs over [a, b]; measured from
    // its direction at the midpoint, the ends bound the turn. A root anywhere in the
    // disc changes the angle by at most asin(radius / |jv - centre|).
    const cplx u = cplx(-x, c - y);
    const double base = std::arg(u);
    const double e1 = std::arg(cplx(-x, a - y) / u), e2 = std::arg(cplx(-x, b - y) / u);
    const double spread = std::asin(std::min(1.0, d.radius / dmin));
    add(out.arg, widened(base + std::min(e1, e2) - spread, base + std::max(e1, e2) + spread), d.multiplicity);
  }
  return out;
}

PolarRange resonant_factor_range(Range t, double zeta_d, double zeta_n) {
  auto logmag = [&](double x) { return std::log(std::hypot(x, zeta_d)) - std::log(std::hypot(x, zeta_n)); };
  auto angle = [&](double x) { return std::atan2(zeta_d, x) - std::atan2(zeta_n, x); };
  // log|mu| is monotone in |t| (turning point t = 0); arg mu turns at t^2 = zeta_d zeta_n.
  double l1 = std::min(logmag(t.lo), logmag(t.hi)), l2 = std::max(logmag(t.lo), logmag(t.hi));
  if (t.lo <= 0.0 && 0.0 <= t.hi) {
    l1 = std::min(l1, logmag(0.0));
    l2 = std::max(l2, logmag(0.0));
  }
  double a1 = std::min(angle(t.lo), angle(t.hi)), a2 = std::max(angle(t.lo), angle(t.hi));
  const double turn = std::sqrt(zeta_d * zeta_n);
  for (double x : {-turn, turn})
    if (t.lo <= x && x <= t.hi) {
      a1 = std::min(a1, angle(x));
      a2 = std::max(a2, angle(x));
    }
  PolarRange out;
  // Each log(hypot) and atan2 is within a few ulps of magnitude at most this scale.
  const double scale = 1.0 + std::abs(std::log(zeta_d)) + std::abs(std::log(zeta_n)) +
                       std::log(std::max({1.0, std::abs(t.lo), std::abs(t.hi)}));
  out.log = {l1 - 16.0 * kEps * scale, l2 + 16.0 * kEps * scale};
  out.arg = widened(a1, a2);
  return out;
}

Range t_range(double q_lo, double q_hi, double a, double b) {
  const double lo = q_lo / b - b, hi = q_hi / a - a;
  return {lo - 4.0 * kEps * (q_lo / b + b), hi + 4.0 * kEps * (q_hi / a + a)};
}

double exclusion_slack(const PolarRange& h) {
  const double magnitude = std::max(-h.log.hi, h.log.lo);
  if (!h.arg_valid || !std::isfinite(h.arg.lo) || !std::isfinite(h.arg.hi)) return magnitude;
  const double two_pi = 2.0 * M_PI;
  double angle;
  if (h.arg.width() >= two_pi) {
    angle = -M_PI;
  } else {
    // The smallest odd multiple of pi at or above arg.lo.
    const double p = M_PI + two_pi * std::ceil((h.arg.lo - M_PI) / two_pi);
    angle = p > h.arg.hi ? std::min(p - h.arg.hi, h.arg.lo - (p - two_pi)) : -std::min(p - h.arg.lo, h.arg.hi - p);
  }
  return std::max(magnitude, angle);
}

FactorBound::FactorBound(const ClosedLoop& loop) {
  if (!loop.has_resonance()) return;
  for (const auto& r : loop.design().resonances) {
    zeta_d_.push_back(r.zeta_d);
    zeta_n_.push_back(r.zeta_n);
  }
  const Polynomial cd = loop.cd_polynomial(), cn = loop.cn_polynomial();
  if (cd.is_zero() || cn.is_zero()) return;
  try {
    cd_discs_ = root_discs(cd);
    cn_discs_ = root_discs(cn);
  } catch (const NumericalError&) {
    return;  // no trusted roots: the bound is not used
  }
  cd_lead_ = cd.leading();
  cn_lead_ = cn.leading();
  usable_ = true;
}

PolarRange FactorBound::enclose(double a, double b, const std::vector<Range>& t) const {
  if (t.size() != zeta_d_.size()) throw InvalidArgument("t", "needs one interval per resonance");
  PolarRange h = polynomial_range(cd_lead_, cd_discs_, a, b);
  const PolarRange n = polynomial_range(cn_lead_, cn_discs_, a, b);
  h.log = {h.log.lo - n.log.hi, h.log.hi - n.log.lo};
  h.arg = {h.arg.lo - n.arg.hi, h.arg.hi - n.arg.lo};
  h.arg_valid = h.arg_valid && n.arg_valid;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const PolarRange m = resonant_factor_range(t[i], zeta_d_[i], zeta_n_[i]);
    add(h.log, m.log);
    add(h.arg, m.arg);
  }
  return h;
}

double FactorBound::slack(double a, double b, const std::vector<Range>& t) const {
  for (const Range& r : t)
    if (r.empty()) return INFINITY;
  return exclusion_slack(enclose(a, b, t));
}

}  // namespace rgeso::robust
