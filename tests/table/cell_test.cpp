// table::check_cell on hand-made corner designs: the statuses without a midpoint run,
// the basin-jump rule against its definition (corner values spanning more than the
// ratio), and the midpoint's design: on a one-axis cell the multilinear interpolation at
// the midpoint is the mean of the two corners, computed here; the midpoint's analysis is
// the margins of that design (analyse on the same loop, run here).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "implementation/controller.h"
#include "implementation/sampled_data.h"
#include "observer/analysis.h"
#include "table/cell.h"
#include "vcm_fixture.h"

namespace rgeso::table {
namespace {

PointDesign design(double w, std::vector<double> zn, std::vector<double> zd) {
  PointDesign d;
  d.has_design = true;
  d.omega_o = w;
  d.zeta_n = std::move(zn);
  d.zeta_d = std::move(zd);
  return d;
}

PointProblem vcm_problem(const std::vector<double>& /*midpoint*/) {
  PointProblem p;
  p.mode = Mode::margins;
  p.loop = test::vcm_structure();
  p.disturbances = test::vcm_nominal();
  p.resonance_omegas = {200, 400, 600};
  return p;
}

TEST(Cell, QuantitiesAreOmegaThenZetaNThenZetaD) {
  const PointDesign d = design(700, {1, 2, 3}, {4, 5, 6});
  const std::vector<std::string> n = quantity_names(3);
  ASSERT_EQ(n.size(), 7u);
  EXPECT_EQ(n[0], "omega_o");
  EXPECT_EQ(n[1], "zeta_n_1");
  EXPECT_EQ(n[6], "zeta_d_3");
  for (std::size_t q = 0; q < 7; ++q) EXPECT_EQ(quantity(d, q), q == 0 ? 700.0 : static_cast<double>(q));
}

TEST(Cell, ACornerWithoutDesignFailsTheCell) {
  const Grid g({{1.0, 2.0}});
  PointDesign none;
  const CellCheck c = check_cell(g, {0}, {design(700, {1}, {1}), none}, 10.0, true, vcm_problem);
  EXPECT_EQ(c.status, CellStatus::corner_failed);
  EXPECT_EQ(c.status_name(), "corner_failed");
  EXPECT_FALSE(c.result.has_value());
}

TEST(Cell, BasinJumpIsASpanOverTheRatio) {
  const Grid g({{1.0, 2.0}});
  // zeta_n spans a factor 12 (> 10), zeta_d a factor 1.5: only zeta_n_1 jumps.
  const std::vector<PointDesign> ds = {design(700, {1.0}, {2.0}), design(710, {12.0}, {3.0})};
  const CellCheck c = check_cell(g, {0}, ds, 10.0, false, vcm_problem);
  EXPECT_EQ(c.status, CellStatus::not_checked);
  ASSERT_EQ(c.basin.size(), 1u);
  EXPECT_EQ(c.basin[0], "zeta_n_1");
  const CellCheck wide = check_cell(g, {0}, ds, 20.0, false, vcm_problem);
  EXPECT_TRUE(wide.basin.empty());
}

TEST(Cell, MidpointDesignIsTheCornersMean) {
  const Grid g({{10.0, 20.0}});
  const ObserverDesign a = test::table4_design(700.0), b = test::table4_design(740.0);
  std::vector<PointDesign> ds;
  for (const ObserverDesign& x : {a, b}) {
    PointDesign d;
    d.has_design = true;
    d.omega_o = x.omega_o;
    for (const auto& r : x.resonances) {
      d.zeta_n.push_back(r.zeta_n);
      d.zeta_d.push_back(r.zeta_d * (&x == &b ? 1.2 : 1.0));
    }
    ds.push_back(d);
  }
  const CellCheck c = check_cell(g, {0}, ds, 10.0, true, vcm_problem);
  ASSERT_EQ(c.status, CellStatus::checked);
  ASSERT_TRUE(c.result && c.result->loop && c.result->analysis);
  EXPECT_DOUBLE_EQ(c.midpoint.at(0), 15.0);
  const ObserverDesign m = c.result->loop->design();
  EXPECT_NEAR(m.omega_o, 720.0, 1e-9);
  const std::vector<double> omegas = {200, 400, 600};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.resonances[i].zeta_n, 0.5 * (ds[0].zeta_n[i] + ds[1].zeta_n[i]), 1e-9 * ds[0].zeta_n[i]);
    EXPECT_NEAR(m.resonances[i].zeta_d, 0.5 * (ds[0].zeta_d[i] + ds[1].zeta_d[i]), 1e-9 * ds[0].zeta_d[i]);
    EXPECT_DOUBLE_EQ(m.resonances[i].omega, omegas[i]);
  }
  // The midpoint's verdict is that of the interpolated design's own analysis.
  const LoopAnalysis direct = analyse(ClosedLoop(test::vcm_structure(), m));
  EXPECT_EQ(c.result->analysis->poles.stable, direct.poles.stable);
  EXPECT_EQ(c.status_name(), to_string(c.result->status));
}

