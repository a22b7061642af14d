// The export workflow against the implementation area's functions run directly and the
// Nyquist rule: with a given f_s the run is discretise + analyse_sampled + compare of that
// f_s; a rate whose Nyquist frequency pi f_s does not exceed the highest disturbance
// frequency is refused naming the key; --fs auto returns a rate whose sampled loop passes
// while the failing end of its final bracket, recomputed here, does not.
#include <gtest/gtest.h>

#include <cmath>

#include "algebra/errors.h"
#include "implementation/controller.h"
#include "implementation/export.h"
#include "implementation/sampled_data.h"
#include "vcm_fixture.h"
#include "workflow/export_run.h"

namespace rgeso::workflow {
namespace {

using namespace rgeso::implementation;

const std::vector<double> kOmegas = {200, 400, 600};

ImplementationOptions at(std::optional<double> fs) {
  ImplementationOptions o;
  o.sampling_frequency_hz = fs;
  o.delay_samples = 1;
  o.validate();
  return o;
}

TEST(ExportRun, GivenRateIsTheSampledAnalysisOfThatRate) {
  const ClosedLoop loop = test::vcm_loop();
  const Spec spec = test::vcm_spec();
  const ExportRun run = run_export(loop, test::vcm_disturbances(), &spec, kOmegas, at(20000.0));
  ASSERT_TRUE(run.options.sampling_frequency_hz.has_value());
  EXPECT_EQ(*run.options.sampling_frequency_hz, 20000.0);
  EXPECT_FALSE(run.search.has_value());
  EXPECT_DOUBLE_EQ(run.controller.sample_time, 1.0 / 20000.0);
  const LoopAnalysis cont = analyse(loop);
  const DiscreteController c = discretise(loop, 1.0 / 20000.0, at(20000.0));
  const SampledAnalysis direct = analyse_sampled(loop, cont, c, &spec, kOmegas);
  EXPECT_EQ(run.sampled.stable, direct.stable);
  ASSERT_EQ(run.sampled.constraints.size(), direct.constraints.size());
  for (std::size_t i = 0; i < direct.constraints.size(); ++i)
    EXPECT_DOUBLE_EQ(run.sampled.constraints[i].value, direct.constraints[i].value) << i;
  const std::vector<ConstraintValue> cc = evaluate_constraints(loop, cont, spec, kOmegas);
  EXPECT_EQ(run.ok(), compare(cont, cc, direct).ok());
  EXPECT_FALSE(run.rounded.has_value());  // double precision: no rounded loop
}

TEST(ExportRun, NyquistBelowTheHighestDisturbanceIsRefused) {
  // The disturbances reach 660 rad/s: pi f_s must exceed it, f_s > 210.08 Hz.
  const ClosedLoop loop = test::vcm_loop();
  try {
    (void)run_export(loop, test::vcm_disturbances(), nullptr, kOmegas, at(660.0 / 3.14159265358979323846 * 0.999));
    FAIL() << "a rate below the Nyquist bound was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "implementation.sampling_frequency_hz");
  }
}

TEST(ExportRun, AutoRateIsTheLowerEndOfAPassingBracket) {
  const ClosedLoop loop = test::vcm_loop();
  ImplementationOptions o = at(std::nullopt);
  o.delay_samples = 0;  // the search then ends at a moderate rate
  const ExportRun run = run_export(loop, test::vcm_disturbances(), nullptr, kOmegas, o);
  ASSERT_TRUE(run.search.has_value());
  ASSERT_TRUE(run.search->found);
  EXPECT_TRUE(run.ok());
  EXPECT_EQ(*run.options.sampling_frequency_hz, run.search->sampling_frequency_hz);
  if (run.search->highest_failing_hz > 0) {
    ImplementationOptions f = o;
    f.sampling_frequency_hz = run.search->highest_failing_hz;
    const ExportRun below = run_export(loop, test::vcm_disturbances(), nullptr, kOmegas, f);
    EXPECT_FALSE(below.ok()) << "the failing end " << run.search->highest_failing_hz << " Hz passes";
  }
}

}  // namespace
}  // namespace rgeso::workflow
