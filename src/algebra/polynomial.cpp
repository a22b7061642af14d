#include "algebra/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <Eigen/Dense>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso {

Polynomial::Polynomial(std::vector<double> ascending) : c_(std::move(ascending)) { trim(); }

Polynomial Polynomial::from_descending(const std::vector<double>& d) {
  return Polynomial(std::vector<double>(d.rbegin(), d.rend()));
}

Polynomial Polynomial::monomial(int power, double c) {
  std::vector<double> v(static_cast<std::size_t>(power) + 1, 0.0);
  v.back() = c;
  return Polynomial(std::move(v));
}

Polynomial Polynomial::from_roots(const std::vector<cplx>& roots, double leading) {
  // Multiply in complex arithmetic, then keep the real parts (conjugate pairs).
  std::vector<cplx> c{cplx(leading)};
  for (const cplx& r : roots) {
    std::vector<cplx> n(c.size() + 1, cplx(0.0));
    for (std::size_t k = 0; k < c.size(); ++k) {
      n[k + 1] += c[k];
      n[k] -= r * c[k];
    }
    c.swap(n);
  }
  std::vector<double> re(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) re[k] = c[k].real();
  return Polynomial(std::move(re));
}

void Polynomial::trim() {
  while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
}

int Polynomial::degree() const { return static_cast<int>(c_.size()) - 1; }

double Polynomial::leading() const { return c_.empty() ? 0.0 : c_.back(); }

std::vector<double> Polynomial::descending() const {
  if (c_.empty()) return {0.0};
  return std::vector<double>(c_.rbegin(), c_.rend());
}

cplx Polynomial::operator()(cplx s) const {
  cplx p(0.0);
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) p = p * s + *it;
  return p;
}

double Polynomial::operator()(double s) const {
  double p = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) p = p * s + *it;
  return p;
}

cplx Polynomial::at_jw(double w) const {
  // p(jw) = E(-w^2) + j w O(-w^2), E and O the even and odd parts.
  const double x = -w * w;
  double e = 0.0, o = 0.0;
  const std::size_t n = c_.size();
  for (std::size_t k = n; k-- > 0;) {
    if (k % 2 == 0) e = e * x + c_[k];
    else o = o * x + c_[k];
  }
  return cplx(e, w * o);
}

void Polynomial::eval_with_derivative(cplx s, cplx& p, cplx& dp) const {
  p = 0.0;
  dp = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) {
    dp = dp * s + p;
    p = p * s + *it;
  }
}

Polynomial Polynomial::derivative() const {
  if (c_.size() <= 1) return Polynomial();
  std::vector<double> d(c_.size() - 1);
  for (std::size_t k = 1; k < c_.size(); ++k) d[k - 1] = static_cast<double>(k) * c_[k];
  return Polynomial(std::move(d));
}

Polynomial Polynomial::scaled(double alpha) const {
  std::vector<double> v(c_);
  double f = 1.0;
  for (double& x : v) {
    x *= f;
    f *= alpha;
  }
  return Polynomial(std::move(v));
}

Polynomial Polynomial::shifted_up(int k) const {
  if (c_.empty()) return Polynomial();
  std::vector<double> v(static_cast<std::size_t>(k), 0.0);
  v.insert(v.end(), c_.begin(), c_.end());
  return Polynomial(std::move(v));
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  std::vector<double> v(std::max(c_.size(), o.c_.size()), 0.0);
  for (std::size_t k = 0; k < c_.size(); ++k) v[k] += c_[k];
  for (std::size_t k = 0; k < o.c_.size(); ++k) v[k] += o.c_[k];
  return Polynomial(std::move(v));
}

Polynomial Polynomial::operator-(const Polynomial& o) const { return *this + o * -1.0; }

Polynomial& Polynomial::operator+=(const Polynomial& o) { return *this = *this + o; }

Polynomial Polynomial::operator*(const Polynomial& o) const {
  if (c_.empty() || o.c_.empty()) return Polynomial();
  std::vector<double> v(c_.size() + o.c_.size() - 1, 0.0);
  for (std::size_t i = 0; i < c_.size(); ++i)
    for (std::size_t j = 0; j < o.c_.size(); ++j) v[i + j] += c_[i] * o.c_[j];
  return Polynomial(std::move(v));
}

Polynomial Polynomial::operator*(double a) const {
  std::vector<double> v(c_);
  for (double& x : v) x *= a;
  return Polynomial(std::move(v));
}

Polynomial product(const std::vector<Polynomial>& factors) {
  Polynomial p = Polynomial::constant(1.0);
  for (const auto& f : factors) p = p * f;
  return p;
}

