#include "digital/sampled_problem.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"

namespace rgeso::digital {

using implementation::SampledLoop;

namespace {

// Central-difference step in ln units: the values carry ~1e-10 dB of rounding (the
// discretisation of lightly damped sections), so a smaller step amplifies it.
constexpr double kStep = 1e-5;

double db(cplx g) { return 20.0 * std::log10(std::abs(g)); }

}  // namespace

SampledPoint::SampledPoint(ClosedLoop l, implementation::DiscreteController c, const DiscreteStateSpace& plant)
    : loop(std::move(l)), controller(std::move(c)) {
  sampled.controller = &controller;
  sampled.plant = plant;
}

double goal_limit_db(ConstraintKind kind, const Spec& s) {
  switch (kind) {
    case ConstraintKind::modulus_margin: return -20.0 * std::log10(*s.modulus_margin_min);
    case ConstraintKind::disk_margin: return -20.0 * std::log10(*s.disk_margin_min);
    default: return s.hinf_db.value_or(0.0);
  }
}

double response_db(const SampledLoop& loop, ConstraintKind kind, double w) {
  switch (kind) {
    case ConstraintKind::modulus_margin: return db(loop.sensitivity(w));
    case ConstraintKind::disk_margin: return db(loop.sensitivity(w) - 0.5);
    default: return db(loop.gdy(w));
  }
}

double point_gain_db(const SampledLoop& loop, const tuning::GainPoint& p, double* at) {
  const double wn = M_PI / loop.controller->sample_time;
  if (!(p.track > 0.0)) {
    if (at) *at = p.frequency;
    return response_db(loop, p.kind, p.frequency);
  }
  const double c = std::log(p.frequency);
  const double lo = c - p.track, hi = std::min(c + p.track, std::log(wn));
  const auto f = [&](double lw) { return response_db(loop, p.kind, std::exp(lw)); };
  double fmax = 0.0;
  const double lw = lo < hi ? brent_maximise(f, lo, hi, &fmax, 1e-10) : hi;
  if (!(lo < hi)) fmax = f(hi);
  if (at) *at = std::exp(lw);
  return fmax;
}

tuning::CrossingValue crossing_value(const SampledLoop& loop, const tuning::CrossingGoal& c) {
  tuning::CrossingValue v;
  const double wn = M_PI / loop.controller->sample_time;
  const double centre = std::log(c.frequency);
  const double lo = centre - c.track, hi = std::min(centre + c.track, std::log(wn) - 1e-9);
  if (!(lo < hi)) return v;
  const bool phase = c.kind == ConstraintKind::gain_margin;
  // Gain crossing: ln|L| = 0. Phase crossing: Im L / |L| = 0 with Re L < 0.
  const auto f = [&](double lw) {
    const cplx L = loop.loop(std::exp(lw));
    return phase ? L.imag() / std::abs(L) : std::log(std::abs(L));
  };
  const auto admissible = [&](double lw) { return !phase || loop.loop(std::exp(lw)).real() < 0.0; };
  // A fixed sampling of the bracket (relative to the row's frequency, not to x), the
  // sign change nearest the centre refined.
  constexpr int kSamples = 24;
  double best = HUGE_VAL, root = 0.0;
  double xa = lo, fa = f(lo);
  for (int k = 1; k <= kSamples; ++k) {
    const double xb = lo + (hi - lo) * k / kSamples, fb = f(xb);
    if (fa * fb <= 0.0 && std::isfinite(fa) && std::isfinite(fb)) {
      const double r = fa == fb ? xa : brent_root(f, xa, xb, fa, fb, 1e-15);
      if (admissible(r) && std::abs(r - centre) < best) {
        best = std::abs(r - centre);
        root = r;
      }
    }
    xa = xb;
    fa = fb;
  }
  if (best == HUGE_VAL) return v;
  const double w = std::exp(root);
  const cplx L = loop.loop(w);
  v.found = true;
  v.frequency = w;
  if (phase) {
    v.margin = -db(L);  // GM (dB)
    v.g = c.limit + c.side * v.margin;
  } else {
    double pm = 180.0 + std::arg(L) * 180.0 / M_PI;  // (0, 360]
    if (pm > 180.0) pm -= 360.0;
    if (c.kind == ConstraintKind::phase_margin) {
      v.margin = pm;
      v.g = c.limit - pm;
    } else {  // delay margin: PM in [0, 360) over the crossing frequency
      const double pm360 = pm < 0.0 ? pm + 360.0 : pm;
      v.margin = pm360 * M_PI / 180.0 / w;
      v.g = 1.0 - v.margin / c.limit;
    }
  }
  return v;
}

SampledProblem::SampledProblem(const tuning::Problem& problem, const implementation::ImplementationOptions& options,
                               double sample_time)
    : problem_(&problem), options_(options), sample_time_(sample_time), design_variables_(problem.lower().size()) {
  const implementation::ImplementationOptions::Delay d = options.delay_at(sample_time);
  plant_ = implementation::plant_zoh(problem.structure(), sample_time, d.fraction);
  stability_target = -(problem.spec().stability_margin);
}

std::unique_ptr<SampledPoint> SampledProblem::at(const ObserverDesign& d, const std::vector<double>& gains) const {
  LoopStructure st = problem_->structure();
  if (!gains.empty()) st.k = gains;
  ClosedLoop loop(st, d);
  implementation::DiscreteController c = implementation::discretise(loop, sample_time_, options_);
  return std::make_unique<SampledPoint>(std::move(loop), std::move(c), plant_);
}

ObserverDesign SampledProblem::design(const std::vector<double>& x) const {
  return problem_->design(std::vector<double>(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(design_variables_)));
}

std::vector<double> SampledProblem::controller_gains(const std::vector<double>& x) const {
  if (x.size() <= design_variables_) return problem_->structure().k;
  std::vector<double> k;
  for (std::size_t i = design_variables_; i < x.size(); ++i) k.push_back(std::exp(x[i]));
  return k;
}

std::unique_ptr<SampledPoint> SampledProblem::at(const std::vector<double>& x) const {
  return at(design(x), controller_gains(x));
}

void SampledProblem::values(const std::vector<double>& x, std::vector<double>& g, std::vector<char>* found) const {
  g.assign(rows(), 0.0);
  if (found) found->assign(rows(), 1);
  const std::unique_ptr<SampledPoint> p = at(x);
  const SampledLoop& sl = p->sampled;
  for (std::size_t j = 0; j < gains.size(); ++j) g[j] = point_gain_db(sl, gains[j]) - (gains[j].limit_db - backoff_db);
  for (std::size_t j = 0; j < crossings.size(); ++j) {
    const tuning::CrossingValue v = crossing_value(sl, crossings[j]);
    g[gains.size() + j] = v.g;
    if (found) (*found)[gains.size() + j] = v.found ? 1 : 0;
  }
  if (stability) {
    const implementation::SampledPoles poles = implementation::sampled_poles(sl);
    g.back() = std::max(poles.s.spectral_abscissa, -1e3 / sample_time_) - stability_target;
  }
}

void SampledProblem::evaluate(const std::vector<double>& x, std::vector<double>& g, std::vector<double>* jac) const {
  std::vector<char> f0;
  values(x, g, &f0);
  if (!jac) return;
  const std::size_t n = x.size(), m = rows();
  jac->assign(m * n, 0.0);
  std::vector<double> gp, gm;
  std::vector<char> fp, fm;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += kStep;
    xm[i] -= kStep;
    values(xp, gp, &fp);
    values(xm, gm, &fm);
    for (std::size_t j = 0; j < m; ++j) {
      double d = 0.0;
      if (fp[j] && fm[j]) d = (gp[j] - gm[j]) / (2.0 * kStep);
      else if (f0[j] && fp[j]) d = (gp[j] - g[j]) / kStep;
      else if (f0[j] && fm[j]) d = (g[j] - gm[j]) / kStep;
      (*jac)[j * n + i] = d;
    }
  }
}

