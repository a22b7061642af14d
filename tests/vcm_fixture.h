// The voice-coil motor (VCM) example of the RGESO paper (Piao et al. 2024, Section 6):
// plant (58), the controller gains of Section 6.2, the Table 4 RGESO design, the
// disturbances at the nominal and drifting frequencies and the example specification.
// The one copy of these numbers for every test and benchmark (configs/vcm_paper.json
// carries the same design for the CLI tests). Needs the observer area.
#pragma once

#include <vector>

#include "observer/loop.h"
#include "observer/spec.h"
#include "test_util.h"

namespace rgeso::test {

// Plant (58): b0 / (s^2 + p1 s + p2).
constexpr double kB0 = 2.239e4, kP1 = 131.5, kP2 = 84.9;

// The VCM loop structure: plant (58), gains k1 = 20 b0, k2 = 0.2 b0 (Section 6.2), the
// observer of `type` (GESO order n_o and m for the Table 4 GESO columns).
inline LoopStructure vcm_structure(ObserverType type = ObserverType::rgeso, int n_o = 0, int m = 1) {
  LoopStructure s;
  s.plant_num = Polynomial({kB0});
  s.plant_den = Polynomial({kP2, kP1, 1.0});
  s.b0 = kB0;
  s.n = 2;
  s.q = 2;
  s.k = {20 * kB0, 0.2 * kB0};
  s.observer = type;
  s.n_o = n_o;
  s.m = m;
  return s;
}

// Table 4, RGESO column: w_o = 712.19 and (zeta_n, zeta_d) per resonance, with the
// resonances at `omega` (default the nominal 200, 400, 600 rad/s). Table 5 varies w_o.
inline ObserverDesign table4_design(double omega_o = 712.19, const std::vector<double>& omega = {200, 400, 600}) {
  const double zeta_n[] = {1.00e6, 33.85, 95.61}, zeta_d[] = {2.21, 0.23, 0.36};
  ObserverDesign d;
  d.omega_o = omega_o;
  for (std::size_t i = 0; i < 3; ++i) d.resonances.push_back({omega.at(i), zeta_n[i], zeta_d[i]});
  return d;
}

// The closed loop of the VCM with the Table 4 design.
inline ClosedLoop vcm_loop(double omega_o = 712.19, const std::vector<double>& omega = {200, 400, 600}) {
  return ClosedLoop(vcm_structure(), table4_design(omega_o, omega));
}

// Disturbances at the nominal frequencies (no drift).
inline std::vector<Disturbance> vcm_nominal() { return {{200, 200, 200}, {400, 400, 400}, {600, 600, 600}}; }

// Disturbances drifting +-10 % around 200, 400, 600 rad/s.
inline std::vector<Disturbance> vcm_disturbances() { return {{200, 180, 220}, {400, 360, 440}, {600, 540, 660}}; }

// The example specification of the tuning docs (configs/vcm_tune.json): omega_min 300,
// attenuation -100 dB at each w_i, band -80 dB over +-2 % (dropped when `band` is false),
// ||G_d^y||_inf <= -40 dB, zeta in [1e-3, 1e6].
inline Spec vcm_spec(bool band = true) {
  Spec sp;
  sp.omega_min = 300;
  sp.attenuation_db = {-100, -100, -100};
  if (band) {
    sp.band_db = {-80, -80, -80};
    sp.band_fraction = {0.02, 0.02, 0.02};
  }
  sp.hinf_db = -40;
  sp.zeta_min = 1e-3;
  sp.zeta_max = 1e6;
  return sp;
}

}  // namespace rgeso::test
