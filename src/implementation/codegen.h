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
// `form` direct or delta (SectionForm::automatic is resolved by resolve_section_form);
// the delta form runs each section as out = g0 x + s1, s1 += T (-d1 s1 + s2 + e1 x),
// s2 += T (-d2 s1 + e2 x) (DeltaSection), its set_frequency the closed forms of
// resonant_delta_section. Every form also outputs the observer's f_hat of the last step
// (`<prefix>controller_f_hat`, assemble_f_hat).
GeneratedCode generate_code(const DiscreteController& c, Precision precision, SectionForm form = SectionForm::direct,
                            const std::string& prefix = "rgeso_");

// automatic -> delta when some section has w_i T below kDeltaThresholdFloat (float) or
// kDeltaThresholdDouble (double), else direct; direct and delta are returned as given.
SectionForm resolve_section_form(const DiscreteController& c, Precision precision, SectionForm form);

// A number as a C literal (17 significant digits, "f" suffix when single; infinity as
// HUGE_VAL), shared by the generated controller and ANF.
std::string c_number(double v, bool single);

// c with every coefficient (core, sections, reference) rounded to float, re-assembled.
DiscreteController rounded_to_float(const DiscreteController& c);

}  // namespace rgeso::implementation
