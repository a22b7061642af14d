#include "estimation/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "algebra/errors.h"
#include "algebra/parallel.h"

namespace rgeso::estimation {
namespace {

constexpr double kPi = 3.14159265358979323846;


std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Noise streams: Table 2 cases use stream = snr index; Table 3 cases
// 1000 + 100 * rate index + snr index; traces 999.
constexpr std::uint64_t kTraceStream = 999;
std::uint64_t tracking_stream(std::size_t rate_index, std::size_t snr_index) {
  return 1000 + 100 * static_cast<std::uint64_t>(rate_index) + static_cast<std::uint64_t>(snr_index);
}

double median(std::vector<double> x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const std::size_t m = x.size() / 2;
  return x.size() % 2 ? x[m] : 0.5 * (x[m - 1] + x[m]);
}

}  // namespace

std::uint64_t NoiseGenerator::next_u64() {
  state_ += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double NoiseGenerator::uniform() {
  // 53 random bits, shifted by half an ulp so the value is never 0 (log in Box-Muller).
  return (static_cast<double>(next_u64() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double NoiseGenerator::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform()));
  const double phi = 2.0 * kPi * uniform();
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

std::uint64_t run_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t run) {
  return splitmix(splitmix(splitmix(seed) ^ stream) ^ (run * 0xd1342543de82ef95ULL + 1));
}

std::size_t trace_decimation(std::size_t samples, std::size_t points) {
  if (samples <= points) return 1;
  // The multiples of d in [0, samples - 1] are floor((samples - 1) / d) + 1 <= points - 1,
  // which leaves room for the last sample.
  if (points <= 2) return samples;
  return (samples - 1 + points - 3) / (points - 2);
}

double true_frequency(double omega, double rate, std::size_t k, std::size_t samples, double sample_time) {
  const double t = static_cast<double>(k) * sample_time, period = static_cast<double>(samples) * sample_time;
  return omega + rate * (t - 0.5 * period);
}

CampaignWork campaign_work(const CampaignOptions& o) {
  CampaignWork w;
  w.cases = o.methods.size() * o.supervision.size() * o.snr_db.size();
  std::vector<double> rates{0.0};
  if (o.traces) rates.push_back(o.trace_rate);
  if (o.tracking) {
    w.cases += o.tracking_methods.size() * o.ramp_rates.size() * o.snr_db.size();
    rates.insert(rates.end(), o.ramp_rates.begin(), o.ramp_rates.end());
  }
  std::sort(rates.begin(), rates.end());
  w.signals = static_cast<std::size_t>(std::unique(rates.begin(), rates.end()) - rates.begin());
  w.traces = o.traces ? o.methods.size() : 0;
  // In doubles: the products of unchecked counts may pass 2^64.
  w.runs = static_cast<double>(w.cases) * static_cast<double>(o.runs) + static_cast<double>(w.traces);
  w.samples = w.runs * static_cast<double>(o.samples);
  w.signal_samples = static_cast<double>(w.signals) * static_cast<double>(o.samples);
  return w;
}

namespace {

// The budgets of CampaignWork, each naming the key that sets the dominant count.
void check_budget(const CampaignOptions& o) {
  const CampaignWork w = campaign_work(o);
  const std::string cases = std::to_string(w.cases) + " cases x " + std::to_string(o.runs) + " runs + " +
                            std::to_string(w.traces) + " traces";
  if (w.runs > kMaxCampaignRuns)
    throw InvalidArgument("anf.runs", cases + " = " + format_value(w.runs) + " runs, more than the budget of " +
                                          format_value(kMaxCampaignRuns) + " runs of a campaign");
  if (w.samples > kMaxCampaignSamples)
    throw InvalidArgument("anf.samples", "(" + cases + ") x " + std::to_string(o.samples) + " samples = " +
                                             format_value(w.samples) + " samples, more than the budget of " +
                                             format_value(kMaxCampaignSamples) + " samples of a campaign");
  if (w.signal_samples > kMaxSignalSamples)
    throw InvalidArgument("anf.samples", std::to_string(w.signals) + " noise-free signals (one per ramp rate) x " +
                                             std::to_string(o.samples) + " samples = " + format_value(w.signal_samples) +
                                             " samples held, more than the budget of " + format_value(kMaxSignalSamples));
}

}  // namespace

void CampaignOptions::validate() const {
  anf.validate();
  check_fields(*this, "anf");
  const std::size_t n = frequencies.size();
  if (n == 0) throw InvalidArgument("anf.frequencies", "needs at least one frequency");
  const double nyquist = kPi / anf.sample_time;
  for (double w : frequencies)
    if (!std::isfinite(w) || w <= 0.0 || w >= nyquist)
      throw InvalidArgument("anf.frequencies", "must be finite, > 0 and < pi/dT = " + format_value(nyquist) + " rad/s, got " + format_value(w));
  if (!amplitudes.empty() && amplitudes.size() != n)
    throw InvalidArgument("anf.amplitudes", "needs one amplitude per frequency (" + std::to_string(n) + ") or none");
  const bool any_supervision = tracking_supervision || trace_supervision ||
                               std::find(supervision.begin(), supervision.end(), true) != supervision.end();
  if (any_supervision) {
    if (bounds.omega_min.size() != n || bounds.omega_max.size() != n)
      throw InvalidArgument("anf.bounds", "supervision needs one omega_min and omega_max per frequency (" +
                                              std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) {
      if (!(bounds.omega_min[i] >= 0.0 && bounds.omega_min[i] <= bounds.omega_max[i] && bounds.omega_max[i] <= nyquist))
        throw InvalidArgument("anf.bounds", "needs 0 <= omega_min <= omega_max <= pi/dT for frequency " + std::to_string(i) +
                                                ", got [" + format_value(bounds.omega_min[i]) + ", " + format_value(bounds.omega_max[i]) + "]");
    }
  }
  if (tracking && (ramp_rates.empty() || tracking_methods.empty()))
    throw InvalidArgument("anf.tracking.rates", "tracking needs at least one rate and one method");
  check_budget(*this);
  // The ramps that run must keep every true frequency inside (0, pi/dT).
  const double half = 0.5 * static_cast<double>(samples) * anf.sample_time;
  auto check_ramp = [&](const std::string& field, double r) {
    for (double w : frequencies)
      if (w - std::abs(r) * half <= 0.0 || w + std::abs(r) * half >= nyquist)
        throw InvalidArgument(field, "the ramp of " + format_value(r) + " rad/s^2 takes " + format_value(w) +
                                         " rad/s outside (0, pi/dT) within the run of samples x dT = " +
                                         format_value(2.0 * half) + " s");
  };
  if (tracking)
    for (std::size_t i = 0; i < ramp_rates.size(); ++i) check_ramp(field_path("anf.tracking.rates", i), ramp_rates[i]);
  if (traces) check_ramp("anf.trace.rate", trace_rate);
}

namespace {

// sum_i m_i sin(phi_i(t)), k = 0..samples-1 (shared by every run of a case).
std::vector<double> clean_signal(const CampaignOptions& options, double rate) {
  const std::size_t n = options.frequencies.size();
  const double dt = options.anf.sample_time, period = static_cast<double>(options.samples) * dt;
  std::vector<double> m(n, 1.0);
  if (!options.amplitudes.empty()) m = options.amplitudes;
  std::vector<double> v(options.samples);
  for (std::size_t k = 0; k < options.samples; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double ramp_phase = 0.5 * rate * (t * t - period * t);
    double x = 0.0;
    for (std::size_t i = 0; i < n; ++i) x += m[i] * std::sin(options.frequencies[i] * t + ramp_phase);
    v[k] = x;
  }
  return v;
}

RunOutcome simulate(const CampaignOptions& options, Method method, bool supervision, double snr_db, double rate,
                    std::uint64_t noise_seed, Trace* trace, const std::vector<double>& clean) {
  const std::size_t n = options.frequencies.size();
  const double dt = options.anf.sample_time;
  AnfOptions anf = options.anf;
  anf.supervision = supervision;
  std::vector<double> omega0(n);
  for (std::size_t i = 0; i < n; ++i) omega0[i] = options.initial_fraction * options.frequencies[i];
  auto est = make_estimator(method, anf, omega0, options.bounds);

  std::vector<double> m(n, 1.0);
  if (!options.amplitudes.empty()) m = options.amplitudes;
  double power = 0.0;
  for (double mi : m) power += 0.5 * mi * mi;
  const double sigma = std::sqrt(power / std::pow(10.0, snr_db / 10.0));
  NoiseGenerator noise(noise_seed);

  // Every `decimation`-th sample and the last one: at most trace_points in all.
  std::size_t decimation = 1;
  if (trace) {
    decimation = trace_decimation(options.samples, options.trace_points);
    *trace = Trace{method, supervision, snr_db, rate, {}, {}, {}};
  }
  for (std::size_t k = 0; k < options.samples; ++k) {
    const double t = static_cast<double>(k) * dt;
    est->update(clean[k] + sigma * noise.gaussian());
    if (trace && (k % decimation == 0 || k + 1 == options.samples)) {
      trace->time.push_back(t);
      trace->estimates.push_back(est->frequencies());
      std::vector<double> truth(n);
      for (std::size_t i = 0; i < n; ++i) truth[i] = true_frequency(options.frequencies[i], rate, k, options.samples, dt);
      trace->truth.push_back(std::move(truth));
    }
  }

  RunOutcome out;
  out.final_frequencies = est->sorted_frequencies();
  std::vector<double> truth(n);
  for (std::size_t i = 0; i < n; ++i)
    truth[i] = true_frequency(options.frequencies[i], rate, options.samples - 1, options.samples, dt);
  std::sort(truth.begin(), truth.end());
  out.final_bias.resize(n);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    out.final_bias[i] = out.final_frequencies[i] - truth[i];
    const double rel = std::abs(out.final_bias[i]) / truth[i];
    worst = std::isfinite(rel) ? std::max(worst, rel) : std::numeric_limits<double>::infinity();
  }
  out.final_relative_error = worst;
  out.converged = worst < options.tolerance;
  return out;
}

}  // namespace

RunOutcome simulate_run(const CampaignOptions& options, Method method, bool supervision, double snr_db, double rate,
                        std::uint64_t noise_seed, Trace* trace) {
  return simulate(options, method, supervision, snr_db, rate, noise_seed, trace, clean_signal(options, rate));
}

namespace {

// One case of the campaign: a Table 2 row (rate 0) or a Table 3 cell group.
struct Case {
  Method method;
  bool supervision;
  std::size_t snr_index;
  double rate;
  bool tracking;
  std::size_t rate_index;
};

// Table 2 cases (methods x supervision x snr_db), then Table 3 cases (tracking_methods x
// ramp_rates x snr_db).
std::vector<Case> campaign_cases(const CampaignOptions& options) {
  std::vector<Case> cases;
  for (Method m : options.methods)
    for (bool s : options.supervision)
      for (std::size_t i = 0; i < options.snr_db.size(); ++i) cases.push_back({m, s, i, 0.0, false, 0});
  if (options.tracking)
    for (Method m : options.tracking_methods)
      for (std::size_t r = 0; r < options.ramp_rates.size(); ++r)
        for (std::size_t i = 0; i < options.snr_db.size(); ++i)
          cases.push_back({m, options.tracking_supervision, i, options.ramp_rates[r], true, r});
  return cases;
}

// The noise-free signal of every rate in use, computed once and shared by the runs.
class CleanSignals {
 public:
  CleanSignals(const CampaignOptions& options, const std::vector<Case>& cases) : rates_{0.0} {
    if (options.traces) rates_.push_back(options.trace_rate);
    for (const Case& c : cases) rates_.push_back(c.rate);
    std::sort(rates_.begin(), rates_.end());
    rates_.erase(std::unique(rates_.begin(), rates_.end()), rates_.end());
    for (double r : rates_) clean_.push_back(clean_signal(options, r));
  }
  const std::vector<double>& of(double rate) const {
    return clean_[static_cast<std::size_t>(std::lower_bound(rates_.begin(), rates_.end(), rate) - rates_.begin())];
  }

