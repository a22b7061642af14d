#include "simulation/simulate.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "algebra/errors.h"
#include "estimation/monte_carlo.h"
#include "implementation/sampled_data.h"
#include "simulation/stepper.h"

namespace rgeso::simulation {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string disturbance_field(std::size_t i, const char* key) {
  return "simulation.disturbances." + std::to_string(i) + "." + key;
}

// Index of the schedule segment holding t: the last i with times[i] <= t.
std::size_t segment(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
}

struct Schedule {
  const DisturbanceSignal* signal;
  double nominal;
  double frequency(double t) const { return schedule_frequency(*signal, nominal, t); }
  double value(double t) const { return signal->amplitude * std::sin(schedule_phase(*signal, nominal, t)); }
};

struct Plant {
  DiscreteStateSpace ss;  // at T / sub; zoh with a fraction f of delay: the augmented map at T
  int sub = 1;
  // continuous with a fraction f: the sub-steps of [kT, kT + fT) (input u[k-K-1]) and of
  // [kT + fT, (k+1)T) (input u[k-K]), n_first and n_rest of them, in ss's coordinates.
  bool split = false;
  DiscreteStateSpace first, rest;
  int n_first = 0, n_rest = 0;
  double f = 0.0;
};

Plant make_plant(const LoopStructure& st, double T, const SimulationOptions& o, double fraction) {
  Plant p;
  p.sub = o.plant == PlantMode::continuous ? o.substeps : 1;
  p.f = fraction;
  if (fraction > 0 && o.plant == PlantMode::continuous) {
    // The switch at kT + fT a sub-step boundary: the sub-steps split in proportion.
    const StateSpace pc = implementation::plant_continuous(st, T);
    p.split = true;
    p.n_first = std::max(1, static_cast<int>(std::lround(fraction * p.sub)));
    p.n_rest = std::max(1, p.sub - p.n_first);
    p.first = zoh(pc, fraction / p.n_first);
    p.rest = zoh(pc, (1 - fraction) / p.n_rest);
    p.ss = p.rest;
  } else {
    // zoh: the input v[k] = u[k-K] + d(kT) held, switching at kT + fT (the augmented map).
    p.ss = fraction > 0 ? implementation::plant_zoh(st, T, fraction) : implementation::plant_zoh(st, T / p.sub);
  }
  for (Eigen::Index j = 0; j < p.ss.D.rows(); ++j)
    if (p.ss.D(j, 0) != 0.0)
      throw InvalidArgument("measured_derivatives", "y^(" + std::to_string(j) +
                                                        ") of the plant has a direct term from its input: it cannot be "
                                                        "sampled before the input of the same sample is applied");
  return p;
}

double rms(const std::vector<double>& v, std::size_t from) {
  double s = 0.0;
  for (std::size_t k = from; k < v.size(); ++k) s += v[k] * v[k];
  return v.size() > from ? std::sqrt(s / static_cast<double>(v.size() - from)) : 0.0;
}

struct RunSetup {
  bool adaptive = false;
  bool disturbed = true;  // disturbances and noise on
};

Run run_loop(const ClosedLoop& loop, const implementation::DiscreteController& controller,
             const std::vector<Disturbance>& ranges, const std::vector<Schedule>& sched, const SimulationOptions& o,
             const estimation::AnfOptions& anf, const Result& frame, const RunSetup& setup) {
  const LoopStructure& st = loop.structure();
  const double T = controller.sample_time;
  const std::size_t n = frame.samples, N = controller.sections.size();
  const Plant plant = make_plant(st, T, o, controller.delay_fraction);
  const double h = T / plant.sub;
  ControllerStepper ctl(loop, controller);
  std::unique_ptr<estimation::FrequencyEstimator> est;
  std::vector<double> in_use;
  for (const Resonance& r : controller.resonances) in_use.push_back(r.omega);
  const std::size_t decimation = anf_decimation(anf, T);
  double fhat_sum = 0.0;
  if (setup.adaptive) {
    est = loop_estimator(o.anf_method, anf, static_cast<double>(decimation) * T, o.supervision, in_use, ranges);
  }
  estimation::NoiseGenerator noise(o.seed);
  Run run;
  run.y.resize(n);
  run.u.resize(n);
  run.disturbance_estimate.resize(n);
  run.frequency.assign(N, std::vector<double>(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.ss.A.rows()), xn = x;
  std::vector<double> meas(static_cast<std::size_t>(st.q));
  std::vector<double> u_past(static_cast<std::size_t>(controller.delay_samples), 0.0);
  double ua_prev = 0.0;  // u[k - K - 1] (the fractional delay's first part)
  for (std::size_t k = 0; k < n; ++k) {
    const double t = frame.t[k];
    for (int j = 0; j < st.q; ++j) meas[static_cast<std::size_t>(j)] = plant.ss.C.row(j).dot(x);
    run.y[k] = meas[0];
    if (setup.disturbed && o.noise_std > 0) meas[0] += o.noise_std * noise.gaussian();
    const double u = ctl.step(frame.r[k], meas.data());
    run.u[k] = u;
    run.disturbance_estimate[k] = ctl.disturbance_estimate();
    if (est) fhat_sum += run.disturbance_estimate[k];
    if (est && (k + 1) % decimation == 0) {
      est->update(fhat_sum / static_cast<double>(decimation));
      fhat_sum = 0.0;
      const std::vector<double> w = est->frequencies();
      for (std::size_t i = 0; i < N; ++i) {
        const double wi = std::clamp(w[i], ranges[i].min, ranges[i].max);
        if (std::isfinite(wi) && std::abs(wi - in_use[i]) > o.retune_threshold * in_use[i]) {
          ctl.set_frequency(i, wi);
          in_use[i] = wi;
          ++run.retunes;
        }
      }
    }
    for (std::size_t i = 0; i < N; ++i) run.frequency[i][k] = in_use[i];
    // The plant input over [kT, (k+1)T): u[k - K], plus the disturbance (with a fraction f of
    // delay: u[k - K - 1] over [kT, kT + fT)).
    double ua = u;
    if (!u_past.empty()) {
      ua = u_past.back();
      for (std::size_t j = u_past.size(); j-- > 1;) u_past[j] = u_past[j - 1];
      u_past[0] = u;
    }
    if (plant.split) {
      const double h1 = plant.f * T / plant.n_first, h2 = (1 - plant.f) * T / plant.n_rest;
      for (int part = 0; part < 2; ++part) {
        const DiscreteStateSpace& map = part == 0 ? plant.first : plant.rest;
        const int count = part == 0 ? plant.n_first : plant.n_rest;
        const double t0 = part == 0 ? t : t + plant.f * T, hs = part == 0 ? h1 : h2, in = part == 0 ? ua_prev : ua;
        for (int m = 0; m < count; ++m) {
          double d = 0.0;
          if (setup.disturbed)
            for (const Schedule& s : sched) d += s.value(t0 + (m + 0.5) * hs);
          xn.noalias() = map.A * x + map.B.col(0) * (in + d);
          x.swap(xn);
        }
      }
      ua_prev = ua;
      if (!x.allFinite())
        throw NumericalError("simulation: the closed loop diverged at t = " + format_value(t) +
                             " s (the state is no longer finite)");
      continue;
    }
    for (int m = 0; m < plant.sub; ++m) {
      double d = 0.0;
      if (setup.disturbed) {
        const double td = plant.sub == 1 ? t : t + (m + 0.5) * h;
        for (const Schedule& s : sched) d += s.value(td);
      }
      xn.noalias() = plant.ss.A * x + plant.ss.B.col(0) * (ua + d);
      x.swap(xn);
      if (!x.allFinite())
        throw NumericalError("simulation: the closed loop diverged at t = " + format_value(t) +
                             " s (the state is no longer finite)");
    }
  }
  run.final_frequency = in_use;
  return run;
}

void finish(Run& run, const std::vector<double>& y_r, const Result& frame, std::size_t window_from) {
  run.residual.resize(run.y.size());
  for (std::size_t k = 0; k < run.y.size(); ++k) run.residual[k] = run.y[k] - y_r[k];
  run.rms_residual = rms(run.residual, window_from);
  run.attenuation_db = frame.rms_disturbance > 0 ? 20 * std::log10(run.rms_residual / frame.rms_disturbance)
                                                 : std::nan("");
}

}  // namespace

std::size_t anf_decimation(const estimation::AnfOptions& anf, double sample_time) {
  return static_cast<std::size_t>(std::max(1.0, std::round(anf.sample_time / sample_time)));
}

void sample_disturbances(const std::vector<DisturbanceSignal>& signals, const std::vector<Disturbance>& ranges,
                         double T, std::size_t n, std::vector<double>& t, std::vector<double>& d,
                         std::vector<std::vector<double>>& true_frequency) {
  t.resize(n);
  d.assign(n, 0.0);
  true_frequency.assign(ranges.size(), std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) * T;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const Schedule s{&signals[i], ranges[i].frequency};
      true_frequency[i][k] = s.frequency(t[k]);
      d[k] += s.value(t[k]);
    }
  }
}

