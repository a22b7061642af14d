#include "robust/joint_bound.h"

#include <algorithm>
#include <cmath>

#include "robust/hull.h"

namespace rgeso::robust {

namespace {

// max over 0 <= x <= b of |p'(jx)| <= sum_k k |p_k| b^(k-1).
double derivative_bound(const Polynomial& p, double b) {
  double out = 0.0, pw = 1.0;
  for (int k = 1; k <= p.degree(); ++k) {
    out += k * std::abs(p[k]) * pw;
    pw *= b;
  }
  return out;
}

// sum_k |p_k| v^k: bounds |p(jv)| and scales the rounding of its evaluation.
double abs_sum(const Polynomial& p, double v) {
  double out = 0.0, pw = 1.0;
  for (int k = 0; k <= p.degree(); ++k) {
    out += std::abs(p[k]) * pw;
    pw *= v;
  }
  return out;
}

}  // namespace

JointBound::JointBound(const ClosedLoop& loop) : cd_(loop.cd_polynomial()), cn_(loop.cn_polynomial()) {
  for (const Resonance& r : loop.design().resonances) {
    zd_.push_back(r.zeta_d);
    zn_.push_back(r.zeta_n);
  }
}

JointResult JointBound::evaluate(double a, double b, const std::vector<Range>& t) const {
  JointResult out;
  for (const Range& r : t)
    if (r.empty()) {
      out.excluded = true;  // no members
      out.clearance = INFINITY;
      return out;
    }
  if (!(a > 0.0) || !(b >= a) || !std::isfinite(b) || t.size() != zd_.size() || t.size() > 16) return out;
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const cplx cd = cd_.at_jw(c), cn = cn_.at_jw(c);
  double scale = std::abs(cn);
  if (!(scale > 0.0) || !std::isfinite(scale)) return out;
  // Each resonance's factors divided by s_i = max |t_i + j max(zeta_d, zeta_n)| over T
  // (a positive constant per piece: P stays multilinear and its values O(1)).
  const std::size_t N = t.size();
  std::vector<double> s(N);
  double max_a = 1.0, max_b = 1.0;  // max over T of |A| / prod s_i and |B| / prod s_i
  for (std::size_t i = 0; i < N; ++i) {
    const double tm = std::max(std::abs(t[i].lo), std::abs(t[i].hi));
    s[i] = std::hypot(tm, std::max(zd_[i], zn_[i]));
    if (!(s[i] > 0.0) || !std::isfinite(s[i])) return out;
    max_a *= std::hypot(tm, zd_[i]) / s[i];
    max_b *= std::hypot(tm, zn_[i]) / s[i];
  }
  const cplx kd = cd / scale, kn = cn / scale;
  out.vertex_values.resize(std::size_t{1} << N);
  for (std::size_t k = 0; k < out.vertex_values.size(); ++k) {
    cplx pa = kd, pb = kn;
    for (std::size_t i = 0; i < N; ++i) {
      const double ti = ((k >> i) & 1u) ? t[i].hi : t[i].lo;
      pa *= cplx(ti, zd_[i]) / s[i];
      pb *= cplx(ti, zn_[i]) / s[i];
    }
    out.vertex_values[k] = pa + pb;
  }
  for (double x : s) scale *= x;
  out.scale = scale;
  const OriginMargin om = origin_margin(convex_hull(out.vertex_values));
  if (!(om.margin > 0.0) || !(std::abs(om.nearest) > 0.0)) return out;
  out.direction = om.nearest / std::abs(om.nearest);
  // Variation over [a, b] for every t in T, and the rounding allowance: each vertex value
  // is a sum of two products of N + 1 factors and a Horner sum, and the hull's distance
  // a few operations on them; all lose a few dozen units in the last place of the
  // magnitudes bounded here, far below 1e-12 of them.
  const double variation = h * (derivative_bound(cd_, b) * max_a + derivative_bound(cn_, b) * max_b) / std::abs(cn);
  const double rounding = 1e-12 * (abs_sum(cd_, c) * max_a + abs_sum(cn_, c) * max_b) / std::abs(cn);
  out.clearance = om.margin - variation - rounding;
  out.excluded = out.clearance > 0.0;
  return out;
}

}  // namespace rgeso::robust
