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
  // Local points only where a feature can hide between base points (a lightly damped
  // pair), and none outside the base grid: a point near 0 rad/s would sit where L
  // follows its low-frequency asymptote and sin(arg L) is rounding noise.
  static const double offsets[] = {0.0, 0.1, 0.3, 0.6, 1.0, 2.0, 4.0, 10.0, 30.0};
  const double wmin = base.front(), wmax = base.back();
  std::vector<double> local;
  local.reserve(18 * features.size());
  auto add = [&](double w) {
    if (w >= wmin && w <= wmax) local.push_back(w);
  };
  for (const auto& f : features) {
    if (!(f.omega > 0.0) || !std::isfinite(f.omega)) continue;
    if (lightly_damped(f)) {
      for (double o : offsets) {
        const double d = o * f.halfwidth;
        add(f.omega + d);
        if (d > 0.0) add(f.omega - d);
      }
    } else {
      for (double o : {0.0, 0.05, -0.05}) add(f.omega * (1.0 + o));
    }
  }
  std::sort(local.begin(), local.end());
  std::vector<double> merged(base.size() + local.size());
  std::merge(base.begin(), base.end(), local.begin(), local.end(), merged.begin());
  std::vector<double> g;
  g.reserve(merged.size());
  for (double w : merged)
    if (g.empty() || w > g.back() * (1.0 + kGridMergeTolerance)) g.push_back(w);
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

