// Margins, modulus margin and ||G_d^y||_inf of GESO/RGESO loops against an independent
// first-principles model built inside this test:
//  - the observer from its time-domain equations (the paper's (2)-(3) with the resonant
//    term (6)-(7) as an extra injection, below), not from the transfer-function pieces
//    (Pa, Bd, Bn, Cd, ...) that the tool evaluates;
//  - the control law (19) with the measured or observed states;
//  - the plant as a cascade of first- and second-order sections from its poles and zeros;
//  - L(jw), 1 + L and G_d^y(jw) from complex LU solves of the assembled state space;
//  - every crossing bracketed on a very dense grid (4000 points per decade plus 4001
//    linear points across each narrow resonance) and refined by bisection; extrema refined
//    by golden-section search.
//
// Observer (n_o plant states and m extended states, M = n_o + m): the chain
// xi = (x_{n-n_o+1}, ..., x_n, f, ..., f^(m-1)) obeys xi' = A xi + B_u u + e_M f^(m) with
// A the shift matrix and B_u = b0 e_{n_o} (none for n_o = 0); its measured quantity is
// xi_1 = y^(n-n_o) (f = y^(n) - b0 u for n_o = 0). The observer is
//   xi_hat' = A xi_hat + B_u u + L e + e_M v,   e = xi_1 - xi_hat_1,   v = R(s) e,
// L from (s + w_o)^M. The error then obeys s xi~_M = s^m F - l_M e - v, hence
// (D_L + R) e = s^m F and xi~_j = s^m P_j F / (D_L + R): (6). When xi_1 = d/dt y^(q-1)
// is not measured, the variable change z = x_o - G y^(q-1) removes the derivative.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "observer/analysis.h"
#include "observer/loop.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

using test::Close;
using Cx = std::complex<double>;
using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;
constexpr double kPi = 3.14159265358979323846;

// --- Plant: gain prod (s - z) / prod (s - p), conjugate pairs given once (Im > 0). ---
struct PlantSpec {
  double gain = 1.0;
  std::vector<Cx> zeros;  // each complex entry stands for the pair
  std::vector<Cx> poles;
};

Polynomial factor(Cx r) {
  if (r.imag() == 0.0) return Polynomial({-r.real(), 1.0});
  return Polynomial({std::norm(r), -2.0 * r.real(), 1.0});
}

Polynomial poly_of(const std::vector<Cx>& roots, double gain) {
  Polynomial p = Polynomial::constant(gain);
  for (const Cx& r : roots) p = p * factor(r);
  return p;
}

struct Block {  // x' = A x + B u, y = C x + D u (single input and output)
  MatX A, B, C, D;
};

// A proper section num/den (deg den <= 2) in controllable canonical form.
Block section(const Polynomial& num, const Polynomial& den) {
  const int n = den.degree();
  Block b;
  const double a = den.leading();
  std::vector<double> nc(static_cast<std::size_t>(n) + 1, 0.0);
  for (int k = 0; k <= num.degree(); ++k) nc[static_cast<std::size_t>(k)] = num[k] / a;
  const double d = nc[static_cast<std::size_t>(n)];
  b.A = MatX::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) b.A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) b.A(n - 1, j) = -den[j] / a;
  b.B = MatX::Zero(n, 1);
  b.B(n - 1, 0) = 1.0;
  b.C = MatX::Zero(1, n);
  for (int j = 0; j < n; ++j) b.C(0, j) = nc[static_cast<std::size_t>(j)] - d * den[j] / a;
  b.D = MatX::Constant(1, 1, d);
  return b;
}

Block series(const Block& first, const Block& second) {  // second after first
  const auto n1 = first.A.rows(), n2 = second.A.rows();
  Block b;
  b.A = MatX::Zero(n1 + n2, n1 + n2);
  b.A.topLeftCorner(n1, n1) = first.A;
  b.A.bottomRightCorner(n2, n2) = second.A;
  b.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  b.B = MatX(n1 + n2, 1);
  b.B << first.B, second.B * first.D;
  b.C = MatX(1, n1 + n2);
  b.C << second.D * first.C, second.C;
  b.D = second.D * first.D;
  return b;
}

