// Tuning a GESO: (52) has the single variable w_o, and with only S_i and M the optimum is
// where the binding attenuation constraint is active, i.e. the root of (66) at the
// binding frequency. At 600 rad/s the GESO_1..4 bandwidths are 4.997e5, 9.995e5, 2.998e4,
// 8.94e3 (evaluated independently in 50-digit arithmetic; Table 4's are at 660 rad/s;
// docs/tuning.md).
#include <gtest/gtest.h>

#include "comparison/geso.h"
#include "tuning/tune.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

TEST(TuneGeso, OptimumIsTheRootOfEq66AtTheBindingFrequency) {
  const int no[] = {0, 1, 1, 1}, m[] = {1, 1, 2, 3};
  const double printed[] = {4.997e5, 9.995e5, 2.998e4, 8.94e3};
  Spec spec = test::vcm_spec(/*band=*/false);
  for (int i = 0; i < 4; ++i) {
    const LoopStructure st = test::vcm_structure(ObserverType::geso, no[i], m[i]);
    const tuning::Result r = tuning::tune(st, test::vcm_disturbances(), spec, std::nullopt);
    ASSERT_EQ(r.status, tuning::Status::optimal) << "GESO_" << i + 1 << ": " << r.message;
    // Independent oracle: the 1-D root of |F_i(j 600)| = S_3.
    const double root = comparison::geso_bandwidth(st, 600.0, -100.0);
    EXPECT_NEAR(r.design.omega_o / root, 1.0, 1e-3) << "GESO_" << i + 1;
    EXPECT_NEAR(root / printed[i], 1.0, 1e-3) << "GESO_" << i + 1;  // the independent 50-digit roots
  }
}

}  // namespace
}  // namespace rgeso