namespace {

// Rounding-error bound of evaluating p at t (Horner): (2 n + 1) eps sum |c_k| |t|^k.
double evaluation_error(const Polynomial& p, cplx t) {
  double acc = 0.0, at = std::abs(t);
  for (auto it = p.coefficients().rbegin(); it != p.coefficients().rend(); ++it) acc = acc * at + std::abs(*it);
  return (2.0 * p.degree() + 1.0) * std::numeric_limits<double>::epsilon() * acc;
}

// Evaluation in the extended type (long double: 64 significand bits on x86-64, quad on
// others): the inclusion disks' radii are set by the rounding bound of p(z_i), so the
// extended evaluation shrinks them by eps / eps_extended (about 2000 on x86-64), which
// isolates roots a few 1e-4 apart that double precision cannot (docs/margins.md).
using xreal = long double;
using xcplx = std::complex<xreal>;

// log of an upper bound of |p(z)|: the extended Horner value plus its rounding bound, in
// the variable z (|z| <= 1) or 1/z (|z| > 1: p(z) = z^n sum_k c_k z^(k-n)).
double log_abs_upper(const Polynomial& p, cplx z) {
  const std::vector<double>& c = p.coefficients();
  const int n = p.degree();
  const xreal eps = std::numeric_limits<xreal>::epsilon();
  const bool inverted = std::abs(z) > 1.0;
  const xcplx zx(z.real(), z.imag());
  const xcplx u = inverted ? xreal(1) / zx : zx;
  const xreal au = std::abs(u);
  xcplx v(0.0L);
  xreal acc = 0.0L;
  for (int i = 0; i <= n; ++i) {  // highest power of u first
    const xreal ck = inverted ? c[static_cast<std::size_t>(i)] : c[static_cast<std::size_t>(n - i)];
    v = v * u + ck;
    acc = acc * au + std::abs(ck);
  }
  // Complex Horner: 2 sqrt(2) gamma_{2n+1} covers the rounding of v and of 1/z (and of
  // |v|, |u|: a few more units).
  const xreal upper = std::abs(v) + 2.0L * std::sqrt(2.0L) * (2.0L * n + 8.0L) * eps * acc;
  return static_cast<double>(std::log(upper)) + (inverted ? n * std::log(std::abs(z)) : 0.0);
}

// p(z) and p'(z) in the extended type, in the variable of log_abs_upper (p(z) = z^n q(1/z)
// for |z| > 1 would change the Newton step; the extended exponent range holds z^n of every
// supported degree and magnitude, so p is evaluated in z).
void eval_extended(const Polynomial& p, xcplx z, xcplx& v, xcplx& dv) {
  v = 0.0L;
  dv = 0.0L;
  for (auto it = p.coefficients().rbegin(); it != p.coefficients().rend(); ++it) {
    dv = dv * z + v;
    v = v * z + static_cast<xreal>(*it);
  }
}

// Newton steps on p from r, each accepted only when it reduces |p|.
cplx newton_polish(const Polynomial& p, cplx r, int iterations) {
  cplx v, dv;
  p.eval_with_derivative(r, v, dv);
  for (int it = 0; it < iterations; ++it) {
    if (dv == cplx(0.0) || v == cplx(0.0)) break;
    const cplx rn = r - v / dv;
    cplx vn, dvn;
    p.eval_with_derivative(rn, vn, dvn);
    if (!(std::abs(vn) < std::abs(v))) break;
    r = rn;
    v = vn;
    dv = dvn;
  }
  return r;
}

// Accepts `members` (computed roots of t) as one root of multiplicity k = size when their
// spread is within kSpread times the radius that rounding explains; returns the root.
bool verify_cluster(const Polynomial& t, const std::vector<cplx>& members, cplx* root) {
  // Allowance for the backward error of the eigen solver: true k-fold roots of random
  // products (degrees 2-9) scatter by at most 0.45 of the radius rounding explains.
  constexpr double kSpread = 2.0;
  const int k = static_cast<int>(members.size());
  cplx c(0.0);
  for (const cplx& r : members) c += r;
  c /= static_cast<double>(k);
  Polynomial dk1 = t;  // t^(k-1)
  for (int i = 0; i + 1 < k; ++i) dk1 = dk1.derivative();
  c = newton_polish(dk1, c, 8);
  const Polynomial dk = dk1.derivative();
  const double tk = std::abs(dk(c));
  if (!(tk > 0.0) || !std::isfinite(tk)) return false;
  double fact = 1.0;
  for (int i = 2; i <= k; ++i) fact *= i;
  const double rho = std::pow(fact * evaluation_error(t, c) / tk, 1.0 / k);
  double spread = 0.0;
  for (const cplx& r : members) spread = std::max(spread, std::abs(r - c));
  if (!(spread <= kSpread * rho)) return false;
  if (std::abs(c.imag()) <= kSpread * rho) c = cplx(c.real(), 0.0);
  *root = c;
  return true;
}

}  // namespace

cplx Polynomial::polished_root(cplx r) const {
  xcplx x(r.real(), r.imag()), v, dv;
  eval_extended(*this, x, v, dv);
  for (int it = 0; it < 8; ++it) {
    if (dv == xcplx(0.0L) || v == xcplx(0.0L)) break;
    const xcplx xn = x - v / dv;
    xcplx vn, dvn;
    eval_extended(*this, xn, vn, dvn);
    if (!(std::abs(vn) < std::abs(v))) break;
    x = xn;
    v = vn;
    dv = dvn;
  }
  return cplx(static_cast<double>(x.real()), static_cast<double>(x.imag()));
}

