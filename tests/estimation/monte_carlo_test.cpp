// The Monte Carlo runner of Section 6.1 (Tables 2 and 3): reproducibility, the noise model,
// the convergence criterion and the statistics, on campaigns small enough for a unit test.
#include "estimation/monte_carlo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algebra/errors.h"

namespace rgeso::estimation {
namespace {

CampaignOptions small_campaign() {
  CampaignOptions o;
  o.frequencies = {200.0, 400.0, 600.0};  // Section 6.1
  o.bounds = {{180.0, 360.0, 540.0}, {220.0, 440.0, 660.0}};
  o.samples = 2000;
  o.runs = 6;
  o.snr_db = {3.0, -10.0};
  o.ramp_rates = {5.0};
  o.trace_points = 50;
  return o;
}

void expect_same(const CampaignResult& a, const CampaignResult& b) {
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].converged, b.results[i].converged);
    // Bitwise: the runs are the same computations whatever thread executes them.
    EXPECT_EQ(a.results[i].final_relative_error_median, b.results[i].final_relative_error_median);
    EXPECT_EQ(a.results[i].final_frequency_mean, b.results[i].final_frequency_mean);
  }
  ASSERT_EQ(a.tracking.size(), b.tracking.size());
  for (std::size_t i = 0; i < a.tracking.size(); ++i) {
    EXPECT_EQ(a.tracking[i].bias_sd, b.tracking[i].bias_sd);
    EXPECT_EQ(a.tracking[i].bias_mean, b.tracking[i].bias_mean);
  }
  ASSERT_EQ(a.traces.size(), b.traces.size());
  for (std::size_t i = 0; i < a.traces.size(); ++i) EXPECT_EQ(a.traces[i].estimates, b.traces[i].estimates);
}

TEST(Campaign, SameSeedSameResultWhateverTheThreadCount) {
  CampaignOptions o = small_campaign();
  o.threads = 1;
  const CampaignResult one = run_campaign(o);
  o.threads = 2;
  const CampaignResult two = run_campaign(o);
  o.threads = 3;
  const CampaignResult three = run_campaign(o);
  EXPECT_EQ(one.threads, 1u);
  EXPECT_EQ(three.threads, 3u);
  expect_same(one, two);
  expect_same(one, three);
  // A different seed gives different noise, hence different statistics.
  o.seed = 2;
  const CampaignResult other = run_campaign(o);
  bool differs = false;
  for (std::size_t i = 0; i < one.results.size(); ++i)
    differs = differs || one.results[i].final_relative_error_median != other.results[i].final_relative_error_median;
  EXPECT_TRUE(differs);
}

TEST(Campaign, CasesCountsAndTraceShape) {
  const CampaignOptions o = small_campaign();
  const CampaignResult r = run_campaign(o);
  EXPECT_EQ(r.results.size(), 3u * 2u * 2u);  // methods x supervision x SNRs
  EXPECT_EQ(r.tracking.size(), 3u * 1u * 2u);  // methods x rates x SNRs
  EXPECT_EQ(r.traces.size(), 3u);
  EXPECT_EQ(r.total_samples, (r.results.size() + r.tracking.size()) * o.runs * o.samples + 3 * o.samples);
  for (const auto& c : r.results) {
    EXPECT_EQ(c.runs, o.runs);
    EXPECT_LE(c.converged, c.runs);
  }
  for (const auto& t : r.traces) {
    EXPECT_LE(t.time.size(), o.trace_points);
    ASSERT_EQ(t.estimates.size(), t.time.size());
    EXPECT_EQ(t.estimates.front().size(), 3u);
    EXPECT_DOUBLE_EQ(t.time.back(), (o.samples - 1) * o.anf.sample_time);
  }
}

TEST(Campaign, ConvergenceCountMatchesTheRunsItIsMadeOf) {
  // Invariant: the case statistics are exactly those of the runs simulate_run gives for the
  // documented seeds (stream = SNR index for Table 2 cases).
  CampaignOptions o = small_campaign();
  o.methods = {Method::sgn};
  o.supervision = {true};
  o.snr_db = {3.0};
  o.tracking = false;
  o.traces = false;
  const CampaignResult r = run_campaign(o);
  ASSERT_EQ(r.results.size(), 1u);
  std::size_t converged = 0;
  for (std::size_t run = 0; run < o.runs; ++run) {
    const RunOutcome out = simulate_run(o, Method::sgn, true, 3.0, 0.0, run_seed(o.seed, 0, run));
    converged += out.converged ? 1 : 0;
    EXPECT_EQ(out.converged, out.final_relative_error < o.tolerance);
  }
  EXPECT_EQ(r.results[0].converged, converged);
}