void SampledProblem::add_spec_points() {
  for (const tuning::GainPoint& p : problem_->point_constraints()) gains.push_back(p);
}

void SampledProblem::add_peak_rows(const std::vector<double>& x, double w_lo, int per_decade, double window_db) {
  const Spec& s = problem_->spec();
  std::vector<ConstraintKind> kinds;
  if (s.hinf_db) kinds.push_back(ConstraintKind::hinf);
  if (s.modulus_margin_min) kinds.push_back(ConstraintKind::modulus_margin);
  if (s.disk_margin_min) kinds.push_back(ConstraintKind::disk_margin);
  if (kinds.empty()) return;
  const double wn = nyquist();
  const int n = std::max(2, static_cast<int>(std::ceil(per_decade * std::log10(wn / w_lo))));
  std::vector<double> grid;
  for (int k = 0; k <= n; ++k) grid.push_back(w_lo * std::pow(wn / w_lo, static_cast<double>(k) / n));
  grid.back() = wn;
  const std::unique_ptr<SampledPoint> p = at(x);
  for (ConstraintKind kind : kinds) {
    const double limit = goal_limit_db(kind, s);
    // A finer scan for the local maxima than the fixed rows.
    const int fine = 8 * n;
    std::vector<double> v(static_cast<std::size_t>(fine + 1)), w(v.size());
    for (int k = 0; k <= fine; ++k) {
      w[static_cast<std::size_t>(k)] = std::min(wn, w_lo * std::pow(wn / w_lo, static_cast<double>(k) / fine));
      v[static_cast<std::size_t>(k)] = response_db(p->sampled, kind, w[static_cast<std::size_t>(k)]);
    }
    const double step = std::log(wn / w_lo) / fine;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
      if (v[k] >= v[k - 1] && v[k] >= v[k + 1] && v[k] > limit - window_db) {
        tuning::GainPoint g{kind, -1, w[k], limit, 2.0 * step};
        gains.push_back(g);
      }
    if (v.back() > limit - window_db && v.back() >= v[v.size() - 2])
      gains.push_back({kind, -1, wn, limit, 2.0 * step});
    for (double f : grid) gains.push_back({kind, -1, f, limit});
  }
}

void SampledProblem::set_crossings(const Margins& margins) {
  std::vector<tuning::CrossingGoal> c = problem_->crossing_goals(margins);
  // Only crossings below the Nyquist frequency have a meaning on the sampled loop.
  crossings.clear();
  for (const tuning::CrossingGoal& g : c)
    if (g.frequency < nyquist()) crossings.push_back(g);
}

}  // namespace rgeso::digital
