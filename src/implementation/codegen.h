// Firmware code for a discrete controller (docs/implementation.md): controller.h and
// controller.c (C99, no dependencies but <math.h> for set_frequency), and controller.m
// (Octave/MATLAB: the controller as an `ss` model and its sections as `tf`).
#pragma once

#include <string>

#include "implementation/controller.h"

namespace rgeso::implementation {

struct GeneratedCode {
  std::string header;  // controller.h
  std::string source;  // controller.c
  std::string octave;  // controller.m
};

// The C code runs the block form of discretise(): the core state space, the sections in
// transposed direct form II, the reference taps and the delay line, with the per-sample
// loop solved by the 2 x 2 system of docs/implementation.md; set_frequency recomputes
// section i from (zeta_n, zeta_d, w) with the closed forms of resonant_section (in double)
// and the loop's coefficients after it. `prefix` names every symbol (e.g. rgeso_).
GeneratedCode generate_code(const DiscreteController& c, Precision precision, const std::string& prefix = "rgeso_");

// c with every coefficient (core, sections, reference) rounded to float, re-assembled.
DiscreteController rounded_to_float(const DiscreteController& c);

}  // namespace rgeso::implementation
