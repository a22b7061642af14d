#include "simulation/bsf_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <Eigen/Dense>

#include "algebra/errors.h"
#include "estimation/monte_carlo.h"
#include "simulation/simulate.h"

namespace rgeso::simulation {

namespace {

// Amplitude of the sinusoid at w in v[from..]: least squares on sin, cos and a quadratic
// in time (which absorbs the slow pole's transient over the window).
double amplitude_at(const std::vector<double>& v, const std::vector<double>& t, double w, std::size_t from) {
  if (v.size() < from + 8) return 0.0;
  const double t0 = t[from], span = std::max(t.back() - t0, 1e-12);
  Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  for (std::size_t k = from; k < v.size(); ++k) {
    const double x = (t[k] - t0) / span;
    Eigen::Matrix<double, 5, 1> phi;
    phi << std::sin(w * t[k]), std::cos(w * t[k]), 1.0, x, x * x;
    m.noalias() += phi * phi.transpose();
    rhs.noalias() += phi * v[k];
  }
  const Eigen::Matrix<double, 5, 1> c = m.ldlt().solve(rhs);
  return std::hypot(c(0), c(1));
}

struct Designer {
  const bsf::DiscretePlant& plant;
  const bsf::BsfOptions& o;
  bsf::CentralController central;
  bsf::RstController at(const std::vector<double>& w) const {
    std::vector<bsf::BandStopFilter> f;
    for (std::size_t i = 0; i < w.size(); ++i)
      f.push_back(bsf::band_stop_filter(w[i], o.attenuation_db[i], o.zeta_d, plant.sample_time));
    return bsf::yk_design(plant, central, f);
  }
};

BsfLoopRun run(const Designer& des, const std::vector<Disturbance>& ranges, const SimulationOptions& l,
               const estimation::AnfOptions& anf, const BsfLoopResult& frame, bool adaptive, std::size_t from) {
  const bsf::DiscretePlant& p = des.plant;
  const std::size_t n = frame.t.size(), N = ranges.size();
  BsfLoopRun r;
  std::vector<double> design_w = des.o.frequencies, in_use = design_w;
  r.controller = des.at(design_w);
  std::unique_ptr<estimation::FrequencyEstimator> est;
  if (adaptive) {
    est = loop_estimator(l.anf_method, anf, p.sample_time, l.supervision, design_w, ranges);
  }
  const int na = p.a.degree(), nb = p.b.degree(), d = p.d;
  const std::size_t H = 64;  // history length, above every degree used here
  // Histories: index m - 1 holds the value at t - m (y, measured y, u, plant input v).
  std::vector<double> yh(H, 0.0), ymh(H, 0.0), uh(H, 0.0), vh(H, 0.0);
  auto push = [](std::vector<double>& h, double x) {
    for (std::size_t k = h.size() - 1; k > 0; --k) h[k] = h[k - 1];
    h[0] = x;
  };
  estimation::NoiseGenerator noise(l.seed);
  r.y.resize(n);
  r.u.resize(n);
  r.frequency.assign(N, std::vector<double>(n));
  double time_us = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // Plant: A y = z^-d B v, v = u + disturbance (held over the sample).
    double y = 0.0;
    for (int j = 1; j <= na; ++j) y -= p.a[j] * yh[static_cast<std::size_t>(j - 1)];
    for (int j = 1; j <= nb; ++j) y += p.b[j] * vh[static_cast<std::size_t>(j + d - 1)];
    const double ym = y + (l.noise_std > 0 ? l.noise_std * noise.gaussian() : 0.0);
    // Controller: S u = -R y_m, S monic.
    const bsf::RstController& c = r.controller;
    double u = -c.r[0] * ym;
    for (int j = 1; j <= c.r.degree(); ++j) u -= c.r[j] * ymh[static_cast<std::size_t>(j - 1)];
    for (int j = 1; j <= c.s.degree(); ++j) u -= c.s[j] * uh[static_cast<std::size_t>(j - 1)];
    if (!std::isfinite(u) || !std::isfinite(y))
      throw NumericalError("simulate (bsf): the loop diverged at t = " + format_value(frame.t[k]) + " s");
    r.y[k] = y;
    r.u[k] = u;
    if (est) {
      // Disturbance observer A y_m - z^-d B u (noise included).
      double w = ym;
      for (int j = 1; j <= na; ++j) w += p.a[j] * ymh[static_cast<std::size_t>(j - 1)];
      for (int j = 1; j <= nb; ++j) w -= p.b[j] * uh[static_cast<std::size_t>(j + d - 1)];
      est->update(w);
      std::vector<double> e = est->frequencies();
      bool redo = false;
      for (std::size_t i = 0; i < N; ++i) {
        e[i] = std::clamp(e[i], ranges[i].min, ranges[i].max);
        const double move = std::abs(e[i] - design_w[i]) / design_w[i];
        if (std::isfinite(e[i]) && move > (l.redesign == BsfRedesign::adaptive ? 1e-9 : l.redesign_threshold)) redo = true;
      }
      if (redo) {
        const auto t0 = std::chrono::steady_clock::now();
        r.controller = des.at(e);
        time_us += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        ++r.redesigns;
        design_w = e;
      }
      in_use = design_w;
    }
    for (std::size_t i = 0; i < N; ++i) r.frequency[i][k] = in_use[i];
    push(yh, y);
    push(ymh, ym);
    push(uh, u);
    push(vh, u + frame.disturbance[k]);
  }
  r.redesign_time_us = r.redesigns ? time_us / static_cast<double>(r.redesigns) : 0.0;
  // The closed loop keeps A's poles (P_0 = A ...), and the VCM's slow pole (0.9994 at
  // 1 kHz, 1.5 s) leaves a start-up transient in y far above the attenuated sinusoids:
  // the attenuation is taken from the amplitudes at the true frequencies instead of RMS.
  double sy = 0.0, sd = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double w = frame.true_frequency[i].back();
    sy += std::pow(amplitude_at(r.y, frame.t, w, from), 2);
    sd += std::pow(amplitude_at(frame.disturbance, frame.t, w, from), 2);
  }
  r.attenuation_db = sd > 0 ? 10.0 * std::log10(sy / sd) : std::nan("");
  r.final_frequency = in_use;
  return r;
}

}  // namespace

