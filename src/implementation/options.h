// What `rgeso-tune export` discretises with (docs/implementation.md): sampling
// frequency, method, computation delay and the precision of the generated code.
#pragma once

#include <optional>
#include <string>

#include "algebra/fields.h"

namespace rgeso::implementation {

// tustin: s = c (1 - z^-1) / (1 + z^-1), c = 2 / T for the observer core, each resonant
// factor prewarped at its own w_i; zoh: every block step-invariant (exact pole map).
enum class DiscretisationMethod { tustin,
                                  zoh };
std::string to_string(DiscretisationMethod m);

// The floating-point type of the generated C code (the tool itself always runs double).
enum class Precision { double_precision,
                       single_precision };
std::string to_string(Precision p);  // "double", "float"

struct ImplementationOptions {
  std::optional<double> sampling_frequency_hz;  // absent: the lowest that meets the goals (search)
  DiscretisationMethod method = DiscretisationMethod::tustin;
  int delay_samples = 1;  // computation delay K: u computed from samples k reaches the plant at k + K
  Precision precision = Precision::double_precision;

  template <class Archive>
  void visit(Archive& a) {
    a("sampling_frequency_hz", sampling_frequency_hz,
      "f_s of the controller; absent (or --fs auto): the lowest f_s meeting the spec and margins (search)", "Hz",
      above(0));
    a("method", method, "discretisation: Tustin with each resonance prewarped at w_i, or zero-order hold");
    a("delay_samples", delay_samples, "computation delay K in samples (u reaches the plant K samples later)", "",
      in(0, 100).note("an integer from 0 to 100"));
    a("precision", precision, "floating-point type of the generated C code");
  }

  // The declared rules; throws InvalidArgument("implementation.<key>", rule).
  void validate() const { check_fields(*this, "implementation"); }
};

}  // namespace rgeso::implementation