Block plant_block(const PlantSpec& p) {
  // Pair each zero factor with a pole factor of at least its degree.
  std::vector<Polynomial> dens, nums;
  for (const Cx& r : p.poles) dens.push_back(factor(r));
  std::sort(dens.begin(), dens.end(), [](const Polynomial& x, const Polynomial& y) { return x.degree() > y.degree(); });
  nums.assign(dens.size(), Polynomial::constant(1.0));
  std::vector<Polynomial> zf;
  for (const Cx& r : p.zeros) zf.push_back(factor(r));
  std::sort(zf.begin(), zf.end(), [](const Polynomial& x, const Polynomial& y) { return x.degree() > y.degree(); });
  for (const Polynomial& z : zf) {
    bool placed = false;
    for (std::size_t i = 0; i < dens.size() && !placed; ++i)
      if (nums[i].degree() + z.degree() <= dens[i].degree() && nums[i].degree() == 0) {
        nums[i] = z;
        placed = true;
      }
    if (!placed) throw std::runtime_error("plant spec: cannot pair zeros with poles");
  }
  // Strictly proper sections first (so the overall D is an exact product with a zero).
  Block b = section(nums[0] * p.gain, dens[0]);
  for (std::size_t i = 1; i < dens.size(); ++i) b = series(b, section(nums[i], dens[i]));
  return b;
}

// --- The case: plant, structure and observer design. ---
struct Case {
  std::string name;
  PlantSpec plant;
  double b0 = 1.0;
  int n = 2, q = 1;
  std::vector<double> k;      // gains k_1..k_n
  ObserverType type = ObserverType::geso;
  int n_o = 2, m = 1;
  StateFeedback feedback = StateFeedback::measured;
  double omega_o = 100.0;
  std::vector<Resonance> res;
  std::vector<FrequencyFeature> narrow;  // (w, half-width) of plant modes to grid densely
};