std::size_t window_first_sample(std::size_t n, double window_s, double duration_s, double T) {
  const double W = window_s > 0 ? window_s : 0.2 * duration_s;
  return n - std::min(n, std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(W / T))));
}

std::unique_ptr<estimation::FrequencyEstimator> loop_estimator(estimation::Method method, estimation::AnfOptions anf,
                                                               double sample_time, bool supervision,
                                                               const std::vector<double>& start,
                                                               const std::vector<Disturbance>& ranges) {
  anf.sample_time = sample_time;
  anf.supervision = supervision;
  estimation::FrequencyBounds b;
  for (const Disturbance& d : ranges) {
    b.omega_min.push_back(d.min);
    b.omega_max.push_back(d.max);
  }
  return estimation::make_estimator(method, anf, start, b);
}


double schedule_frequency(const DisturbanceSignal& s, double nominal, double t) {
  if (s.times.empty()) return nominal;
  const std::size_t i = segment(s.times, t);
  if (s.interpolation == Interpolation::step || i + 1 >= s.times.size()) return s.frequencies[i];
  const double f = (t - s.times[i]) / (s.times[i + 1] - s.times[i]);
  return s.frequencies[i] + f * (s.frequencies[i + 1] - s.frequencies[i]);
}

double schedule_phase(const DisturbanceSignal& s, double nominal, double t) {
  if (s.times.empty()) return s.phase + nominal * t;
  double phi = s.phase;
  for (std::size_t i = 0; i < s.times.size(); ++i) {
    const double a = s.times[i];
    if (t <= a) break;
    const bool last = i + 1 >= s.times.size();
    const double b = last ? t : std::min(t, s.times[i + 1]);
    const double wa = s.frequencies[i];
    if (s.interpolation == Interpolation::step || last) {
      phi += wa * (b - a);
    } else {  // w(tau) linear from wa at a to wb at times[i + 1]
      const double slope = (s.frequencies[i + 1] - wa) / (s.times[i + 1] - a);
      phi += (b - a) * (wa + 0.5 * slope * (b - a));
    }
  }
  return phi;
}