 private:
  std::vector<double> rates_;
  std::vector<std::vector<double>> clean_;
};

bool finite_bias(const RunOutcome& o) {
  for (double b : o.final_bias)
    if (!std::isfinite(b)) return false;
  return true;
}

// Per frequency, the mean and the standard deviation (n - 1 normalisation, two passes)
// over the runs whose estimates stayed finite, of the final bias (tracking) or the final
// frequency (convergence); NaN where too few runs are finite. Returns the finite runs.
std::size_t moments(const Case& c, const RunOutcome* o, std::size_t runs, std::size_t n, std::vector<double>& mean,
                    std::vector<double>& sd) {
  auto sample = [&](std::size_t r, std::size_t i) {
    return c.tracking ? o[r].final_bias[i] : o[r].final_frequencies[i];
  };
  std::size_t finite = 0;
  std::vector<double> sum(n, 0.0);
  for (std::size_t r = 0; r < runs; ++r) {
    if (!finite_bias(o[r])) continue;
    ++finite;
    for (std::size_t i = 0; i < n; ++i) sum[i] += sample(r, i);
  }
  mean.assign(n, std::numeric_limits<double>::quiet_NaN());
  sd.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n && finite > 0; ++i) {
    mean[i] = sum[i] / static_cast<double>(finite);
    if (finite < 2) continue;
    double ss = 0.0;
    for (std::size_t r = 0; r < runs; ++r)
      if (finite_bias(o[r])) ss += (sample(r, i) - mean[i]) * (sample(r, i) - mean[i]);
    sd[i] = std::sqrt(ss / static_cast<double>(finite - 1));
  }
  return finite;
}

// The Table 2 row or Table 3 cell group of one case from its runs' outcomes.
void summarise(const CampaignOptions& options, const Case& c, const RunOutcome* o, CampaignResult& result) {
  const std::size_t runs = options.runs;
  std::size_t converged = 0;
  std::vector<double> errors;
  for (std::size_t r = 0; r < runs; ++r) {
    converged += o[r].converged ? 1 : 0;
    errors.push_back(o[r].final_relative_error);
  }
  std::vector<double> mean, sd;
  const std::size_t finite = moments(c, o, runs, options.frequencies.size(), mean, sd);
  const double snr = options.snr_db[c.snr_index];
  if (!c.tracking)
    result.results.push_back({c.method, c.supervision, snr, runs, converged, median(errors),
                              *std::max_element(errors.begin(), errors.end()), mean});
  else
    result.tracking.push_back({c.method, c.supervision, c.rate, snr, runs, finite, converged, sd, mean});
}

}  // namespace