double binom(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// The controller Y = (y, ..., y^(q-1)) -> u as z' = Az z + Bz Y, u = Cz z + Dz Y.
struct Controller {
  MatX Az, Bz, Cz, Dz;
};

Controller controller_from_observer(const Case& c) {
  const int n = c.n, q = c.q, no = c.n_o, m = c.m, M = no + m;
  const int N2 = 2 * static_cast<int>(c.type == ObserverType::rgeso ? c.res.size() : 0);
  const int nx = M + N2;
  // Chain.
  MatX A = MatX::Zero(M, M);
  for (int i = 0; i + 1 < M; ++i) A(i, i + 1) = 1.0;
  VecX Bu = VecX::Zero(M);
  if (no >= 1) Bu(no - 1) = c.b0;
  VecX L(M);
  for (int k = 1; k <= M; ++k) L(k - 1) = binom(M, k) * std::pow(c.omega_o, k);
  // Resonant filter v = R(s) e: cascade of 1 + (zn - zd) s / (s^2 + zd s + w^2).
  MatX Ar = MatX::Zero(N2, N2), Br = MatX::Zero(N2, 1), Cr = MatX::Zero(1, N2);
  double Dr = 0.0;
  if (N2 > 0) {
    Block r;
    bool first = true;
    for (const auto& s : c.res) {
      Block b;
      b.A = MatX(2, 2);
      b.A << 0.0, 1.0, -s.omega * s.omega, -s.zeta_d;
      b.B = MatX(2, 1);
      b.B << 0.0, 1.0;
      b.C = MatX(1, 2);
      b.C << 0.0, s.zeta_n - s.zeta_d;
      b.D = MatX::Constant(1, 1, 1.0);
      r = first ? b : series(r, b);
      first = false;
    }
    Ar = r.A;
    Br = r.B;
    Cr = r.C;
    Dr = r.D(0, 0);
  }
  // x_o = (xi_hat, x_r): x_o' = F x_o + G ytil + Gu u, with e = ytil - xi_hat_1.
  MatX F = MatX::Zero(nx, nx);
  VecX G = VecX::Zero(nx), Gu = VecX::Zero(nx);
  VecX eM = VecX::Zero(M);
  eM(M - 1) = 1.0;
  F.topLeftCorner(M, M) = A;
  F.block(0, 0, M, 1) -= L + eM * Dr;
  if (N2 > 0) {
    F.topRightCorner(M, N2) = eM * Cr;
    F.bottomRightCorner(N2, N2) = Ar;
    F.block(M, 0, N2, 1) -= Br;
    G.tail(N2) = Br.col(0);
  }
  G.head(M) = L + eM * Dr;
  Gu.head(M) = Bu;
  // ytil = y^(d), d = n - n_o (minus b0 u when n_o = 0): measured if d <= q - 1, else
  // d = q and x_o = z + G y^(q-1).
  const int d = n - no;
  MatX Ey = MatX::Zero(nx, q), Gy = MatX::Zero(nx, q);
  VecX Gu2 = Gu;
  if (d <= q - 1) {
    Gy.col(d) = G;
  } else {
    if (d != q) throw std::runtime_error("observer: y^(n - n_o) is neither measured nor one derivative away");
    Ey.col(q - 1) = G;
    Gy = F * Ey;
    if (no == 0) Gu2 -= c.b0 * G;
  }
  // Control law (19) with r = 0: b0 u = -(sum_{i<=p} k_i y^(i-1) + sum_{i>p} k_i x_hat_i + f_hat).
  const int p = c.feedback == StateFeedback::measured ? q : n - no;
  MatX Ky = MatX::Zero(1, q), Kx = MatX::Zero(1, nx);
  for (int i = 1; i <= n; ++i) {
    if (i <= p) Ky(0, i - 1) += c.k[static_cast<std::size_t>(i - 1)];
    else Kx(0, i - (n - no) - 1) += c.k[static_cast<std::size_t>(i - 1)];
  }
  Kx(0, no) += 1.0;  // f_hat = xi_hat_{n_o + 1}
  // u = Kz x_o... with x_o = z + Ey Y.
  const MatX Kz = -Kx / c.b0, KY = -(Ky + Kx * Ey) / c.b0;
  Controller ctl;
  ctl.Az = F + Gu2 * Kz;
  ctl.Bz = Gy + Gu2 * KY;
  ctl.Cz = Kz;
  ctl.Dz = KY;
  return ctl;
}

// --- Open loop (broken at the plant input) and closed loop. ---
struct Model {
  MatX Aol, Bol, Col;  // u_in -> u_out; L = -u_out / u_in
  MatX Acl, Bd, Cy;    // d at the plant input -> y
};

Model assemble(const Case& c) {
  const Block P = plant_block(c.plant);
  if (P.D(0, 0) != 0.0) throw std::runtime_error("plant must be strictly proper");
  const Controller K = controller_from_observer(c);
  const auto np = P.A.rows(), nz = K.Az.rows();
  MatX Y(c.q, np);  // y^(k) = C A^k x (relative degree >= q)
  MatX row = P.C;
  for (int k = 0; k < c.q; ++k) {
    Y.row(k) = row;
    row = row * P.A;
  }
  Model md;
  md.Aol = MatX::Zero(np + nz, np + nz);
  md.Aol.topLeftCorner(np, np) = P.A;
  md.Aol.bottomLeftCorner(nz, np) = K.Bz * Y;
  md.Aol.bottomRightCorner(nz, nz) = K.Az;
  md.Bol = MatX::Zero(np + nz, 1);
  md.Bol.topRows(np) = P.B;
  md.Col = MatX(1, np + nz);
  md.Col << K.Dz * Y, K.Cz;
  md.Acl = md.Aol + md.Bol * md.Col;
  md.Bd = md.Bol;
  md.Cy = MatX::Zero(1, np + nz);
  md.Cy.leftCols(np) = P.C;
  return md;
}

Cx transfer(const MatX& A, const MatX& B, const MatX& C, double w) {
  const auto n = A.rows();
  Eigen::MatrixXcd M = -A.cast<Cx>();
  for (Eigen::Index i = 0; i < n; ++i) M(i, i) += Cx(0.0, w);
  const Eigen::VectorXcd x = M.partialPivLu().solve(B.cast<Cx>().col(0));
  return (C.cast<Cx>() * x)(0);
}

// --- Dense-grid crossings and extrema. ---
struct Reference {
  std::vector<double> gain_w, pm_deg, phase_w, gm_db;
  double modulus_margin = INFINITY, gdy_peak = 0.0;
  bool stable = true;
};

double bisect(const std::function<double(double)>& f, double a, double b) {  // in log w
  double fa = f(a);
  for (int it = 0; it < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++it) {
    const double c = 0.5 * (a + b), fc = f(c);
    if ((fc < 0) == (fa < 0)) {
      a = c;
      fa = fc;
    } else {
      b = c;
    }
  }
  return 0.5 * (a + b);
}

double golden_max(const std::function<double(double)>& f, double a, double b) {  // returns max value
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
  }
  return std::max(f1, f2);
}

