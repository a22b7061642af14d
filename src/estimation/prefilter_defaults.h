// Default edges of the band-pass prefilter (prefilter.h) when the config leaves them
// out: the pass band spans the supervision ranges (46) with an octave to spare on each
// side, and the low-pass edge stays below 0.9 of the Nyquist frequency pi/dT so its
// prewarped design is well conditioned. Units: rad/s, dT in s.
#pragma once

#include "estimation/anf.h"

namespace rgeso::estimation {

// 0.5 min_i omega_i^- (needs a non-empty bounds.omega_min).
double default_prefilter_low(const FrequencyBounds& bounds);

// min(2 max_i omega_i^+, 0.9 pi/dT) (needs a non-empty bounds.omega_max).
double default_prefilter_high(const FrequencyBounds& bounds, double sample_time);

}  // namespace rgeso::estimation
