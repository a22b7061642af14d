// The VCM example of Piao et al. 2024 (Sec. 6; docs/tuning.md) for the tuning tests.
#pragma once

#include "observer/loop.h"
#include "observer/spec.h"
#include "test_util.h"  // kB0, kP1, kP2, vcm_structure, table4_rgeso

namespace rgeso::test {

inline std::vector<Disturbance> vcm_disturbances() { return {{200, 180, 220}, {400, 360, 440}, {600, 540, 660}}; }

// The spec (52) of Sec. 6: w_l = 300 rad/s, S_i = -100 dB, P_i = -80 dB at w_i (1 -+ 0.02),
// M = -40 dB; `band` false drops P_i.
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

// Table 4, RGESO column.
inline ObserverDesign table4_design() {
  ObserverDesign d;
  d.omega_o = 712.19;
  d.resonances = {{200, 1.00e6, 2.21}, {400, 33.85, 0.23}, {600, 95.61, 0.36}};
  return d;
}

}  // namespace rgeso::test
