#include "lti/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"
#include "lti/log_grid.h"

namespace rgeso {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double wrap_deg(double d) {  // into (-180, 180]
  d = std::fmod(d, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}
}  // namespace

std::vector<double> make_grid(const std::vector<FrequencyFeature>& features, const GridOptions& opt) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& f : features) {
    if (!(f.omega > 0.0) || !std::isfinite(f.omega)) continue;
    lo = std::min(lo, f.omega);
    hi = std::max(hi, f.omega);
  }
  if (!(hi > 0.0)) {
    lo = 1.0;
    hi = 1.0;
  }
  const double a = std::log10(lo) - opt.decades_beyond, b = std::log10(hi) + opt.decades_beyond;
  const int n = std::max(2, static_cast<int>(std::ceil((b - a) * opt.points_per_decade)) + 1);
  const std::vector<double> base = log_space(std::pow(10.0, a), std::pow(10.0, b), n);
  static const double offsets[] = {0.0, 0.1, 0.3, 0.6, 1.0, 2.0, 4.0, 10.0, 30.0};
  std::vector<double> local;
  local.reserve(18 * features.size());
  for (const auto& f : features) {
    if (!(f.omega > 0.0) || !std::isfinite(f.omega)) continue;
    if (f.halfwidth > 0.0) {
      for (double o : offsets) {
        const double d = o * f.halfwidth;
        local.push_back(f.omega + d);
        if (f.omega - d > 0) local.push_back(f.omega - d);
      }
    } else {
      for (double o : {0.0, 0.05}) {
        local.push_back(f.omega * (1.0 + o));
        local.push_back(f.omega * (1.0 - o));
      }
    }
  }
  std::sort(local.begin(), local.end());
  std::vector<double> g(base.size() + local.size());
  std::merge(base.begin(), base.end(), local.begin(), local.end(), g.begin());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

std::vector<Sample> sample_adaptive(const Response& g, const std::vector<double>& grid, const GridOptions& opt) {
  std::vector<Sample> out;
  out.reserve(grid.size() * 2);
  const double max_dphi = opt.max_phase_step_deg / kDeg;
  const double max_dlog = opt.max_gain_step_db / 20.0 * std::log(10.0);
  // |arg(b/a)| > max_dphi or |ln|b/a|| > max_dlog, without logarithms or arctangents.
  const double tan2 = std::pow(std::tan(max_dphi), 2), hi2 = std::exp(2 * max_dlog), lo2 = 1.0 / hi2;
  auto needs_split = [&](const Sample& a, const Sample& b) {
    if (a.g == cplx(0.0) || b.g == cplx(0.0)) return false;
    const cplx r = b.g / a.g;
    const double n2 = std::norm(r);
    return r.real() <= 0.0 || r.imag() * r.imag() > tan2 * r.real() * r.real() || n2 > hi2 || n2 < lo2;
  };
  std::vector<Sample> stack;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    Sample s{grid[i], g(grid[i])};
    if (!std::isfinite(s.g.real()) || !std::isfinite(s.g.imag()))
      throw NumericalError("frequency response is not finite at w = " + std::to_string(grid[i]));
    if (out.empty()) {
      out.push_back(s);
      continue;
    }
    // Depth-first bisection of (out.back(), s).
    stack.clear();
    stack.push_back(s);
    while (!stack.empty()) {
      const Sample& left = out.back();
      const Sample right = stack.back();
      if (needs_split(left, right) && right.w - left.w > 1e-13 * right.w) {
        const double wm = std::sqrt(left.w * right.w);
        stack.push_back(Sample{wm, g(wm)});
        if (static_cast<int>(out.size() + stack.size()) > opt.max_points)
          throw NumericalError("frequency sampling exceeded its budget of " + std::to_string(opt.max_points) + " points");
      } else {
        out.push_back(right);
        stack.pop_back();
      }
    }
  }
  return out;
}

Peak peak_gain(const Response& g, const std::vector<Sample>& s) {
  Peak p;
  if (s.empty()) return p;
  for (const auto& x : s) {
    const double a = std::abs(x.g);
    if (a > p.grid_max) {
      p.grid_max = a;
      p.frequency = x.w;
    }
  }
  p.gain = p.grid_max;
  auto f = [&](double lw) { return std::log(std::abs(g(std::exp(lw)))); };
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double a = std::abs(s[i].g);
    if (a >= std::abs(s[i - 1].g) && a >= std::abs(s[i + 1].g)) {
      double fmax = 0.0;
      const double lw = brent_maximise(f, std::log(s[i - 1].w), std::log(s[i + 1].w), &fmax, 1e-14);
      const double val = std::exp(fmax);
      if (val > p.gain) {
        p.gain = val;
        p.frequency = std::exp(lw);
      }
    }
  }
  // The limit w -> 0 (finite only without poles at 0).
  const cplx g0 = g(0.0);
  if (std::isfinite(std::abs(g0)) && std::abs(g0) > p.gain) {
    p.gain = std::abs(g0);
    p.frequency = 0.0;
  }
  return p;
}

