// Monte Carlo campaigns of the RGESO paper, Section 6.1: convergence counts (Table 2) and
// tracking of ramping frequencies (Table 3).
//
// Test signal: v(t) = sum_i m_i sin(phi_i(t)) + n(t), t = k dT, k = 0..samples-1, with
// phi_i(t) = omega_i t + rate (t^2 - T t)/2, T = samples dT, i.e. the instantaneous
// frequency omega_i + rate (t - T/2) passes through omega_i at mid-run (rate = 0 for
// Table 2); n(t) white Gaussian with variance sigma^2 = (sum_i m_i^2 / 2) / 10^(SNR/10)
// (SNR = total sinusoid power / noise power).
// Convergence (Table 2): every final relative error |omega_hat - omega| / omega below the
// tolerance, on the folded, sorted estimates against the sorted true frequencies.
// Tracking (Table 3): per run the final bias omega_hat_i(T) - omega_i(T) (folded, sorted),
// then its standard deviation (n - 1 normalisation) over the runs, per frequency.
// Reproducibility: run r of a case draws its noise from a generator seeded by
// (seed, stream, r) only, where the stream identifies SNR and rate (not the method, so
// every method sees the same noise: common random numbers); results do not depend on the
// number of threads. The generator (splitmix64 + Box-Muller) is specified here so the
// numbers are the same with every standard library.
// Conventions: see estimation/anf.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "estimation/anf.h"

namespace rgeso::estimation {

struct CampaignOptions {
  std::vector<double> frequencies;   // rad/s; true omega_i* (Section 6.1: 200, 400, 600)
  std::vector<double> amplitudes;    // 1; m_i, empty = all 1 (Section 6.1)
  FrequencyBounds bounds;            // rad/s; supervision bounds (46), one pair per frequency
  AnfOptions anf;                    // Table 1 defaults; anf.supervision is set per case
  std::vector<Method> methods{Method::rlm, Method::sgn, Method::cascaded_rpe};  // Table 2 rows
  std::vector<bool> supervision{false, true};  // each method without and with (46)
  std::vector<double> snr_db{3.0, 0.0, -10.0};  // dB; Table 2 / Table 3 SNRs
  std::size_t samples = 10000;       // samples per run (Section 6.1)
  std::size_t runs = 100;            // runs per case (Section 6.1)
  std::uint64_t seed = 1;            // master seed
  double initial_fraction = 0.01;    // 1; theta(0) = initial_fraction theta* (Section 6.1)
  double tolerance = 0.05;           // 1; convergence: every final relative error below it
  bool tracking = true;              // run the Table 3 campaign
  std::vector<double> ramp_rates{2.0, 5.0};      // rad/s^2; Table 3 variation rates
  std::vector<Method> tracking_methods{Method::rlm, Method::sgn, Method::cascaded_rpe};  // Table 3 rows
  bool tracking_supervision = true;  // Table 3 is with the supervision (Section 6.1)
  bool traces = true;                // record one run per method for the Fig. 11-like plot
  double trace_snr_db = 3.0;         // dB; SNR of the traced runs
  double trace_rate = 0.0;           // rad/s^2; ramp of the traced runs
  bool trace_supervision = true;     // traced runs with (46)
  std::size_t trace_points = 1000;   // 1; at most this many samples per trace (decimated)
  unsigned threads = 0;              // worker threads, 0 = std::thread::hardware_concurrency()

  // The config keys of section `anf` (frequencies, amplitudes' count and bounds come
  // from the disturbances).
  template <class Archive>
  void visit(Archive& a) {
    a("methods", methods, "Table 2 rows", "", any_value().non_empty().distinct());
    a("supervision", supervision, "run each method without and/or with (46); a boolean = one value", "",
      any_value().non_empty().distinct());
    a.flatten(anf);
    a("samples", samples, "samples per run (Section 6.1)", "", at_least(2));
    a("runs", runs, "runs per case (Section 6.1)", "", at_least(1));
    a("snr_db", snr_db, "SNRs (Tables 2, 3)", "dB", any_value().non_empty());
    a("seed", seed, "master seed", "", at_least(0));
    a("threads", threads, "worker threads, 0 = all cores (results do not depend on it)", "", in(0, 1024));
    a("initial_fraction", initial_fraction, "theta(0) = initial_fraction theta*", "1", above(0));
    a("tolerance", tolerance, "convergence: every final relative error below it", "1", above(0));
    a("amplitudes", amplitudes, "m_i, one per disturbance (empty: all 1)", "1", above(0));
    a.group("tracking", "the Table 3 campaign", [&](auto& g) {
      g("enabled", tracking, "run the Table 3 campaign");
      g("rates", ramp_rates, "ramp rates", "rad/s^2");
      g("methods", tracking_methods, "Table 3 rows", "", any_value().non_empty().distinct());
      g("supervision", tracking_supervision, "Table 3 with (46) (Section 6.1)");
    });
    a.group("trace", "one recorded run per method (CSV + SVG, Fig. 11-like)", [&](auto& g) {
      g("enabled", traces, "record one run per method");
      g("snr_db", trace_snr_db, "SNR of the traced runs", "dB");
      g("rate", trace_rate, "ramp of the traced runs", "rad/s^2");
      g("supervision", trace_supervision, "traced runs with (46)");
      g("points", trace_points, "at most this many points per trace (the last sample included)", "", in(2, 20000));
    });
  }

