// Lightly damped RGESO designs on the VCM plant, of the shape `tune` returns without the
// band constraints P_i: zeta_d at its 1e-3 bound and small zeta_n (rad/s) on some
// resonances. N = 3 is the VCM's 200, 400, 600 rad/s; N = 4 and 6 add resonances 200 rad/s
// apart. Each was tuned once with the tool and entered here, so the robust tests and the
// robust benchmark check the same families. Needs the observer area.
#pragma once

#include <vector>

#include "observer/loop.h"
#include "vcm_fixture.h"

namespace rgeso::test {

inline ClosedLoop lightly_damped(int N) {
  ObserverDesign d;
  if (N == 3) {
    d.omega_o = 484.45;
    d.resonances = {{200, 0.7277, 1e-3}, {400, 0.2466, 1e-3}, {600, 1e6, 2.003}};
  } else if (N == 4) {
    d.omega_o = 9239.3;
    d.resonances = {{200, 1e6, 22.16}, {400, 1e6, 6738.7}, {600, 0.002, 0.00111}, {800, 0.00254, 1e-3}};
  } else {
    d.omega_o = 3547.4;
    d.resonances = {{200, 1e6, 47.97}, {400, 2089.0, 27024.0}, {600, 1e6, 139.39},
                    {800, 0.00199, 0.001125}, {1000, 0.003778, 1e-3}, {1200, 0.006073, 1e-3}};
  }
  return ClosedLoop(vcm_structure(), d);
}

// The ranges w_i (1 -+ F) around the design's resonance frequencies.
inline std::vector<Disturbance> ranges(const ClosedLoop& loop, double F) {
  std::vector<Disturbance> d;
  for (const auto& r : loop.design().resonances) d.push_back({r.omega, r.omega * (1 - F), r.omega * (1 + F)});
  return d;
}

}  // namespace rgeso::test