Margins compute_margins(const Response& loop, const std::vector<Sample>& s) {
  Margins m;
  if (s.size() < 2) return m;
  // Gain crossings: log|L| changes sign.
  auto lg = [&](double lw) { return std::log(std::abs(loop(std::exp(lw)))); };
  // Phase crossings: L on the negative real axis <=> sin(arg L) = 0 with cos < 0.
  auto sp = [&](double lw) {
    const cplx v = loop(std::exp(lw));
    return v.imag() / std::abs(v);
  };
  auto add_gain = [&](double w, bool tangential) {
    const cplx v = loop(w);
    m.gain_crossings.push_back({w, wrap_deg(180.0 + std::arg(v) * kDeg), tangential});
  };
  auto add_phase = [&](double w, bool tangential) {
    const cplx v = loop(w);
    m.phase_crossings.push_back({w, -20.0 * std::log10(std::abs(v)), tangential});
  };
  constexpr double kTouch = 1e-9;  // |log|L|| (or |sin arg L|) at a refined extremum that counts as touching
  constexpr double kZero = 1e-12;  // a sample this close to the event counts as on it
  // Sign of each sample for one event function; samples on the event are 0.
  auto scan = [&](auto value, auto add, auto refine, auto accept) {
    std::vector<int> sg(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double v = value(s[i]);
      sg[i] = std::abs(v) <= kZero ? 0 : (v < 0 ? -1 : 1);
    }
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      if (sg[i] * sg[i + 1] < 0) {
        const double w = std::exp(refine(std::log(s[i].w), std::log(s[i + 1].w), s[i], s[i + 1]));
        if (accept(w)) add(w, false);
      }
    }
    // Runs of samples on the event: a crossing if the signs around differ, else a touch.
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (sg[i] != 0 || (i > 0 && sg[i - 1] == 0)) continue;
      std::size_t j = i;
      while (j + 1 < s.size() && sg[j + 1] == 0) ++j;
      const int left = i > 0 ? sg[i - 1] : 0, right = j + 1 < s.size() ? sg[j + 1] : 0;
      const double w = s[(i + j) / 2].w;
      if (accept(w)) add(w, left != 0 && right != 0 ? left == right : false);
    }
  };
  // Sample signs from |g|^2 - 1 and Im g / |g| (cheap); refinement uses the smooth forms.
  scan([](const Sample& x) { return 0.5 * (std::norm(x.g) - 1.0); }, add_gain,
       [&](double a, double b, const Sample& sa, const Sample& sb) {
         return brent_root(lg, a, b, std::log(std::abs(sa.g)), std::log(std::abs(sb.g)));
       },
       [](double) { return true; });
  scan([](const Sample& x) { return x.g.imag() / std::abs(x.g); }, add_phase,
       [&](double a, double b, const Sample& sa, const Sample& sb) {
         return brent_root(sp, a, b, sa.g.imag() / std::abs(sa.g), sb.g.imag() / std::abs(sb.g));
       },
       [&](double w) { return loop(w).real() < 0.0; });
  // Tangential touches: an interior extremum of log|L| (or sin arg L) near zero that the
  // samples do not bracket. Refine it; a touch is reported, a hidden double crossing is
  // bracketed and both roots are added.
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    // |g|^2 is monotone in log|g|: find candidate extrema without logarithms.
    const double n0 = std::norm(s[i - 1].g), n1 = std::norm(s[i].g), n2 = std::norm(s[i + 1].g);
    const bool ext = (n1 >= n0 && n1 >= n2 && n1 < 1) || (n1 <= n0 && n1 <= n2 && n1 > 1);
    if (ext && std::abs(n1 - 1.0) < 2e-3) {
      const double g0 = 0.5 * std::log(n0), g1 = 0.5 * std::log(n1), g2 = 0.5 * std::log(n2);
      const double sign = g1 < 0 ? 1.0 : -1.0;
      double fx = 0.0;
      const double lw = brent_maximise([&](double x) { return sign * lg(x); }, std::log(s[i - 1].w), std::log(s[i + 1].w), &fx, 1e-15);
      const double v = sign * fx;
      if (std::abs(v) <= kTouch) {
        add_gain(std::exp(lw), true);
      } else if ((v < 0) != (g1 < 0)) {
        add_gain(std::exp(brent_root(lg, std::log(s[i - 1].w), lw, g0, v)), false);
        add_gain(std::exp(brent_root(lg, lw, std::log(s[i + 1].w), v, g2)), false);
      }
    }
  }
  std::sort(m.gain_crossings.begin(), m.gain_crossings.end(), [](auto& x, auto& y) { return x.frequency < y.frequency; });
  std::sort(m.phase_crossings.begin(), m.phase_crossings.end(), [](auto& x, auto& y) { return x.frequency < y.frequency; });
  for (const auto& c : m.phase_crossings) {
    if (!m.gain_margin_db || std::abs(c.gain_margin_db) < std::abs(*m.gain_margin_db)) {
      m.gain_margin_db = c.gain_margin_db;
      m.gain_margin_frequency = c.frequency;
    }
  }
  for (const auto& c : m.gain_crossings) {
    if (!m.phase_margin_deg || std::abs(c.phase_margin_deg) < std::abs(*m.phase_margin_deg)) {
      m.phase_margin_deg = c.phase_margin_deg;
      m.crossover_frequency = c.frequency;
    }
    double pm = std::fmod(c.phase_margin_deg, 360.0);
    if (pm < 0) pm += 360.0;
    const double dm = pm / kDeg / c.frequency;
    if (!m.delay_margin_s || dm < *m.delay_margin_s) m.delay_margin_s = dm;
  }
  if (m.crossover_frequency) m.sampling_frequency_hz = *m.crossover_frequency / kPi;
  return m;
}

}  // namespace rgeso