Reference reference(const Case& c) {
  const Model md = assemble(c);
  Reference ref;
  const Eigen::EigenSolver<MatX> es(md.Acl, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (!(es.eigenvalues()(i).real() < 0.0)) ref.stable = false;
  auto L = [&](double lw) { return -transfer(md.Aol, md.Bol, md.Col, std::exp(lw)); };
  auto G = [&](double lw) { return transfer(md.Acl, md.Bd, md.Cy, std::exp(lw)); };
  // Span: three decades beyond every frequency the case names.
  double lo = c.omega_o, hi = c.omega_o;
  auto span = [&](double w) {
    if (w > 0) {
      lo = std::min(lo, w);
      hi = std::max(hi, w);
    }
  };
  for (const Cx& r : c.plant.poles) span(std::abs(r));
  for (const Cx& r : c.plant.zeros) span(std::abs(r));
  span(std::abs(c.k.back()));  // ~ the control bandwidth
  span(std::pow(std::abs(c.k.front()), 1.0 / c.n));
  for (const auto& r : c.res) span(r.omega);
  std::vector<double> lw;
  const double a = std::log(lo) - 3 * std::log(10.0), b = std::log(hi) + 3 * std::log(10.0);
  const int n = static_cast<int>((b - a) / std::log(10.0) * 4000);
  for (int i = 0; i <= n; ++i) lw.push_back(a + (b - a) * i / n);
  std::vector<FrequencyFeature> narrow = c.narrow;
  for (const auto& r : c.res) narrow.push_back({r.omega, 0.5 * r.zeta_d});
  for (const auto& f : narrow)
    for (int i = -2000; i <= 2000; ++i) {
      const double w = f.omega + 50.0 * f.halfwidth * i / 2000.0;
      if (w > 0) lw.push_back(std::log(w));
    }
  std::sort(lw.begin(), lw.end());
  std::vector<Cx> l(lw.size()), g(lw.size());
  for (std::size_t i = 0; i < lw.size(); ++i) {
    l[i] = L(lw[i]);
    g[i] = G(lw[i]);
  }
  auto lg = [&](double x) { return std::log(std::abs(L(x))); };
  auto im = [&](double x) { const Cx v = L(x); return v.imag() / std::abs(v); };
  for (std::size_t i = 0; i + 1 < lw.size(); ++i) {
    if ((std::abs(l[i]) < 1.0) != (std::abs(l[i + 1]) < 1.0)) {
      const double x = bisect(lg, lw[i], lw[i + 1]);
      ref.gain_w.push_back(std::exp(x));
      double pm = 180.0 + std::arg(L(x)) * 180.0 / kPi;
      if (pm > 180.0) pm -= 360.0;
      ref.pm_deg.push_back(pm);
    }
    if ((l[i].imag() < 0.0) != (l[i + 1].imag() < 0.0)) {
      const double x = bisect(im, lw[i], lw[i + 1]);
      const Cx v = L(x);
      if (v.real() < 0.0) {
        ref.phase_w.push_back(std::exp(x));
        ref.gm_db.push_back(-20.0 * std::log10(std::abs(v)));
      }
    }
  }
  // Extrema: min |1 + L| and max |G_d^y| refined around every local extremum.
  auto one_plus = [&](double x) { return -std::abs(1.0 + L(x)); };
  auto gabs = [&](double x) { return std::abs(G(x)); };
  double mm = std::min(std::abs(1.0 + l.front()), std::abs(1.0 + l.back()));
  double gp = std::max(std::abs(g.front()), std::abs(g.back()));
  for (std::size_t i = 1; i + 1 < lw.size(); ++i) {
    const double v = std::abs(1.0 + l[i]);
    if (v <= std::abs(1.0 + l[i - 1]) && v <= std::abs(1.0 + l[i + 1])) mm = std::min(mm, -golden_max(one_plus, lw[i - 1], lw[i + 1]));
    const double u = std::abs(g[i]);
    if (u >= std::abs(g[i - 1]) && u >= std::abs(g[i + 1])) gp = std::max(gp, golden_max(gabs, lw[i - 1], lw[i + 1]));
  }
  // w -> inf: the open loop u_in -> u_out has no direct term (strictly proper plant), so
  // L(j inf) = 0 and |1 + L| -> 1; G_d^y -> 0.
  if (md.Col.cols() > 0) mm = std::min(mm, 1.0);
  ref.modulus_margin = mm;
  ref.gdy_peak = gp;
  return ref;
}

LoopStructure structure_of(const Case& c) {
  LoopStructure s;
  s.plant_num = poly_of(c.plant.zeros, c.plant.gain);
  s.plant_den = poly_of(c.plant.poles, 1.0);
  s.b0 = c.b0;
  s.n = c.n;
  s.q = c.q;
  s.k = c.k;
  s.observer = c.type;
  s.n_o = c.n_o;
  s.m = c.m;
  s.feedback = c.feedback;
  return s;
}

ObserverDesign design_of(const Case& c) {
  ObserverDesign d;
  d.omega_o = c.omega_o;
  if (c.type == ObserverType::rgeso) d.resonances = c.res;
  return d;
}

std::string describe(const std::vector<double>& v) {
  std::ostringstream o;
  o.precision(10);
  for (double x : v) o << x << ' ';
  return o.str();
}

// Named tolerance: the issue's 1e-6 relative; the absolute floors (1e-6 deg, 1e-6 dB)
// cover margins near zero.
constexpr double kRel = 1e-6;

void check(const Case& c) {
  SCOPED_TRACE(c.name);
  const Reference ref = reference(c);
  const ClosedLoop loop(structure_of(c), design_of(c));
  const LoopAnalysis a = analyse(loop);
  EXPECT_EQ(a.poles.stable, ref.stable);
  std::printf("[%s] %s, %zu gain / %zu phase crossings, GM %s dB, PM %s deg, modulus margin %.6g\n", c.name.c_str(),
              ref.stable ? "stable" : "UNSTABLE", ref.gain_w.size(), ref.phase_w.size(),
              a.margins.gain_margin_db ? std::to_string(*a.margins.gain_margin_db).c_str() : "null",
              a.margins.phase_margin_deg ? std::to_string(*a.margins.phase_margin_deg).c_str() : "none", ref.modulus_margin);
  const Margins& m = a.margins;
  ASSERT_EQ(m.gain_crossings.size(), ref.gain_w.size()) << "reference gain crossings: " << describe(ref.gain_w);
  for (std::size_t i = 0; i < ref.gain_w.size(); ++i) {
    EXPECT_TRUE(Close(m.gain_crossings[i].frequency, ref.gain_w[i], kRel));
    EXPECT_TRUE(Close(m.gain_crossings[i].phase_margin_deg, ref.pm_deg[i], kRel, 1e-6));
  }
  std::vector<double> tool_phase;
  for (const auto& x : m.phase_crossings) tool_phase.push_back(x.frequency);
  ASSERT_EQ(m.phase_crossings.size(), ref.phase_w.size())
      << "reference phase crossings: " << describe(ref.phase_w) << "; tool: " << describe(tool_phase);
  for (std::size_t i = 0; i < ref.phase_w.size(); ++i) {
    EXPECT_TRUE(Close(m.phase_crossings[i].frequency, ref.phase_w[i], kRel));
    EXPECT_TRUE(Close(m.phase_crossings[i].gain_margin_db, ref.gm_db[i], kRel, 1e-6));
  }
  // Reported values from the reference lists (docs/margins.md conventions).
  if (ref.phase_w.empty()) {
    EXPECT_FALSE(m.gain_margin_db.has_value());
  } else {
    std::size_t best = 0;
    for (std::size_t i = 1; i < ref.gm_db.size(); ++i)
      if (std::abs(ref.gm_db[i]) < std::abs(ref.gm_db[best])) best = i;
    ASSERT_TRUE(m.gain_margin_db.has_value());
    EXPECT_TRUE(Close(*m.gain_margin_db, ref.gm_db[best], kRel, 1e-6));
    EXPECT_TRUE(Close(*m.gain_margin_frequency, ref.phase_w[best], kRel));
  }
  if (ref.gain_w.empty()) {
    EXPECT_FALSE(m.phase_margin_deg.has_value());
    EXPECT_FALSE(m.delay_margin_s.has_value());
  } else {
    std::size_t best = 0;
    double dm = INFINITY;
    for (std::size_t i = 0; i < ref.pm_deg.size(); ++i) {
      if (std::abs(ref.pm_deg[i]) < std::abs(ref.pm_deg[best])) best = i;
      const double pm = ref.pm_deg[i] < 0 ? ref.pm_deg[i] + 360.0 : ref.pm_deg[i];
      dm = std::min(dm, pm * kPi / 180.0 / ref.gain_w[i]);
    }
    ASSERT_TRUE(m.phase_margin_deg.has_value());
    EXPECT_TRUE(Close(*m.phase_margin_deg, ref.pm_deg[best], kRel, 1e-6));
    EXPECT_TRUE(Close(*m.crossover_frequency, ref.gain_w[best], kRel));
    EXPECT_TRUE(Close(*m.delay_margin_s, dm, kRel));
  }
  EXPECT_TRUE(Close(1.0 / a.sensitivity_peak.gain, ref.modulus_margin, kRel));
  EXPECT_TRUE(Close(a.gdy_peak.gain, ref.gdy_peak, kRel));
}

std::vector<double> chain_gains(int n, double wc) { return controller_gains_from_bandwidth(n, wc, 0.0); }

TEST(IndependentMargins, IssueConfigN3RepeatedControllerRootsHasNoPhaseCrossing) {
  // The issue's config: K from (s + 10)^3, a plant with an integrator.
  Case c;
  c.name = "n3 q3 geso n_o=0 m=1, bandwidth (repeated roots), integrator";
  c.plant = {5000.0, {}, {Cx(0.0), Cx(-40.0), Cx(-60.0)}};
  c.b0 = 5000.0;
  c.n = 3;
  c.q = 3;
  c.k = chain_gains(3, 10.0);
  c.n_o = 0;
  c.m = 1;
  c.omega_o = 50.0;
  check(c);
}

TEST(IndependentMargins, Q1Loops) {
  std::vector<Case> cs;
  {
    Case c;  // lightly damped plant mode (zeta 0.05 at 30 rad/s)
    c.name = "q1 n2 geso m=1, lightly damped plant";
    c.plant = {900.0, {}, {std::polar(30.0, kPi - std::acos(0.05))}};
    c.narrow = {{30.0, 1.5}};
    c.b0 = 900.0;
    c.k = {400.0, 28.0};
    c.n_o = 2;
    c.omega_o = 150.0;
    cs.push_back(c);
  }
  {
    Case c;  // integrator in the plant, m = 2: double integrator at low frequency... plus resonance
    c.name = "q1 n2 rgeso m=2, integrating plant";
    c.plant = {50.0, {}, {Cx(0.0), Cx(-5.0)}};
    c.b0 = 40.0;
    c.k = {100.0, 20.0};
    c.type = ObserverType::rgeso;
    c.n_o = 2;
    c.m = 2;
    c.omega_o = 60.0;
    c.res = {{25.0, 20.0, 0.5}};
    cs.push_back(c);
  }
  {
    Case c;  // open-loop unstable plant
    c.name = "q1 n2 geso m=1, unstable plant";
    c.plant = {300.0, {}, {Cx(2.0), Cx(-20.0)}};
    c.b0 = 300.0;
    c.k = {900.0, 60.0};
    c.n_o = 2;
    c.omega_o = 200.0;
    cs.push_back(c);
  }
  {
    Case c;  // n = 3, q = 1, two resonances, zero in the plant
    c.name = "q1 n3 rgeso m=1, two resonances";
    c.plant = {2000.0, {Cx(-30.0)}, {Cx(-2.0), Cx(-5.0), std::polar(40.0, kPi - std::acos(0.3))}};
    c.b0 = 2000.0 / 40.0 * 1.2;
    c.n = 3;
    c.k = chain_gains(3, 8.0);
    c.type = ObserverType::rgeso;
    c.n_o = 3;
    c.m = 1;
    c.omega_o = 80.0;
    c.res = {{15.0, 30.0, 0.3}, {45.0, 60.0, 0.8}};
    cs.push_back(c);
  }
  {
    Case c;  // observer feedback mode, m = 2, chain plant with a double integrator
    c.name = "q1 n2 geso m=2 observer feedback, double integrator";
    c.plant = {10.0, {}, {Cx(0.0), Cx(0.0)}};
    c.b0 = 12.0;
    c.k = {25.0, 10.0};
    c.n_o = 2;
    c.m = 2;
    c.feedback = StateFeedback::observer;
    c.omega_o = 40.0;
    cs.push_back(c);
  }
  {
    Case c;  // the plant is the model b0/s^2: Gc = (s + w_o)^3 (s + w_c)^2, repeated poles
    c.name = "q1 n2 geso m=1, plant equal to the model (repeated closed-loop poles)";
    c.plant = {50.0, {}, {Cx(0.0), Cx(0.0)}};
    c.b0 = 50.0;
    c.k = {100.0, 20.0};
    c.n_o = 2;
    c.omega_o = 60.0;
    cs.push_back(c);
  }
  for (const Case& c : cs) check(c);
}

TEST(IndependentMargins, N3Loops) {
  std::vector<Case> cs;
  {
    Case c;  // reduced observer (chain output y' measured), double integrator plant, m = 2
    c.name = "n3 q2 rgeso n_o=2 m=2, double integrator";
    c.plant = {400.0, {}, {Cx(0.0), Cx(0.0), Cx(-10.0)}};
    c.b0 = 400.0;
    c.n = 3;
    c.q = 2;
    c.k = chain_gains(3, 6.0);
    c.type = ObserverType::rgeso;
    c.n_o = 2;
    c.m = 2;
    c.omega_o = 40.0;
    c.res = {{20.0, 10.0, 0.2}};
    cs.push_back(c);
  }
  {
    Case c;  // observer feedback mode, lightly damped mode (zeta 0.02 at 120 rad/s)
    c.name = "n3 q2 geso n_o=2 m=1 observer feedback, lightly damped plant";
    c.plant = {3.0e5, {}, {Cx(-5.0), std::polar(120.0, kPi - std::acos(0.02))}};
    c.narrow = {{120.0, 2.4}};
    c.b0 = 3.0e5 / 14400.0;
    c.n = 3;
    c.q = 2;
    c.k = chain_gains(3, 4.0);
    c.n_o = 2;
    c.m = 1;
    c.feedback = StateFeedback::observer;
    c.omega_o = 30.0;
    cs.push_back(c);
  }
  {
    Case c;  // n_o = 0 with m = 2 on a plant without an integrator: L ~ 1/s^2 at low w
    c.name = "n3 q3 geso n_o=0 m=2";
    c.plant = {6000.0, {}, {Cx(-3.0), Cx(-20.0), Cx(-50.0)}};
    c.b0 = 6000.0;
    c.n = 3;
    c.q = 3;
    c.k = chain_gains(3, 12.0);
    c.n_o = 0;
    c.m = 2;
    c.omega_o = 90.0;
    cs.push_back(c);
  }
  {
    Case c;  // unstable closed loop: observer far too fast for the unmodelled lag
    c.name = "n3 q1 geso m=1, unstable closed loop";
    c.plant = {2.0e4, {}, {Cx(-1.0), Cx(-20.0), Cx(-1000.0)}};
    c.b0 = 2.0e4 / 1000.0;
    c.n = 3;
    c.k = chain_gains(3, 30.0);
    c.n_o = 3;
    c.m = 1;
    c.omega_o = 400.0;
    cs.push_back(c);
  }
  for (const Case& c : cs) check(c);
}

TEST(IndependentMargins, PaperVcmTable4) {
  // The VCM of Section 6 with the Table 4 RGESO design: q = n = 2, n_o = 0, m = 1.
  Case c;
  c.name = "vcm table 4";
  const double p1 = test::kP1, p2 = test::kP2;
  const double disc = std::sqrt(p1 * p1 - 4 * p2);
  c.plant = {test::kB0, {}, {Cx(-0.5 * (p1 - disc)), Cx(-0.5 * (p1 + disc))}};
  c.b0 = test::kB0;
  c.n = 2;
  c.q = 2;
  c.k = {20 * test::kB0, 0.2 * test::kB0};
  c.type = ObserverType::rgeso;
  c.n_o = 0;
  c.m = 1;
  c.omega_o = 712.19;
  c.res = test::table4_design().resonances;
  check(c);
}


// Seeded random loops over the whole structure space: n = 1..3, every valid q and n_o,
// m = 1, 2, GESO and RGESO (1-2 resonances), measured or observed states, plants with
// integrators, unstable poles, lightly damped modes and zeros, K from the bandwidth
// (repeated roots) or from distinct roots. RGESO_TEST_SEED and RGESO_TEST_COUNT override.
TEST(IndependentMargins, SeededRandomLoops) {
  const auto seed = static_cast<unsigned>(test::test_seed(20261214));
  const int count = test::test_count(24);
  std::mt19937 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto logu = [&](double a, double b) { return std::exp(uni(std::log(a), std::log(b))); };
  auto pick = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  for (int trial = 0; trial < count; ++trial) {
    Case c;
    c.n = pick(1, 3);
    c.q = pick(1, c.n);
    c.n_o = pick(c.n - c.q, c.n);
    c.m = pick(1, 2);
    c.feedback = pick(0, 1) ? StateFeedback::measured : StateFeedback::observer;
    const double wc = logu(1.0, 50.0);
    // Plant: relative degree n or n + 1 (an unmodelled lag), at most one zero.
    const int rel = c.n + pick(0, 1), nz = pick(0, 1);
    int slots = rel + nz;
    while (slots > 0) {
      const double u = uni(0.0, 1.0);
      if (u < 0.15) {
        c.plant.poles.push_back(0.0);
        --slots;
      } else if (u < 0.25) {
        c.plant.poles.push_back(logu(0.2, 5.0));  // unstable
        --slots;
      } else if (u < 0.45 && slots >= 2) {
        const double w = logu(0.5, 20.0) * wc, z = logu(0.005, 0.1);
        c.plant.poles.push_back(std::polar(w, kPi - std::acos(z)));
        c.narrow.push_back({w, z * w});
        slots -= 2;
      } else {
        c.plant.poles.push_back(-logu(0.05, 20.0) * wc);
        --slots;
      }
    }
    if (nz) c.plant.zeros.push_back(-logu(0.5, 50.0) * wc);
    // High-frequency gain g: Gp ~ g / s^rel; b0 within a factor 2 of it (for rel = n).
    const double g = logu(0.1, 1e4) * std::pow(wc, rel);
    c.plant.gain = g;
    c.b0 = (rel == c.n ? g : g / (logu(1.0, 20.0) * wc)) * logu(0.5, 2.0);
    if (pick(0, 1)) {
      c.k = controller_gains_from_bandwidth(c.n, wc, 0.7);
    } else {
      std::vector<cplx> kr;
      kr.reserve(c.n);
      for (int i = 0; i < c.n; ++i) kr.push_back(-wc * logu(0.5, 2.0));
      const Polynomial kp = Polynomial::from_roots(kr);
      c.k.assign(kp.coefficients().begin(), kp.coefficients().end() - 1);
    }
    c.omega_o = wc * logu(2.0, 20.0);
    if (pick(0, 1)) {
      c.type = ObserverType::rgeso;
      for (int i = pick(1, 2); i > 0; --i) {
        const double w = wc * logu(0.3, 5.0), zd = w * logu(0.002, 0.05);
        c.res.push_back({w, zd * logu(5.0, 200.0), zd});
      }
    }
    std::ostringstream o;
    o << "seed " << seed << " trial " << trial << ": n " << c.n << " q " << c.q << " n_o " << c.n_o << " m " << c.m
      << (c.type == ObserverType::rgeso ? " rgeso" : " geso") << " wc " << wc << " w_o " << c.omega_o;
    c.name = o.str();
    check(c);
  }
}

}  // namespace
}  // namespace rgeso