double last_change(const DisturbanceSignal& s) {
  for (std::size_t i = s.frequencies.size(); i-- > 1;)
    if (s.frequencies[i] != s.frequencies[i - 1]) return s.times[i];
  return 0.0;
}

void check_schedules(const SimulationOptions& o, const std::vector<Disturbance>& ranges) {
  if (!o.disturbances.empty() && o.disturbances.size() != ranges.size())
    throw InvalidArgument("simulation.disturbances", "one signal per disturbance of the config (" +
                                                         std::to_string(ranges.size()) + "), got " +
                                                         std::to_string(o.disturbances.size()));
  for (std::size_t i = 0; i < o.disturbances.size(); ++i) {
    const DisturbanceSignal& s = o.disturbances[i];
    if (s.times.size() != s.frequencies.size())
      throw InvalidArgument(disturbance_field(i, "frequencies"),
                            "one frequency per schedule time (" + std::to_string(s.times.size()) + "), got " +
                                std::to_string(s.frequencies.size()));
    if (!s.times.empty() && s.times[0] != 0.0)
      throw InvalidArgument(disturbance_field(i, "times") + ".0", "the schedule starts at 0, got " + format_value(s.times[0]));
    for (std::size_t j = 1; j < s.times.size(); ++j)
      if (!(s.times[j] > s.times[j - 1]))
        throw InvalidArgument(disturbance_field(i, "times") + "." + std::to_string(j),
                              "times must increase, got " + format_value(s.times[j]) + " after " +
                                  format_value(s.times[j - 1]));
    for (std::size_t j = 0; j < s.frequencies.size(); ++j)
      if (!(s.frequencies[j] >= ranges[i].min && s.frequencies[j] <= ranges[i].max))
        throw InvalidArgument(disturbance_field(i, "frequencies") + "." + std::to_string(j),
                              "must lie inside the range [" + format_value(ranges[i].min) + ", " +
                                  format_value(ranges[i].max) + "] rad/s of disturbances." + std::to_string(i) +
                                  ", got " + format_value(s.frequencies[j]));
  }
}

