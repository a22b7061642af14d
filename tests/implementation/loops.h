// Loops of the implementation tests besides the VCM: a q = 1, n = 3 plant with a full
// observer, and a q = 1, n = 2 loop whose observer carries one plant state (n_o = 1 < n).
#pragma once

#include "observer/loop.h"

namespace rgeso::test {

// Gp = 2 / ((s + 1)(s + 2)(s + 5)), b0 = 2, n = 3, q = 1, (s + 20)^3 control poles,
// n_o = 3, m = 1, w_o = 150, one resonance at 40 rad/s.
inline ClosedLoop third_order_loop(StateFeedback feedback = StateFeedback::observer,
                                   ReferencePath ref = ReferencePath::derivatives) {
  LoopStructure st;
  st.plant_num = Polynomial({2.0});
  st.plant_den = Polynomial({10.0, 17.0, 8.0, 1.0});
  st.b0 = 2.0;
  st.n = 3;
  st.q = 1;
  st.k = controller_gains_from_bandwidth(3, 20.0, 1.0);
  st.n_o = 3;
  st.m = 1;
  st.feedback = feedback;
  st.reference = ref;
  ObserverDesign d;
  d.omega_o = 150.0;
  d.resonances = {{40.0, 8.0, 0.4}};
  return ClosedLoop(st, d);
}

// Gp = 5 / (s (s + 3)), b0 = 5, n = 2, q = 1, n_o = 1, m = 2, w_o = 200, resonances at
// 30 and 70 rad/s.
inline ClosedLoop reduced_observer_loop() {
  LoopStructure st;
  st.plant_num = Polynomial({5.0});
  st.plant_den = Polynomial({0.0, 3.0, 1.0});
  st.b0 = 5.0;
  st.n = 2;
  st.q = 1;
  st.k = controller_gains_from_bandwidth(2, 25.0, 0.8);
  st.n_o = 1;
  st.m = 2;
  st.feedback = StateFeedback::observer;
  ObserverDesign d;
  d.omega_o = 200.0;
  d.resonances = {{30.0, 6.0, 0.3}, {70.0, 3.0, 0.7}};
  return ClosedLoop(st, d);
}

}  // namespace rgeso::test
