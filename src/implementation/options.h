// What `rgeso-tune export` discretises with (docs/implementation.md): sampling
// frequency, method, computation delay and the precision of the generated code.
#pragma once

#include <optional>
#include <string>

#include "algebra/enum_names.h"
#include "algebra/fields.h"

namespace rgeso::implementation {

// tustin: s = c (1 - z^-1) / (1 + z^-1), c = 2 / T for the observer core, each resonant
// factor prewarped at its own w_i; zoh: every block step-invariant (exact pole map).
enum class DiscretisationMethod { tustin,
                                  zoh };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<DiscretisationMethod> kDiscretisationMethodNames[] = {{DiscretisationMethod::tustin, "tustin"}, {DiscretisationMethod::zoh, "zoh"}};
constexpr const auto& enum_names(DiscretisationMethod) { return kDiscretisationMethodNames; }
inline std::string to_string(DiscretisationMethod v) { return enum_name(kDiscretisationMethodNames, v); }

// The floating-point type of the generated C code (the tool itself always runs double).
enum class Precision { double_precision,
                       single_precision };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Precision> kPrecisionNames[] = {{Precision::double_precision, "double"}, {Precision::single_precision, "float"}};
constexpr const auto& enum_names(Precision) { return kPrecisionNames; }
inline std::string to_string(Precision v) { return enum_name(kPrecisionNames, v); }

// The form of the resonant sections in the generated C (docs/implementation.md, "Which
// form when w_i T is small"): direct (transposed direct form II, b/a coefficients),
// delta (the delta-operator realisation), automatic ("auto": delta when some section has
// w_i T below the threshold of the precision, kDeltaThreshold*).
enum class SectionForm { direct,
                         delta,
                         automatic };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<SectionForm> kSectionFormNames[] = {{SectionForm::direct, "direct"}, {SectionForm::delta, "delta"}, {SectionForm::automatic, "auto"}};
constexpr const auto& enum_names(SectionForm) { return kSectionFormNames; }
inline std::string to_string(SectionForm v) { return enum_name(kSectionFormNames, v); }

// The observer's answer to the computation delay (docs/implementation.md, "The
// delay-compensated controller"): none (the control law and the observer both use the
// applied, delayed u; the estimate cancels the disturbance the delay late) or predictor
// (the control law uses its own u, the observer the applied one, and the resonant part
// of the estimate is carried forward over the delay by the FIR P(z) with
// P(e^{j w_i T}) = 1 / D(e^{j w_i T}) at every resonance, D the delay line's transfer).
enum class Compensation { none,
                          predictor };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Compensation> kCompensationNames[] = {{Compensation::none, "none"}, {Compensation::predictor, "predictor"}};
constexpr const auto& enum_names(Compensation) { return kCompensationNames; }
inline std::string to_string(Compensation v) { return enum_name(kCompensationNames, v); }

// w_i T below which `auto` takes the delta form: the direct form keeps the pole in
// 1 + a1 + a2 ~ (w_i T)^2, losing 2 log10(1 / (w_i T)) digits: 4 of float's 7 at 1e-2,
// 8 of double's 16 at 1e-4.
constexpr double kDeltaThresholdFloat = 1e-2;
constexpr double kDeltaThresholdDouble = 1e-4;

struct ImplementationOptions {
  std::optional<double> sampling_frequency_hz;  // absent: the lowest that meets the goals (search)
  DiscretisationMethod method = DiscretisationMethod::tustin;
  int delay_samples = 1;  // computation delay K: u computed from samples k reaches the plant at k + K
  // The whole computation delay in seconds (K T plus a fraction of T); when given it
  // replaces delay_samples (whole_delay()).
  std::optional<double> delay_s;
  // Absent: predictor when the delay is > 0, none without delay (resolved_compensation()).
  std::optional<Compensation> compensation;
  Precision precision = Precision::double_precision;
  SectionForm section_form = SectionForm::automatic;

  template <class Archive>
  void visit(Archive& a) {
    a("sampling_frequency_hz", sampling_frequency_hz,
      "f_s of the controller; absent (or --fs auto): the lowest f_s meeting the spec and margins (search)", "Hz",
      above(0));
    a("method", method, "discretisation: Tustin with each resonance prewarped at w_i, or zero-order hold");
    a("delay_samples", delay_samples, "computation delay K in samples (u reaches the plant K samples later)", "",
      in(0, 100).note("an integer from 0 to 100"));
    a("delay_s", delay_s,
      "the whole computation delay (K T plus a fraction of T, exact in the ZOH plant); replaces delay_samples when "
      "given",
      "s", at_least(0));
    a("compensation", compensation,
      "the observer's delay compensation: none (the estimate acts the delay late) or predictor (the resonant estimate "
      "carried forward over the delay); absent: predictor when the delay is > 0, else none");
    a("precision", precision, "floating-point type of the generated C code");
    a("section_form", section_form,
      "resonant sections in the C code: direct form, delta operator, or auto (delta when some w_i T < 1e-2 in float, "
      "< 1e-4 in double)");
  }

  // The declared rules; throws InvalidArgument("implementation.<key>", rule).
  void validate() const { check_fields(*this, "implementation"); }

  // The delay at the sample time T: its whole samples K and the fraction of T beyond them
  // (delay_s when given, else delay_samples and 0). Throws InvalidArgument at
  // implementation.delay_s for more than 100 samples.
  struct Delay {
    int samples = 0;
    double fraction = 0.0;
    bool positive() const { return samples > 0 || fraction > 0; }
  };
  Delay delay_at(double sample_time) const;
  Compensation resolved_compensation(double sample_time) const {
    return compensation.value_or(delay_at(sample_time).positive() ? Compensation::predictor : Compensation::none);
  }
};

}  // namespace rgeso::implementation