TEST(Campaign, HighSnrSupervisedRunsConvergeAndBiasIsSmall) {
  // Sanity oracle: at 40 dB with the supervision, the SGN estimates end near the truth.
  CampaignOptions o = small_campaign();
  o.methods = {Method::sgn};
  o.supervision = {true};
  o.snr_db = {40.0};
  o.tracking_methods = {Method::sgn};
  o.samples = 5000;
  const CampaignResult r = run_campaign(o);
  EXPECT_EQ(r.results[0].converged, o.runs);
  EXPECT_LT(r.results[0].final_relative_error_median, 0.01);
  for (double sd : r.tracking[0].bias_sd) EXPECT_LT(sd, 2.0);
}

TEST(Noise, GaussianMomentsAndSnrDefinition) {
  NoiseGenerator g(42);
  const int n = 200000;
  double s = 0.0, s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = g.gaussian();
    s += x;
    s2 += x * x;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));  // 5 sigma
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
  // SNR = total sinusoid power / noise power: three unit sinusoids have power 1.5, so at
  // -10 dB the test signal minus the sinusoids has variance 15.
  CampaignOptions o = small_campaign();
  o.frequencies = {200.0, 400.0, 600.0};
  // Power of the noise-free signal over an integer number of periods (2 pi / 200 s * 10).
  double p = 0.0;
  const int samples = 31416;
  for (int k = 0; k < samples; ++k) {
    double v = 0.0;
    for (double w : o.frequencies) v += std::sin(w * k * 1e-4);
    p += v * v;
  }
  EXPECT_NEAR(p / samples, 1.5, 1e-3);
}

TEST(Noise, RunSeedsAreDistinctAndDeterministic) {
  EXPECT_EQ(run_seed(1, 0, 0), run_seed(1, 0, 0));
  EXPECT_NE(run_seed(1, 0, 0), run_seed(1, 0, 1));
  EXPECT_NE(run_seed(1, 0, 0), run_seed(1, 1, 0));
  EXPECT_NE(run_seed(1, 0, 0), run_seed(2, 0, 0));
}

TEST(Tracking, TrueFrequencyRampsThroughNominalAtMidRun) {
  EXPECT_DOUBLE_EQ(true_frequency(200.0, 5.0, 5000, 10000, 1e-3), 200.0);
  EXPECT_DOUBLE_EQ(true_frequency(200.0, 5.0, 0, 10000, 1e-3), 175.0);
  EXPECT_NEAR(true_frequency(200.0, 2.0, 9999, 10000, 1e-3), 209.998, 1e-9);
}

TEST(Tracking, NoiseFreeRampIsTrackedWithSmallLag) {
  // Phase model phi = omega t + rate (t^2 - T t)/2: the instantaneous frequency is the
  // documented ramp, so a tracking run at 60 dB ends with a bias of a few rad/s at most.
  CampaignOptions o = small_campaign();
  o.samples = 10000;
  o.anf.p_0 = 1e-3;
  o.initial_fraction = 1.0;
  const RunOutcome out = simulate_run(o, Method::sgn, true, 60.0, 2.0, 7);
  for (double b : out.final_bias) EXPECT_LT(std::abs(b), 3.0);
}

