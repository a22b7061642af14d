// Oracle: the RGESO paper's Tables 5 and 6 (Piao et al. 2024, Section 6).
#include <gtest/gtest.h>

#include <cmath>

#include "observer/analysis.h"
#include "observer/loop.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

using test::table4_design;
using test::vcm_structure;

struct Row {
  double omega_o, gm_db, pm_deg, tm_ms, wc;
};

// Table 5, columns w_o = 2000, 1000, 900, 800, 712.19 (rows GM, PM, t_m, W_c).
class Table5 : public ::testing::TestWithParam<Row> {};

TEST_P(Table5, MarginsMatchPrintedDigits) {
  const Row r = GetParam();
  ClosedLoop loop(vcm_structure(ObserverType::rgeso, 0, 1), table4_design(r.omega_o));
  const LoopAnalysis a = analyse(loop);
  ASSERT_TRUE(a.margins.gain_margin_db.has_value());
  // Tolerance: one unit in the last printed digit. The paper's last digit is not
  // rounded consistently (w_o = 1000: PM = 79.7951 printed 79.79; w_o = 800:
  // t_m = 0.27187 printed 0.2718; w_o = 712.19: GM = -10.8470 printed -10.85).
  EXPECT_NEAR(*a.margins.gain_margin_db, r.gm_db, 0.01);
  EXPECT_NEAR(*a.margins.phase_margin_deg, r.pm_deg, 0.01);
  EXPECT_NEAR(*a.margins.delay_margin_s * 1e3, r.tm_ms, 0.0001);
  EXPECT_NEAR(*a.margins.crossover_frequency, r.wc, 1.0);
  EXPECT_NEAR(*a.margins.sampling_frequency_hz, *a.margins.crossover_frequency / M_PI, 1e-9);
  EXPECT_TRUE(a.poles.stable);
}

INSTANTIATE_TEST_SUITE_P(Paper, Table5,
                         ::testing::Values(Row{2000, -21.28, 77.12, 0.2057, 6544}, Row{1000, -14.07, 79.79, 0.2572, 5415},
                                           Row{900, -13.05, 80.24, 0.2643, 5299}, Row{800, -11.93, 80.73, 0.2718, 5183},
                                           Row{712.19, -10.85, 81.21, 0.2790, 5080}));

}  // namespace
}  // namespace rgeso
