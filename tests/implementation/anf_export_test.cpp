// The ANF export's choices (docs/implementation.md, "The ANF in C"): which estimator,
// supervision, initial estimates, and the test signal's frequency step.
#include <gtest/gtest.h>

#include "implementation/anf_export.h"

namespace rgeso::implementation {
namespace {

estimation::CampaignOptions campaign() {
  estimation::CampaignOptions o;
  o.frequencies = {100.0, 300.0};
  o.bounds.omega_min = {90.0, 300.0};
  o.bounds.omega_max = {120.0, 300.0};
  o.anf.sample_time = 1e-3;
  return o;
}

TEST(AnfExport, FirstMethodSupervisionWhenListedNominalStart) {
  estimation::CampaignOptions o = campaign();
  o.methods = {estimation::Method::cascaded_rpe, estimation::Method::rlm};
  o.supervision = {false, true};
  AnfExport a = anf_export(o);
  EXPECT_EQ(a.method, estimation::Method::cascaded_rpe);
  EXPECT_TRUE(a.options.supervision);
  EXPECT_EQ(a.omega_initial, o.frequencies);
  EXPECT_EQ(a.amplitudes, (std::vector<double>{1.0, 1.0}));
  o.supervision = {false};
  EXPECT_FALSE(anf_export(o).options.supervision);
}

// The truth steps at the midpoint to the middle of the upper half of each range (of the
// lower half when the range has no upper half); the estimator's first output is the C++
// estimator's after one sample, which starts at the nominal frequencies.
TEST(AnfExport, TestSignalStepsInsideTheRanges) {
  AnfExport a = anf_export(campaign());
  const AnfVectors v = anf_vectors(a, 100);
  ASSERT_EQ(v.v.size(), 100u);
  EXPECT_EQ(v.truth[49], (std::vector<double>{100.0, 300.0}));
  EXPECT_EQ(v.truth[50], (std::vector<double>{110.0, 300.0}));
  for (const auto& e : v.estimates)
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_GE(e[i], a.bounds.omega_min[i] - 1e-9);  // the supervision (46) holds
      EXPECT_LE(e[i], a.bounds.omega_max[i] + 1e-9);
    }
}

}  // namespace
}  // namespace rgeso::implementation