CampaignResult run_campaign(const CampaignOptions& options) {
  options.validate();
  CampaignResult result;
  const std::size_t threads = resolve_threads(options.threads);
  result.threads = static_cast<unsigned>(threads);
  const std::size_t runs = options.runs;
  const std::vector<Case> cases = campaign_cases(options);
  const CleanSignals clean(options, cases);

  // Job j < cases x runs is run j % runs of case j / runs; the traces (one run per
  // method) come last. Each job writes only its own slot.
  const std::size_t n_traces = options.traces ? options.methods.size() : 0;
  std::vector<RunOutcome> outcomes(cases.size() * runs);
  result.traces.resize(n_traces);
  parallel_for(outcomes.size() + n_traces, threads, "anf.threads", [&](std::size_t job) {
    if (job >= outcomes.size()) {
      const std::size_t k = job - outcomes.size();
      simulate(options, options.methods[k], options.trace_supervision, options.trace_snr_db, options.trace_rate,
               run_seed(options.seed, kTraceStream, 0), &result.traces[k], clean.of(options.trace_rate));
      return;
    }
    const Case& c = cases[job / runs];
    const std::uint64_t stream = c.tracking ? tracking_stream(c.rate_index, c.snr_index) : c.snr_index;
    outcomes[job] = simulate(options, c.method, c.supervision, options.snr_db[c.snr_index], c.rate,
                             run_seed(options.seed, stream, job % runs), nullptr, clean.of(c.rate));
  });
  result.total_samples = (outcomes.size() + n_traces) * options.samples;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) summarise(options, cases[ci], &outcomes[ci * runs], result);
  return result;
}

}  // namespace rgeso::estimation