TEST(Campaign, ValidateNamesTheField) {
  const auto field_of = [](CampaignOptions o) {
    try {
      o.validate();
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of(small_campaign()), "none");
  CampaignOptions o = small_campaign();
  o.frequencies = {};
  EXPECT_EQ(field_of(o), "anf.frequencies");
  o = small_campaign();
  o.frequencies = {200.0, 400.0, 4000.0};  // above pi/dT
  EXPECT_EQ(field_of(o), "anf.frequencies");
  o = small_campaign();
  o.bounds.omega_max = {220.0};
  EXPECT_EQ(field_of(o), "anf.bounds");
  o = small_campaign();
  o.runs = 0;
  EXPECT_EQ(field_of(o), "anf.runs");
  o = small_campaign();
  o.snr_db = {NAN};
  EXPECT_EQ(field_of(o), "anf.snr_db.0");
  o = small_campaign();
  o.ramp_rates = {5.0, 1000.0};  // 200 - 1000 * 1 s < 0
  EXPECT_EQ(field_of(o), "anf.tracking.rates.1");
  o.tracking = false;  // a rate that does not run is not judged
  EXPECT_EQ(field_of(o), "none");
  o.trace_rate = 1000.0;
  EXPECT_EQ(field_of(o), "anf.trace.rate");
  o = small_campaign();
  o.amplitudes = {1.0};
  EXPECT_EQ(field_of(o), "anf.amplitudes");
}

// Issue 27, defect 3: campaigns without a budget. Each count is computed here from the
// options (the oracle), and validate() names the key before anything is allocated.
TEST(Campaign, TheWorkBudgetNamesTheKeyBeforeAnyAllocation) {
  const auto error_of = [](const CampaignOptions& o) {
    try {
      o.validate();
    } catch (const InvalidArgument& e) {
      return e;
    }
    return InvalidArgument("none", "");
  };
  // The paper's campaign: 18 Table 2 rows + 18 Table 3 cell groups, 100 runs, 3 traces.
  CampaignOptions paper;
  paper.frequencies = {200.0, 400.0, 600.0};
  paper.bounds = {{180.0, 360.0, 540.0}, {220.0, 440.0, 660.0}};
  const CampaignWork w = campaign_work(paper);
  EXPECT_EQ(w.cases, 3u * 2u * 3u + 3u * 2u * 3u);
  EXPECT_EQ(w.traces, 3u);
  EXPECT_EQ(w.runs, 36.0 * 100.0 + 3.0);
  EXPECT_EQ(w.samples, 3603.0 * 10000.0);
  EXPECT_EQ(w.signals, 3u);  // rates 0 (Table 2 and the trace), 2, 5
  EXPECT_EQ(error_of(paper).field(), "none");

  CampaignOptions o = paper;
  o.runs = 1000000;  // 36e6 runs held: 2.26 GB at once before
  InvalidArgument e = error_of(o);
  EXPECT_EQ(e.field(), "anf.runs");
  EXPECT_NE(e.rule().find("36 cases x 1000000 runs + 3 traces = 36000003 runs, more than the budget of 1000000"),
            std::string::npos) << e.rule();
  o = paper;
  o.samples = 1000000000000;  // with tracking.rates [0]: bad_alloc before
  o.ramp_rates = {0.0};
  e = error_of(o);
  EXPECT_EQ(e.field(), "anf.samples");
  EXPECT_NE(e.rule().find("more than the budget of 1000000000 samples"), std::string::npos) << e.rule();
  o.tracking = false;  // named /anf/tracking/rates before
  EXPECT_EQ(error_of(o).field(), "anf.samples");
  // Within the sample budget but not the signals': 3 signals x 2e7 samples, 1 run each.
  o = paper;
  o.methods = {Method::rlm};
  o.supervision = {true};
  o.snr_db = {3.0};
  o.tracking_methods = {Method::rlm};
  o.ramp_rates = {1e-9, 2e-9};
  o.runs = 1;
  o.samples = 20000000;
  o.traces = false;
  e = error_of(o);
  EXPECT_EQ(e.field(), "anf.samples");
  EXPECT_NE(e.rule().find("3 noise-free signals (one per ramp rate) x 20000000 samples = 60000000 samples held"),
            std::string::npos) << e.rule();
  o.samples = 10000000;  // 3e7 held, 3e7 processed: within
  EXPECT_EQ(error_of(o).field(), "none");
}

TEST(Campaign, ATraceHoldsAtMostItsPointsAndTheLastSample) {
  // Count by brute force the samples k kept (k % d == 0 or the last one).
  for (std::size_t samples : {2u, 3u, 999u, 1000u, 1001u, 10000u, 12345u})
    for (std::size_t points : {2u, 3u, 7u, 1000u}) {
      const std::size_t d = trace_decimation(samples, points);
      std::size_t kept = 0;
      for (std::size_t k = 0; k < samples; ++k) kept += (k % d == 0 || k + 1 == samples) ? 1 : 0;
      EXPECT_LE(kept, points) << samples << " samples, " << points << " points";
      EXPECT_GE(kept, std::min(samples, points) / 2) << samples << " samples, " << points << " points";
      if (samples <= points) {
        EXPECT_EQ(kept, samples);
      }
    }
  CampaignOptions o = small_campaign();  // 2000 samples
  o.trace_points = 1000;
  o.methods = {Method::rlm};
  o.runs = 1;
  o.tracking = false;
  const CampaignResult r = run_campaign(o);
  ASSERT_EQ(r.traces.size(), 1u);
  EXPECT_LE(r.traces[0].time.size(), 1000u);
  EXPECT_DOUBLE_EQ(r.traces[0].time.back(), (o.samples - 1) * o.anf.sample_time);
}

TEST(Campaign, AnyThreadCountInTheRangeRuns) {
  CampaignOptions o = small_campaign();
  o.threads = 1024;  // the top of the range: the pool is never larger than the jobs
  o.runs = 2;
  o.samples = 200;
  const CampaignResult r = run_campaign(o);
  EXPECT_EQ(r.threads, 1024u);
  o.threads = 1025;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace
}  // namespace rgeso::estimation
