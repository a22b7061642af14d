// The tracking campaign of `simulate --campaign` (docs/implementation.md, "Tracking
// campaign"): seeded random steps and ramps of one disturbance's frequency inside its
// range, at several noise levels, each run measured as a change (simulation/changes.h)
// and compared with the fixed design placed at the true frequencies after the change.
// Frequencies in rad/s, times in s, attenuations in dB (20 log10 RMS e_d / RMS d).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "simulation/simulate.h"

namespace rgeso::simulation {

struct CampaignOptions {
  std::size_t runs = 12;                          // random patterns per noise level
  std::uint64_t seed = 1;                         // pattern generator seed (splitmix64)
  std::vector<double> noise_std{1e-6, 1e-5, 1e-4};  // y; the noise levels
  double step_fraction = 0.1;                     // 1; |to - from| <= fraction x nominal, inside [min, max]
  double ramp_rate = 30.0;                        // rad/s per s; the ramps' slope
  double hold_s = 0.6;                            // s; time before the change and after it ends
};

struct CampaignRun {
  double noise_std = 0.0;
  std::size_t disturbance = 0;
  ChangeFigures figures;                 // the change as measured in the adaptive run
  std::optional<double> fixed_true_db;   // the fixed design placed at the final frequencies, steady
  std::optional<double> lost_db;         // attenuation_db - fixed_true_db (when settled)
};

// min, median, 90th percentile (nearest rank), max of the values present (NaN without a
// value).
struct Distribution {
  std::size_t count = 0;
  double min = std::numeric_limits<double>::quiet_NaN(), median = std::numeric_limits<double>::quiet_NaN(),
         p90 = std::numeric_limits<double>::quiet_NaN(), max = std::numeric_limits<double>::quiet_NaN();

  // Its report keys (io/result_fields.h; NaN is written as null).
  template <class A>
  void visit(A& a) {
    a("count", count, "values");
    a("min", min, "smallest (null when count is 0)");
    a("median", median, "median");
    a("p90", p90, "90th percentile");
    a("max", max, "largest");
  }
};
Distribution distribution(std::vector<double> values);

struct CampaignLevel {
  double noise_std = 0.0;
  std::size_t runs = 0, settled = 0;
  Distribution step_settling_s;   // steps: settling time
  Distribution ramp_max_lag;      // ramps: max lag (fraction)
  Distribution lost_db;           // every settled run: attenuation lost against the fixed design at the truth

  // Its report keys (the report's simulation.campaign.levels[i]).
  template <class A>
  void visit(A& a) {
    a("noise_std", noise_std, "the noise level: standard deviation of the noise on y", "y");
    a("runs", runs, "runs at this level");
    a("settled", settled, "runs whose change settled");
    a.section("step_settling_s", step_settling_s, "steps: settling time (s)");
    a.section("ramp_max_lag", ramp_max_lag, "ramps: max lag (a fraction of w_true)");
    a.section("attenuation_lost_db", lost_db,
              "settled runs: attenuation after settling minus the fixed design's at the final true frequencies (dB)");
  }
};

struct CampaignResult {
  std::vector<CampaignRun> runs;
  std::vector<CampaignLevel> levels;
};

// `base` gives the plant mode, reference and the ANF settings (its disturbances, noise,
// duration and window are replaced per run); `anf` as for simulate(). Throws
// InvalidArgument("simulation.campaign.<key>") for runs 0, an empty or negative noise list,
// step_fraction outside (0, 1), ramp_rate or hold_s <= 0.
CampaignResult campaign(const ClosedLoop& loop, const implementation::DiscreteController& controller,
                        const std::vector<Disturbance>& ranges, const SimulationOptions& base,
                        const estimation::AnfOptions& anf, const CampaignOptions& c);

}  // namespace rgeso::simulation
