#include "simulation/campaign.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "estimation/monte_carlo.h"
#include "implementation/controller.h"

namespace rgeso::simulation {

Distribution distribution(std::vector<double> v) {
  Distribution d;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1)]; };
  d.min = v.front();
  d.max = v.back();
  d.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  d.p90 = rank(0.9);
  return d;
}

namespace {

void check_campaign(const CampaignOptions& c) {
  if (c.runs == 0) throw InvalidArgument("simulation.campaign.runs", "at least 1 run per noise level");
  if (c.noise_std.empty()) throw InvalidArgument("simulation.campaign.noise_std", "at least one noise level");
  for (double n : c.noise_std)
    if (!(n >= 0.0 && std::isfinite(n)))
      throw InvalidArgument("simulation.campaign.noise_std", "noise levels must be finite and >= 0, got " + format_value(n));
  if (!(c.step_fraction > 0.0 && c.step_fraction < 1.0))
    throw InvalidArgument("simulation.campaign.step_fraction", "must lie in (0, 1), got " + format_value(c.step_fraction));
  if (!(c.ramp_rate > 0.0 && std::isfinite(c.ramp_rate)))
    throw InvalidArgument("simulation.campaign.ramp_rate", "must be > 0, got " + format_value(c.ramp_rate));
  if (!(c.hold_s > 0.0 && std::isfinite(c.hold_s)))
    throw InvalidArgument("simulation.campaign.hold_s", "must be > 0, got " + format_value(c.hold_s));
}

// The steady attenuation of the fixed design placed at `omega` (every disturbance at its
// omega), over the last hold_s / 2 of a run of 2 hold_s.
double fixed_at(const ClosedLoop& loop, const implementation::DiscreteController& controller,
                const std::vector<Disturbance>& ranges, const SimulationOptions& base, const std::vector<double>& omega,
                double noise, double hold) {
  ObserverDesign d = loop.design();
  for (std::size_t i = 0; i < omega.size(); ++i) d.resonances[i].omega = omega[i];
  const ClosedLoop moved(loop.structure(), d);
  const implementation::DiscreteController c =
      implementation::discretise(moved, controller.sample_time, controller.method, controller.delay_samples);
  SimulationOptions o = base;
  o.anf = false;
  o.fixed_comparison = true;
  o.noise_std = noise;
  o.duration_s = 2.0 * hold;
  o.window_s = 0.5 * hold;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    o.disturbances[i].times = {0.0};
    o.disturbances[i].frequencies = {omega[i]};
  }
  return simulate(moved, c, ranges, o, {}).fixed->attenuation_db;
}

}  // namespace

CampaignResult campaign(const ClosedLoop& loop, const implementation::DiscreteController& controller,
                        const std::vector<Disturbance>& ranges, const SimulationOptions& base,
                        const estimation::AnfOptions& anf, const CampaignOptions& c) {
  check_campaign(c);
  CampaignResult res;
  estimation::NoiseGenerator gen(c.seed);
  const std::size_t N = ranges.size();
  for (double noise : c.noise_std) {
    CampaignLevel level;
    level.noise_std = noise;
    std::vector<double> settle, lag, lost;
    for (std::size_t r = 0; r < c.runs; ++r) {
      const std::size_t i = std::min(N - 1, static_cast<std::size_t>(gen.uniform() * static_cast<double>(N)));
      const bool ramp = gen.uniform() < 0.5;
      const Disturbance& dr = ranges[i];
      // A target at least a fifth of the largest move away, inside [min, max].
      const double span = c.step_fraction * dr.frequency;
      double to = dr.frequency;
      for (int tries = 0; tries < 100 && std::abs(to - dr.frequency) < 0.2 * span; ++tries)
        to = std::clamp(dr.frequency + (2.0 * gen.uniform() - 1.0) * span, dr.min, dr.max);
      const double t0 = c.hold_s, t1 = ramp ? t0 + std::abs(to - dr.frequency) / c.ramp_rate : t0;
      SimulationOptions o = base;
      o.noise_std = noise;
      o.seed = gen.next_u64();
      o.duration_s = t1 + c.hold_s;
      o.window_s = 0.5 * c.hold_s;
      o.anf = true;
      o.fixed_comparison = false;
      o.disturbances.assign(N, DisturbanceSignal{});
      for (std::size_t j = 0; j < N; ++j) {
        o.disturbances[j].phase = 2.0 * 3.14159265358979323846 * gen.uniform();
        if (j < base.disturbances.size()) o.disturbances[j].amplitude = base.disturbances[j].amplitude;
      }
      DisturbanceSignal& s = o.disturbances[i];
      s.times = {0.0, t0};
      s.frequencies = {dr.frequency, ramp ? dr.frequency : to};
      if (ramp) {
        s.times.push_back(t1);
        s.frequencies.push_back(to);
        s.interpolation = Interpolation::linear;
      }
      const Result sim = simulate(loop, controller, ranges, o, anf);
      CampaignRun run;
      run.noise_std = noise;
      run.disturbance = i;
      run.figures = sim.changes[i].front();
      std::vector<double> omega;
      for (std::size_t j = 0; j < N; ++j) omega.push_back(sim.true_frequency[j].back());
      run.fixed_true_db = fixed_at(loop, controller, ranges, o, omega, noise, c.hold_s);
      if (run.figures.attenuation_db) run.lost_db = *run.figures.attenuation_db - *run.fixed_true_db;
      ++level.runs;
      if (run.figures.settled) ++level.settled;
      if (!ramp && run.figures.settling_time_s) settle.push_back(*run.figures.settling_time_s);
      if (ramp && run.figures.max_lag) lag.push_back(*run.figures.max_lag);
      if (run.lost_db) lost.push_back(*run.lost_db);
      res.runs.push_back(run);
    }
    level.step_settling_s = distribution(settle);
    level.ramp_max_lag = distribution(lag);
    level.lost_db = distribution(lost);
    res.levels.push_back(level);
  }
  return res;
}

}  // namespace rgeso::simulation
