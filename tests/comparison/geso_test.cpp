// Oracle: Tables 4 and 6 of Piao et al. 2024 (GESO_1..4 columns and RGESO), to one unit
// in the last printed digit (the paper's last digit is not rounded consistently, e.g.
// GESO_1 f_s = 1.6059e5 printed 1.60e5).
#include "comparison/geso.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algebra/errors.h"

#include "vcm_fixture.h"

namespace rgeso::comparison {
namespace {

struct Table6Column {
  const char* name;
  double omega_o, omega_o_unit;  // Table 4 and its last printed digit
  double gm_db;                  // NAN = Inf (no phase crossing)
  double pm_deg, tm_ms, wc, wc_unit, fs, fs_unit;
};

const Table6Column kColumns[] = {
    {"GESO_1", 5.00e5, 1e3, NAN, 89.51, 0.0031, 5.04e5, 1e3, 1.60e5, 1e3},
    {"GESO_2", 1.00e6, 1e4, NAN, 75.85, 0.0027, 4.90e5, 1e3, 1.56e5, 1e3},
    {"GESO_3", 3.15e4, 1e2, -20.07, 51.03, 0.0258, 3.45e4, 1e2, 1.10e4, 1e2},
    {"GESO_4", 9.52e3, 1e1, -10.01, 43.32, 0.0458, 1.65e4, 1e2, 5.25e3, 1e1},
    {"RGESO", 712.19, 0.01, -10.85, 81.21, 0.2790, 5080, 1, 1.62e3, 1e1},
};

TEST(Compare, ReproducesTables4And6) {
  const ClosedLoop rgeso(test::vcm_structure(), test::table4_design());
  const CompareResult r = compare_observers(rgeso, test::vcm_disturbances(), test::vcm_spec());
  EXPECT_EQ(r.compare_frequency, 660.0);
  EXPECT_EQ(r.compare_limit_db, -100.0);
  ASSERT_EQ(r.entries.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& e = r.entries[i];
    const auto& c = kColumns[i];
    SCOPED_TRACE(c.name);
    EXPECT_EQ(e.observer, c.name);
    EXPECT_NEAR(e.design.omega_o, c.omega_o, c.omega_o_unit);
    const Margins& m = e.analysis.margins;
    if (std::isnan(c.gm_db)) {
      EXPECT_FALSE(m.gain_margin_db.has_value());
    } else {
      ASSERT_TRUE(m.gain_margin_db.has_value());
      EXPECT_NEAR(*m.gain_margin_db, c.gm_db, 0.01);
    }
    ASSERT_TRUE(m.phase_margin_deg && m.delay_margin_s && m.crossover_frequency && m.sampling_frequency_hz);
    EXPECT_NEAR(*m.phase_margin_deg, c.pm_deg, 0.01);
    EXPECT_NEAR(*m.delay_margin_s * 1e3, c.tm_ms, 0.0001);
    EXPECT_NEAR(*m.crossover_frequency, c.wc, c.wc_unit);
    EXPECT_NEAR(*m.sampling_frequency_hz, c.fs, c.fs_unit);
    EXPECT_TRUE(e.analysis.poles.stable);
  }
  // (66) holds with equality for the GESOs.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(r.entries[i].gdy_at_compare_db, -100.0, 1e-6);
}

TEST(Compare, ExactGesoBandwidthsOf66) {
  // The roots of (66), evaluated independently in 50-digit arithmetic (docs/tuning.md):
  // 5.00e5, 1.00e6, 3.145e4, 9.52e3 at 660 rad/s; 4.997e5, 9.995e5, 2.998e4, 8.94e3 at 600.
  const double at660[] = {5.00e5, 1.00e6, 3.145e4, 9.52e3}, at600[] = {4.997e5, 9.995e5, 2.998e4, 8.94e3};
  const double unit660[] = {1e3, 1e4, 10, 10}, unit600[] = {100, 1e3, 10, 10};
  const auto orders = paper_geso_orders();
  for (std::size_t i = 0; i < 4; ++i) {
    const LoopStructure st = test::vcm_structure(ObserverType::geso, orders[i].n_o, orders[i].m);
    EXPECT_NEAR(geso_bandwidth(st, 660, -100), at660[i], unit660[i]) << orders[i].name;
    EXPECT_NEAR(geso_bandwidth(st, 600, -100), at600[i], unit600[i]) << orders[i].name;
  }
}

// Issue 27, defect 5: a spec asking -4946 dB ended compare in exit 3. Oracle: at the
// highest bandwidth searched, GESO_1's |G_d^y(j 660)| (evaluated here) is still above
// the limit, so (66) has no root and the comparison is refused naming the key.
TEST(Compare, AnUnreachableLimitIsBadInputNamingTheSpec) {
  const LoopStructure st = test::vcm_structure(ObserverType::geso, 0, 1);
  ObserverDesign fastest;
  fastest.omega_o = kMaxGesoBandwidth;
  const double floor_db = 20.0 * ClosedLoop(st, fastest).log_abs_gdy(660.0) / std::log(10.0);
  ASSERT_GT(floor_db, -4946.0);
  EXPECT_FALSE(reachable_geso_bandwidth(st, 660.0, -4946.0));
  EXPECT_THROW(geso_bandwidth(st, 660.0, -4946.0), NumericalError);
  Spec spec = test::vcm_spec();
  spec.attenuation_db = {-100.0, -100.0, -4946.0};
  const ClosedLoop rgeso(test::vcm_structure(), test::table4_design());
  try {
    (void)compare_observers(rgeso, test::vcm_disturbances(), spec);
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "spec.attenuation_db");
    EXPECT_NE(e.rule().find("S = -4946 dB of disturbance 2 at its max 660 rad/s, and no GESO_1 bandwidth up to 10000000000 rad/s"),
              std::string::npos) << e.rule();
  }
}

TEST(Compare, RgesoAmplifiesNoiseLeast) {
  // Fig. 8: the GESOs' high bandwidths amplify noise far more than the RGESO.
  const ClosedLoop rgeso(test::vcm_structure(), test::table4_design());
  const CompareResult r = compare_observers(rgeso, test::vcm_disturbances(), test::vcm_spec());
  const Comparison& rg = r.entries.back();
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GT(r.entries[i].noise.peak_db, rg.noise.peak_db) << r.entries[i].observer;
    EXPECT_GT(r.entries[i].noise.gain_db[1].gain_db, rg.noise.gain_db[1].gain_db) << r.entries[i].observer;
  }
  // Fig. 7: every G_r^y follows the same design dynamics closely (2-DOF decoupling).
  // The model's r-path is K(s) r = (k1 + k2 s) r of (19), so G_r^y ~ (k1 + k2 s) /
  // (s^2 + k2 s + k1), whose -3 dB bandwidth is near k2 = 4478 rad/s.
  for (const auto& e : r.entries) EXPECT_NEAR(e.gry_bandwidth, rg.gry_bandwidth, 0.06 * rg.gry_bandwidth) << e.observer;
}

}  // namespace
}  // namespace rgeso::comparison
