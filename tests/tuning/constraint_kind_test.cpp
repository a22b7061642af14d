// Constraint kinds of (52): their report names, and the lower bound w_o >= w_l, whose
// tolerance and violation mirror those of the upper bounds.
#include <gtest/gtest.h>

#include <iterator>
#include <string>
#include <vector>

#include "algebra/errors.h"
#include "observer/spec.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

// The names report.json gives `constraints[].name` (docs/report.md), in this order: (52)'s
// and the goals beyond it.
const char* const kReportNames[] = {"attenuation",  "band_low",     "band_high",   "hinf",
                                    "omega_min",    "stability",    "phase_margin", "gain_margin",
                                    "modulus_margin", "delay_margin", "disk_margin", "robust"};

TEST(ConstraintKind, NamesAreTheReportNamesAndParseBack) {
  std::vector<ConstraintKind> kinds = {
#define RGESO_TEST_KIND(kind, at_frequency) ConstraintKind::kind,
      RGESO_CONSTRAINT_KINDS(RGESO_TEST_KIND)
#undef RGESO_TEST_KIND
  };
  ASSERT_EQ(kinds.size(), std::size(kReportNames));
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(to_string(kinds[i]), kReportNames[i]);
    EXPECT_EQ(constraint_kind_from_string(kReportNames[i]), kinds[i]);
  }
  EXPECT_FALSE(at_frequency(ConstraintKind::omega_min));
  EXPECT_FALSE(at_frequency(ConstraintKind::stability));
  EXPECT_TRUE(at_frequency(ConstraintKind::hinf));
  try {
    constraint_kind_from_string("phase");
    FAIL() << "an unknown kind must throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "constraint");
    EXPECT_NE(std::string(e.what()).find("stability"), std::string::npos) << e.what();  // lists the kinds
  }
}

// Evaluates the Table 4 design with w_l moved to `omega_min` and returns its w_o >= w_l entry.
ConstraintValue omega_min_entry(double omega_min) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  Spec spec = test::vcm_spec();
  spec.omega_min = omega_min;
  const auto cs = evaluate_constraints(loop, analyse(loop), spec, {200, 400, 600});
  for (const auto& c : cs) {
    EXPECT_EQ(c.frequency != 0.0, at_frequency(c.kind)) << to_string(c.kind) << "[" << c.index << "]";
    if (c.kind == ConstraintKind::omega_min) return c;
  }
  ADD_FAILURE() << "no omega_min constraint";
  return {};
}

TEST(ConstraintKind, OmegaMinIsALowerBoundWithRelativeTolerance) {
  const double wo = test::table4_design().omega_o;  // 712.19 rad/s
  const ConstraintValue below = omega_min_entry(300.0);
  EXPECT_TRUE(below.satisfied);
  EXPECT_FALSE(below.active);
  EXPECT_EQ(below.violation, 0.0);
  EXPECT_EQ(below.value, wo);
  EXPECT_FALSE(below.in_db);
  // Within kConstraintToleranceRel of the limit: met and active, on either side.
  for (double f : {1.0 - 0.5 * kConstraintToleranceRel, 1.0 + 0.5 * kConstraintToleranceRel}) {
    const ConstraintValue edge = omega_min_entry(wo * f);
    EXPECT_TRUE(edge.satisfied) << f;
    EXPECT_TRUE(edge.active) << f;
  }
  // w_l = 800 > w_o: violated by w_l - w_o.
  const ConstraintValue above = omega_min_entry(800.0);
  EXPECT_FALSE(above.satisfied);
  EXPECT_FALSE(above.active);
  EXPECT_NEAR(above.violation, 800.0 - wo, 1e-12 * 800.0);
}

}  // namespace
}  // namespace rgeso