std::vector<double> Polynomial::inclusion_radii(const std::vector<cplx>& z) const {
  const int n = degree();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> r(z.size(), inf);
  if (n < 1 || static_cast<int>(z.size()) != n) return r;
  const double eps = std::numeric_limits<double>::epsilon();
  std::vector<double> w(z.size(), inf);  // upper bounds of |W_i|
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!std::isfinite(z[i].real()) || !std::isfinite(z[i].imag())) return std::vector<double>(z.size(), inf);
    double log_prod = std::log(std::abs(leading()));
    for (std::size_t j = 0; j < z.size(); ++j) {
      if (j == i) continue;
      const double d = std::abs(z[i] - z[j]);
      if (!(d > 0.0)) return std::vector<double>(z.size(), inf);
      log_prod += std::log(d);
    }
    // The rounding of the n products and of the logarithms: a relative (1 + 8 n eps).
    w[i] = std::exp(log_abs_upper(*this, z[i]) - log_prod) * (1.0 + 8.0 * n * eps);
  }
  for (std::size_t i = 0; i < z.size(); ++i) {
    for (double t : {std::max(1.0, n - 1.0), 1.0}) {
      const double ri = w[i] * (1.0 + (n - 1.0) / t);
      bool isolated = std::isfinite(ri);
      for (std::size_t k = 0; k < z.size() && isolated; ++k)
        if (k != i && !(std::abs(z[i] - z[k]) > ri + w[k] * (n - 1.0 + t))) isolated = false;
      if (isolated) {
        r[i] = ri;
        break;
      }
    }
  }
  return r;
}

std::vector<Polynomial::RootCluster> Polynomial::root_clusters() const {
  std::vector<RootCluster> out;
  const int n = degree();
  if (n < 1) return out;
  // Zero roots first: they are exact.
  int z = 0;
  while (c_[static_cast<std::size_t>(z)] == 0.0) ++z;
  if (z > 0) out.push_back({cplx(0.0), z});
  Polynomial p(std::vector<double>(c_.begin() + z, c_.end()));
  const int m = p.degree();
  if (m < 1) return out;
  // Scale s = alpha t so that the constant and leading coefficients match
  // (alpha = geometric mean of the root magnitudes).
  double a = std::pow(std::abs(p[0] / p.leading()), 1.0 / m);
  if (!(a > 0) || !std::isfinite(a)) a = 1.0;
  const Polynomial t = p.scaled(a);
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(m, m);
  for (int i = 1; i < m; ++i) comp(i, i - 1) = 1.0;
  for (int i = 0; i < m; ++i) comp(i, m - 1) = -t[i] / t.leading();
  std::vector<cplx> tr = eigenvalues_balanced(comp);
  for (cplx& r : tr) r = newton_polish(t, r, 8);
  // Repeated roots: groups linked by relative distance, loosest first; a group that
  // rounding does not explain is retried with a tighter link, the rest stay single.
  std::vector<bool> done(tr.size(), false);
  for (double link : {1e-2, 1e-3, 1e-4, 1e-5}) {
    std::vector<int> comp_id(tr.size(), -1);
    int ncomp = 0;
    for (std::size_t i = 0; i < tr.size(); ++i) {
      if (done[i] || comp_id[i] >= 0) continue;
      comp_id[i] = ncomp;
      std::vector<std::size_t> stack{i};  // flood fill (single linkage)
      while (!stack.empty()) {
        const std::size_t l = stack.back();
        stack.pop_back();
        for (std::size_t j = 0; j < tr.size(); ++j) {
          if (done[j] || comp_id[j] >= 0) continue;
          if (std::abs(tr[j] - tr[l]) <= link * std::max(std::abs(tr[j]), std::abs(tr[l]))) {
            comp_id[j] = ncomp;
            stack.push_back(j);
          }
        }
      }
      ++ncomp;
    }
    // Tighter links only split these groups: when none has two members, none will.
    if (ncomp == static_cast<int>(std::count(done.begin(), done.end(), false))) break;
    for (int c = 0; c < ncomp; ++c) {
      std::vector<cplx> members;
      for (std::size_t i = 0; i < tr.size(); ++i)
        if (comp_id[i] == c) members.push_back(tr[i]);
      if (members.size() < 2) continue;
      cplx root;
      if (!verify_cluster(t, members, &root)) continue;
      for (std::size_t i = 0; i < tr.size(); ++i)
        if (comp_id[i] == c) done[i] = true;
      out.push_back({root * a, static_cast<int>(members.size())});
    }
  }
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (done[i]) continue;
    cplx r = tr[i];
    if (std::abs(r.imag()) <= 1e-14 * std::abs(r)) r = cplx(r.real(), 0.0);
    out.push_back({r * a, 1});
  }
  return out;
}

std::vector<cplx> Polynomial::roots() const {
  std::vector<cplx> out;
  for (const RootCluster& c : root_clusters())
    for (int k = 0; k < c.multiplicity; ++k) out.push_back(c.value);
  return out;
}

}  // namespace rgeso