// With a sampling frequency the midpoint's design is analysed on the sampled-data loop:
// its margins and constraints are the export's sampled analysis of the same design (run
// here through implementation:: directly), not the continuous loop's.
TEST(Cell, OnTheSampledLoopTheMidpointIsTheExportsAnalysis) {
  const Grid g({{10.0, 20.0}});
  std::vector<PointDesign> ds;
  for (double w : {700.0, 740.0}) {
    const ObserverDesign x = test::table4_design(w);
    PointDesign d;
    d.has_design = true;
    d.omega_o = x.omega_o;
    for (const auto& r : x.resonances) {
      d.zeta_n.push_back(r.zeta_n);
      d.zeta_d.push_back(r.zeta_d);
    }
    ds.push_back(d);
  }
  implementation::ImplementationOptions io;
  io.sampling_frequency_hz = 5000;
  io.delay_samples = 1;
  const Spec spec = test::vcm_spec();
  auto sampled_problem = [&](const std::vector<double>& m) {
    PointProblem p = vcm_problem(m);
    p.spec = spec;
    p.sampled = io;
    return p;
  };
  const CellCheck c = check_cell(g, {0}, ds, 10.0, true, sampled_problem);
  ASSERT_EQ(c.status, CellStatus::checked);
  ASSERT_TRUE(c.result && c.result->loop && c.result->analysis);
  const ClosedLoop loop(test::vcm_structure(), c.result->loop->design());
  const implementation::DiscreteController dc = implementation::discretise(loop, 1.0 / 5000, io);
  const implementation::SampledAnalysis a =
      implementation::analyse_sampled(loop, analyse(loop), dc, &spec, std::vector<double>{200, 400, 600});
  ASSERT_EQ(c.result->constraints.size(), a.constraints.size());
  for (std::size_t i = 0; i < a.constraints.size(); ++i) EXPECT_DOUBLE_EQ(c.result->constraints[i].value, a.constraints[i].value) << i;
  EXPECT_EQ(c.result->analysis->poles.stable, a.stable);
  ASSERT_TRUE(a.analysis.margins.phase_margin_deg && c.result->analysis->margins.phase_margin_deg);
  EXPECT_DOUBLE_EQ(*c.result->analysis->margins.phase_margin_deg, *a.analysis.margins.phase_margin_deg);
  // At 5 kHz with a sample of delay the sampled loop differs from the continuous one.
  const LoopAnalysis cont = analyse(loop);
  ASSERT_TRUE(cont.margins.phase_margin_deg);
  EXPECT_GT(std::abs(*cont.margins.phase_margin_deg - *a.analysis.margins.phase_margin_deg), 1.0);
}

}  // namespace
}  // namespace rgeso::table
