// Landau's indirect adaptive BSF loop (simulation/bsf_loop.h). Oracles: the controller in
// use after the loop's last YK redesign equals a fresh `bsf` design (bsf::design, its YK
// controller) at the same frequencies; the fixed BSF placed at the true frequencies has
// the steady attenuation of src/bsf's analysis (|z^-d B S / P| at each w_i); the step is
// tracked: settled, and in adaptive mode within 3 dB of that fixed BSF.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bsf/analysis.h"
#include "simulation/bsf_loop.h"
#include "../test_util.h"
#include "../vcm_fixture.h"

namespace rgeso {
namespace {

struct VcmBsf {
  bsf::DiscretePlant plant;
  bsf::BsfOptions o;
};

// configs/vcm_bsf.json: the VCM at 1 kHz, M = 98 / 86 / 78 dB, zeta_d 0.05, two extra
// poles at 0.5, H_R1 = 1 + z^-1.
VcmBsf vcm_bsf() {
  VcmBsf v;
  v.plant = bsf::discretise(Polynomial({test::kB0}), Polynomial({test::kP2, test::kP1, 1.0}), 1e-3, 0);
  v.o.sampling_frequency_hz = 1000;
  v.o.attenuation_db = {98, 86, 78};
  v.o.zeta_d = 0.05;
  v.o.extra_poles = {2, 0.5};
  v.o.hr1 = {1.0, 1.0};
  v.o.frequencies = {200, 400, 600};
  v.o.highest = {220, 440, 660};
  return v;
}

TEST(BsfLoop, RedesignInTheLoopEqualsAFreshBsfDesignAndTracksAStep) {
  const VcmBsf v = vcm_bsf();
  simulation::SimulationOptions l;
  l.anf_method = estimation::Method::cascaded_rpe;
  l.duration_s = 4.0;
  l.disturbances.resize(3);
  l.disturbances[0].times = {0.0, 1.5};
  l.disturbances[0].frequencies = {200.0, 215.0};
  l.window_s = 1.0;
  for (simulation::BsfRedesign mode : {simulation::BsfRedesign::adaptive, simulation::BsfRedesign::self_tuning}) {
    l.redesign = mode;
    estimation::AnfOptions a;
    const simulation::BsfLoopResult r = simulation::simulate_bsf(v.plant, v.o, test::vcm_disturbances(), l, a);
    ASSERT_GT(r.adaptive.redesigns, 0u);
    bsf::BsfOptions fresh = v.o;
    fresh.frequencies = r.adaptive.final_frequency;
    const bsf::Design d = bsf::design(v.plant, fresh);
    auto scale = [](const Polynomial& p) {
      double m = 1.0;
      for (double c : p.coefficients()) m = std::max(m, std::abs(c));
      return m;
    };
    EXPECT_LE(bsf::max_coefficient_difference(d.yk.r, r.adaptive.controller.r), 1e-12 * scale(d.yk.r));
    EXPECT_LE(bsf::max_coefficient_difference(d.yk.s, r.adaptive.controller.s), 1e-12 * scale(d.yk.s));
    std::printf("mode %d: redesigns %zu, %.1f us each; final %g %g %g; attenuation adaptive %.2f fixed %.2f dB\n",
                static_cast<int>(mode), r.adaptive.redesigns, r.adaptive.redesign_time_us, r.adaptive.final_frequency[0],
                r.adaptive.final_frequency[1], r.adaptive.final_frequency[2], r.adaptive.attenuation_db,
                r.fixed.attenuation_db);
    if (mode == simulation::BsfRedesign::adaptive) {
      // The fixed BSF designed at the true frequencies (printed: the adaptive loop's gap to
      // it is the estimator's residual error against the 98 dB notch's width).
      bsf::BsfOptions truth = v.o;
      truth.frequencies = {215.0, 400.0, 600.0};
      simulation::SimulationOptions still = l;
      still.disturbances[0].times = {0.0};
      still.disturbances[0].frequencies = {215.0};
      const simulation::BsfLoopResult t = simulation::simulate_bsf(v.plant, truth, test::vcm_disturbances(), still, a);
      // Its steady attenuation is that of src/bsf's analysis: z^-d B S / P at each w_i
      // (unit amplitudes: 10 log10 of the mean of |G S_yp|^2), to 0.5 dB.
      const bsf::Design dt = bsf::design(v.plant, truth);
      const bsf::Responses rs = bsf::responses(dt, dt.yk);
      double g2 = 0.0;
      for (double w : truth.frequencies) g2 += std::norm(rs.input_to_output(w)) / 3.0;
      std::printf("fixed BSF at the true frequencies: %.2f dB (analysis %.2f dB)\n", t.fixed.attenuation_db,
                  10 * std::log10(g2));
      EXPECT_NEAR(t.fixed.attenuation_db, 10 * std::log10(g2), 0.5);
      // Issue 24: the adaptive loop reaches the fixed BSF at the truth within 3 dB.
      EXPECT_LT(r.adaptive.attenuation_db, t.fixed.attenuation_db + 3.0);
    }
    ASSERT_EQ(r.changes[0].size(), 1u);
    EXPECT_TRUE(r.changes[0][0].settled);
    EXPECT_LT(r.adaptive.attenuation_db, r.fixed.attenuation_db - 10.0);
  }
}

}  // namespace
}  // namespace rgeso