void check(const SimulationOptions& o, const std::vector<Disturbance>& ranges, const ClosedLoop& loop, double sample_time,
           const estimation::AnfOptions& anf) {
  o.validate();
  const double samples = o.duration_s / sample_time;
  if (!(samples <= kMaxSamples))
    throw InvalidArgument("simulation.duration_s",
                          "at most " + format_value(kMaxSamples) + " samples of T = " + format_value(sample_time) + " s, i.e. " +
                              format_value(kMaxSamples * sample_time) + " s; got " + format_value(o.duration_s) + " s (" +
                              format_value(std::ceil(samples)) + " samples)");
  if (o.window_s > o.duration_s)
    throw InvalidArgument("simulation.window_s", "must not exceed duration_s = " + format_value(o.duration_s) + " s");
  check_schedules(o, ranges);
  for (const Disturbance& d : ranges)
    if (!(kPi / sample_time > d.max))
      throw InvalidArgument("implementation.sampling_frequency_hz",
                            "the Nyquist frequency pi f_s = " + format_value(kPi / sample_time) +
                                " rad/s must lie above every disturbance's max (" + format_value(d.max) + " rad/s)");
  if (o.anf) {
    const double Ta = static_cast<double>(anf_decimation(anf, sample_time)) * sample_time;
    for (const Disturbance& d : ranges)
      if (!(kPi / Ta > d.max))
        throw InvalidArgument("anf.sample_time", "the ANF runs at " + format_value(Ta) +
                                                     " s (a multiple of the controller's T): its Nyquist frequency " +
                                                     format_value(kPi / Ta) + " rad/s must lie above every disturbance's max (" +
                                                     format_value(d.max) + " rad/s)");
    const std::size_t N = loop.has_resonance() ? loop.design().resonances.size() : 0;
    if (N == 0 || N != ranges.size())
      throw InvalidArgument("simulation.anf.enabled",
                            "the ANF retunes one resonance per disturbance: the loop has " + std::to_string(N) +
                                " resonance(s), the config " + std::to_string(ranges.size()) +
                                " disturbance(s) (set enabled to false for a fixed run)");
  }
}

Result simulate(const ClosedLoop& loop, const implementation::DiscreteController& controller,
                const std::vector<Disturbance>& ranges, const SimulationOptions& o, const estimation::AnfOptions& anf) {
  const double T = controller.sample_time;
  check(o, ranges, loop, T, anf);
  Result res;
  res.sample_time = T;
  res.samples = static_cast<std::size_t>(std::floor(o.duration_s / T + 1e-9)) + 1;
  const std::size_t n = res.samples;
  std::vector<DisturbanceSignal> signals = o.disturbances;
  if (signals.empty()) signals.resize(ranges.size());
  std::vector<Schedule> sched;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    sched.push_back({&signals[i], ranges[i].frequency});
    res.change_time.push_back(last_change(signals[i]));
  }
  sample_disturbances(signals, ranges, T, n, res.t, res.disturbance, res.true_frequency);
  res.r.resize(n);
  for (std::size_t k = 0; k < n; ++k) res.r[k] = res.t[k] >= o.reference_time ? o.reference_value : 0.0;
  const std::size_t from = window_first_sample(n, o.window_s, o.duration_s, T);
  res.window_start = res.t[from];
  res.window_end = res.t[n - 1];
  res.rms_disturbance = rms(res.disturbance, from);

  std::vector<double> y_r(n, 0.0);
  if (o.reference_value != 0.0) y_r = run_loop(loop, controller, ranges, sched, o, anf, res, {false, false}).y;
  if (o.anf) {
    res.adaptive = run_loop(loop, controller, ranges, sched, o, anf, res, {true, true});
    finish(*res.adaptive, y_r, res, from);
    Run& a = *res.adaptive;
    res.settled_before_window = true;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      std::optional<double> ts;
      std::size_t last_out = n;  // the last sample outside the band
      for (std::size_t k = n; k-- > 0;) {
        const double w = res.true_frequency[i][k];
        if (std::abs(a.frequency[i][k] - w) > o.settling_tolerance * w) {
          last_out = k;
          break;
        }
      }
      if (last_out == n) {
        ts = 0.0;
      } else if (last_out + 1 < n) {
        ts = std::max(0.0, res.t[last_out + 1] - res.change_time[i]);
      }
      a.settling_time.push_back(ts);
      if (!ts || res.change_time[i] + *ts > res.window_start) res.settled_before_window = false;
      res.changes.push_back(measure_changes(schedule_changes(signals[i], controller.resonances[i].omega), res.t,
                                            res.true_frequency[i], a.frequency[i], a.residual, res.disturbance,
                                            o.settling_tolerance));
      for (const ChangeFigures& c : res.changes.back())
        if (!c.settled) res.settled_before_window = false;
    }
  }
  if (o.fixed_comparison || !o.anf) {
    res.fixed = run_loop(loop, controller, ranges, sched, o, anf, res, {false, true});
    finish(*res.fixed, y_r, res, from);
  }
  if (res.adaptive && res.fixed && res.fixed->rms_residual > 0)
    res.residual_ratio = res.adaptive->rms_residual / res.fixed->rms_residual;
  return res;
}

}  // namespace rgeso::simulation