  // The declared rules (visit) and the rules between fields; throws
  // rgeso::InvalidArgument("anf.<path>", rule), e.g. anf.tracking.rates; frequencies and
  // bounds are anf.frequencies and anf.bounds.
  void validate() const;
};

// The work budget of a campaign, checked by validate() before anything is allocated
// (docs/anf.md): the runs held (one outcome each), the samples processed and the
// noise-free signals held (one per distinct ramp rate, 8 bytes a sample). The paper's
// campaign (Section 6.1: 36 cases x 100 runs + 3 traces of 10 000 samples) is 3 603 runs
// and 3.6e7 samples; a budget is about 30 times that.
inline constexpr double kMaxCampaignRuns = 1e6;
inline constexpr double kMaxCampaignSamples = 1e9;
inline constexpr double kMaxSignalSamples = 5e7;

struct CampaignWork {
  std::size_t cases = 0;        // Table 2 and Table 3 cases
  std::size_t traces = 0;       // traced runs
  std::size_t signals = 0;      // distinct ramp rates (noise-free signals held)
  double runs = 0.0;            // cases x runs + traces
  double samples = 0.0;         // runs x samples
  double signal_samples = 0.0;  // signals x samples
};
CampaignWork campaign_work(const CampaignOptions& options);

// The decimation of a trace: every d-th sample and the last one make at most `points`.
std::size_t trace_decimation(std::size_t samples, std::size_t points);

// Outcome of one run.
struct RunOutcome {
  std::vector<double> final_frequencies;  // rad/s; folded, sorted
  std::vector<double> final_bias;         // rad/s; final_frequencies - sorted true omega_i(T)
  double final_relative_error = 0.0;      // 1; max_i |bias_i| / omega_i(T); +inf if non-finite
  bool converged = false;                 // final_relative_error < tolerance
};

// The report keys that name a Monte Carlo case and count its runs (Table 2 rows, Table 3
// cells; io/result_fields.h), of any struct with these members.
template <class A, class Case>
void visit_case(A& a, Case& c) {
  a("method", c.method, "rlm, sgn or cascaded_rpe");
  a("supervision", c.supervision, "theta clamped into the bounds (46)");
  a("snr_db", c.snr_db, "signal-to-noise ratio", "dB");
  a("runs", c.runs, "runs of the case");
  a("converged", c.converged, "runs with every final relative error below the tolerance");
}

struct ConvergenceResult {  // one row of Table 2
  Method method;
  bool supervision;
  double snr_db;                            // dB
  std::size_t runs;
  std::size_t converged;                    // runs with every final relative error < tolerance
  double final_relative_error_median;       // 1; median over runs of max_i relative error
  double final_relative_error_max;          // 1; the worst run (+inf when one diverged)
  std::vector<double> final_frequency_mean; // rad/s; per sorted frequency, over finite runs

  // Its report keys (the report's anf.results[i]).
  template <class A>
  void visit(A& a) {
    visit_case(a, *this);
    a("final_relative_error_median", final_relative_error_median, "median over runs of max_i |omega_hat - omega| / omega");
    a("final_relative_error_max", final_relative_error_max, "the worst run (null when one diverged)");
    a("final_frequency_mean", final_frequency_mean, "per sorted frequency, the mean final estimate over finite runs", "rad/s");
  }
};

struct TrackingResult {  // one cell group of Table 3
  Method method;
  bool supervision;
  double rate;                  // rad/s^2
  double snr_db;                // dB
  std::size_t runs;
  std::size_t finite_runs;      // runs whose estimates stayed finite (the statistics use these)
  std::size_t converged;        // runs with every final relative error < tolerance
  std::vector<double> bias_sd;  // rad/s; per frequency, standard deviation of the final bias
  std::vector<double> bias_mean;  // rad/s; per frequency, mean final bias

  // Its report keys (the report's anf.tracking[i]).
  template <class A>
  void visit(A& a) {
    visit_case(a, *this);
    a("rate", rate, "frequency ramp rate", "rad/s^2");
    a("finite_runs", finite_runs, "runs whose estimates stayed finite (the statistics use these)");
    a("bias_sd", bias_sd, "per frequency, standard deviation of the final bias", "rad/s");
    a("bias_mean", bias_mean, "per frequency, mean final bias", "rad/s");
  }
};

struct Trace {  // estimates over time of one run (Fig. 11-like)
  Method method;
  bool supervision;
  double snr_db;                                // dB
  double rate;                                  // rad/s^2
  std::vector<double> time;                     // s
  std::vector<std::vector<double>> estimates;   // rad/s; [sample][i], folded, estimator order
  std::vector<std::vector<double>> truth;       // rad/s; [sample][i], true omega_i(t)
};

struct CampaignResult {
  std::vector<ConvergenceResult> results;
  std::vector<TrackingResult> tracking;
  std::vector<Trace> traces;
  unsigned threads = 1;       // threads actually used
  std::size_t total_samples = 0;  // samples processed over all runs
};

// The generator of the test-signal noise.
class NoiseGenerator {
 public:
  explicit NoiseGenerator(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64();  // splitmix64
  double uniform();          // in (0, 1)
  double gaussian();         // standard normal, Box-Muller

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The seed of run `run` in noise stream `stream` (mixes the three with splitmix64).
std::uint64_t run_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t run);

// Instantaneous true frequency omega_i + rate (t - T/2) at sample k.
double true_frequency(double omega, double rate, std::size_t k, std::size_t samples, double sample_time);

// One run of `method` at `snr_db` and `rate` with noise seed `noise_seed`; with
// `trace` non-null the estimates over time are recorded (decimated to trace_points).
RunOutcome simulate_run(const CampaignOptions& options, Method method, bool supervision, double snr_db, double rate,
                        std::uint64_t noise_seed, Trace* trace = nullptr);

// The whole campaign: Table 2 cases (methods x supervision x snr_db), Table 3 cases
// (tracking_methods x ramp_rates x snr_db) and the traces, spread over `threads`.
CampaignResult run_campaign(const CampaignOptions& options);

}  // namespace rgeso::estimation