BsfLoopResult simulate_bsf(const bsf::DiscretePlant& plant, const bsf::BsfOptions& o,
                           const std::vector<Disturbance>& ranges, const SimulationOptions& l,
                           const estimation::AnfOptions& anf) {
  const double T = plant.sample_time;
  if (!(l.duration_s > 0 && l.duration_s / T <= kMaxSamples))
    throw InvalidArgument("simulation.duration_s", "must be > 0 and at most " + format_value(kMaxSamples) + " samples");
  if (o.frequencies.size() != ranges.size())
    throw InvalidArgument("bsf.frequencies", "one design frequency per disturbance");
  std::vector<DisturbanceSignal> signals = l.disturbances;
  if (signals.empty()) signals.resize(ranges.size());
  if (signals.size() != ranges.size())
    throw InvalidArgument("simulation.disturbances", "one signal per disturbance of the config");
  BsfLoopResult res;
  res.sample_time = T;
  const std::size_t n = static_cast<std::size_t>(std::floor(l.duration_s / T + 1e-9)) + 1;
  sample_disturbances(signals, ranges, T, n, res.t, res.disturbance, res.true_frequency);
  const std::size_t from = window_first_sample(n, l.window_s, l.duration_s, T);
  res.window_start = res.t[from];
  Designer des{plant, o, bsf::central_controller(plant, Polynomial(o.hr1), Polynomial(o.hs1),
                                                 bsf::central_poles(plant, o.extra_poles))};
  res.adaptive = run(des, ranges, l, anf, res, true, from);
  res.fixed = run(des, ranges, l, anf, res, false, from);
  for (std::size_t i = 0; i < ranges.size(); ++i)
    res.changes.push_back(measure_changes(schedule_changes(signals[i], o.frequencies[i]), res.t,
                                          res.true_frequency[i], res.adaptive.frequency[i], res.adaptive.y,
                                          res.disturbance, l.settling_tolerance));
  return res;
}

}  // namespace rgeso::simulation