Peak peak_gain(const Response& g, const std::vector<Sample>& samples, std::optional<double> at_infinity) {
  Peak p;
  if (samples.empty()) return p;
  // Samples closer than the merge tolerance are one sample (the first of them).
  std::vector<double> w, a;
  w.reserve(samples.size());
  a.reserve(samples.size());
  for (const auto& x : samples) {
    if (!w.empty() && x.w <= w.back() * (1.0 + kGridMergeTolerance)) continue;
    w.push_back(x.w);
    a.push_back(std::abs(x.g));
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > p.grid_max) {
      p.grid_max = a[i];
      p.frequency = w[i];
    }
  }
  p.gain = p.grid_max;
  auto f = [&](double lw) { return std::log(std::abs(g(std::exp(lw)))); };
  constexpr double kTie = 1e-12;  // values this close (relative) count as equal: refine flat tops too
  for (std::size_t i = 1; i + 1 < a.size(); ++i) {
    if (a[i] >= (1.0 - kTie) * a[i - 1] && a[i] >= (1.0 - kTie) * a[i + 1]) {
      double fmax = 0.0;
      const double lw = brent_maximise(f, std::log(w[i - 1]), std::log(w[i + 1]), &fmax, 1e-14);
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
  if (at_infinity && *at_infinity > p.gain) {
    p.gain = *at_infinity;
    p.frequency = std::numeric_limits<double>::infinity();
  }
  return p;
}

DiskMargin disk_margin_from_alpha(double alpha, double frequency) {
  DiskMargin d;
  d.alpha = alpha;
  d.frequency = frequency;
  if (!(alpha > 0.0)) return d;
  const double h = 0.5 * alpha;
  d.phase_deg = 2.0 * std::atan(h) * kDeg;
  if (h < 1.0 - 1e-12) {  // alpha within rounding of 2 (an all-pass S - 1/2) counts as 2
    d.gain_low_db = 20.0 * std::log10((1.0 - h) / (1.0 + h));
    d.gain_high_db = -d.gain_low_db;
  } else {  // the disk holds 0 and infinity: every positive gain
    d.gain_low_db = -std::numeric_limits<double>::infinity();
    d.gain_high_db = std::numeric_limits<double>::infinity();
  }
  return d;
}

DiskMargin disk_margin(const Response& sensitivity, const std::vector<double>& grid, double at_infinity,
                       const GridOptions& opt) {
  const Response shifted = [&sensitivity](double w) { return sensitivity(w) - 0.5; };
  const Peak p = peak_gain(shifted, sample_adaptive(shifted, grid, opt), at_infinity);
  if (!(p.gain > 0.0) || !std::isfinite(p.gain)) throw NumericalError("disk margin: ||S - 1/2||_inf is not finite and positive");
  return disk_margin_from_alpha(1.0 / p.gain, p.frequency);
}

namespace {

// L(jw) / (gain (jw)^-r): 1 where L follows its low-frequency asymptote.
cplx asymptote_ratio(const LowFrequencyAsymptote& low, double w, cplx l) {
  cplx jw_r(1.0);
  const cplx jw(0.0, w);
  for (int k = 0; k < std::abs(low.integrators); ++k) jw_r *= jw;
  return (low.integrators >= 0 ? l * jw_r : l / jw_r) / low.gain;
}

// No crossing of |L| = 1 or of the negative real axis can lie below a sample at which L
// is within 10 degrees and 1 dB of its asymptote (below the lowest feature every factor
// of L moves monotonically towards its value at 0, so L stays that close further down,
// and the asymptote's phase is a multiple of 90 degrees) and |L| is on the side of 1 that
// the asymptote reaches as w -> 0.
bool below_is_clear(const LowFrequencyAsymptote& low, const Sample& x) {
  const cplx r = asymptote_ratio(low, x.w, x.g);
  const double max_dphi = 10.0 / 180.0 * 3.14159265358979323846, max_dlog = std::log(10.0) / 20.0;
  if (!(std::abs(std::arg(r)) <= max_dphi && std::abs(std::log(std::abs(r))) <= max_dlog)) return false;
  const double n = std::abs(x.g);
  if (low.integrators > 0) return n > 1.0;
  if (low.integrators < 0) return n < 1.0;
  return (std::abs(low.gain) - 1.0) * (n - 1.0) >= 0.0;
}

}  // namespace

Margins compute_margins(const Response& loop, const std::vector<Sample>& samples, const LowFrequencyAsymptote* low) {
  Margins m;
  if (samples.size() < 2) return m;
  std::vector<Sample> extended;
  if (low) {
    if (!(low->gain != 0.0) || !std::isfinite(low->gain))
      throw InvalidArgument("low-frequency asymptote", "gain must be finite and non-zero");
    if (!below_is_clear(*low, samples.front())) extended = samples;  // else no copy
    for (int step = 0; !extended.empty() && !below_is_clear(*low, extended.front()); ++step) {
      if (step == 12)
        throw NumericalError("the loop response does not reach its low-frequency asymptote (" +
                             std::to_string(low->integrators) + " integrators) above w = " +
                             std::to_string(extended.front().w) + " rad/s");
      const double w1 = extended.front().w;
      double w0 = w1 / 10.0;
      // In the asymptotic regime but on the wrong side of |L| = 1: the crossing is near
      // |gain|^(1/r); start two decades below it.
      const cplx r = asymptote_ratio(*low, w1, extended.front().g);
      if (low->integrators != 0 && std::abs(std::log(std::abs(r))) < 1.0)
        w0 = std::min(w0, 0.01 * std::pow(std::abs(low->gain), 1.0 / low->integrators));
      const int n = std::max(2, static_cast<int>(std::ceil(50.0 * std::log10(w1 / w0))) + 1);
      std::vector<double> grid(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) grid[static_cast<std::size_t>(i)] = w0 * std::pow(w1 / w0, static_cast<double>(i) / (n - 1));
      grid.back() = w1;
      std::vector<Sample> lower = sample_adaptive(loop, grid);
      lower.pop_back();  // w1 itself is already there
      extended.insert(extended.begin(), lower.begin(), lower.end());
    }
  }
  const std::vector<Sample>& s = extended.empty() ? samples : extended;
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
    // A run that touches either end of the samples has only one side: no crossing there
    // (the ends lie where L follows its asymptotes).
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      if (sg[i] != 0 || sg[i - 1] == 0) continue;
      std::size_t j = i;
      while (j + 1 < s.size() && sg[j + 1] == 0) ++j;
      if (j + 1 == s.size()) break;
      const double w = s[(i + j) / 2].w;
      if (accept(w)) add(w, sg[i - 1] == sg[j + 1]);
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
