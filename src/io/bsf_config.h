// The config of `rgeso-tune bsf` (docs/bsf.md): the "bsf" section (bsf::BsfOptions, read
// through its visit() list) with the plant and the disturbances. Two forms:
//  - a full rgeso config (it has "b0") with a "bsf" section: parse_config validates it
//    all and holds the section's setup (Config::bsf: its continuous plant by ZOH at
//    bsf.sampling_frequency_hz);
//  - a bsf-only config: name, description, plant ({num, den} or {discrete: {a, b, d,
//    sampling_frequency_hz}}, z^-1 polynomials in ascending powers), disturbances, bsf.
// Errors are ConfigError naming the JSON pointer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/polynomial.h"
#include "bsf/design.h"
#include "io/json_reader.h"
#include "observer/spec.h"

namespace rgeso::io {

// plant.discrete: z^-d B(z^-1) / A(z^-1).
struct DiscretePlantForm {
  std::vector<double> a, b;
  int d = 0;
  double sampling_frequency_hz = 0.0;
  template <class Archive>
  void visit(Archive& x) {
    x("a", a, "A(z^-1), ascending powers of z^-1, a[0] = 1 (monic)", "", any_value().required().non_empty());
    x("b", b, "B(z^-1), ascending powers of z^-1, b[0] = 0 (B = b_1 z^-1 + ...)", "", any_value().required().non_empty());
    x("d", d, "integer delay in samples", "samples", in(0, 1000).note("an integer"));
    x("sampling_frequency_hz", sampling_frequency_hz, "f_s of the model", "Hz", above(0).required());
  }
};

struct BsfPlantForm {
  std::vector<double> num, den;  // descending powers of s
  std::optional<DiscretePlantForm> discrete;
  template <class Archive>
  void visit(Archive& x) {
    x("num", num, "numerator of the continuous plant, descending powers of s (or discrete)", "", any_value().non_empty());
    x("den", den, "denominator, descending powers of s; strictly proper", "", any_value().non_empty());
    x.section("discrete", discrete, "a discrete plant instead of num/den (bsf-only configs)");
  }
};

// A bsf-only config.
struct BsfConfigForm {
  std::string name, description;
  BsfPlantForm plant;
  std::vector<Disturbance> disturbances;
  bsf::BsfOptions bsf;
  template <class Archive>
  void visit(Archive& x) {
    x("name", name, "title of the reports (default: the config path)");
    x("description", description, "free text");
    x.section("plant", plant, "the plant: num/den (continuous, ZOH) or discrete", any_value().required());
    x.list("disturbances", disturbances, "one BSF per disturbance (its frequency); max bounds the Nyquist check",
           any_value().non_empty());
    x.section("bsf", bsf, "the band-stop-filter design (docs/bsf.md)", any_value().required());
  }
};

struct BsfSetup {
  std::string name;  // "" = none given
  bsf::DiscretePlant plant;
  bsf::BsfOptions options;  // frequencies and highest filled in
  std::vector<Disturbance> disturbances;
  bool discrete_plant = false;  // given as plant.discrete
};

// The section `section` read through bsf::BsfOptions' visit() list; attenuation_db given
// as one number applies to every disturbance; the frequencies and the Nyquist bounds
// come from the disturbances. ConfigError at /bsf/...
bsf::BsfOptions read_bsf_options(const json& section, const std::vector<Disturbance>& disturbances);

// The setup of the options on the continuous plant num/den (ZOH at
// bsf.sampling_frequency_hz, required then) or on a discrete plant (plant.discrete).
// ConfigError at the pointer of the offending key. The whole text of either form is read
// by parse_bsf_config (io/command_setup.h).
BsfSetup bsf_setup(const std::string& name, const Polynomial& num, const Polynomial& den,
                   const std::vector<Disturbance>& disturbances, const bsf::BsfOptions& options);
BsfSetup bsf_setup(const std::string& name, const DiscretePlantForm& plant, const std::vector<Disturbance>& disturbances,
                   const bsf::BsfOptions& options);

// The design of a setup: bsf::design with its InvalidArgument mapped to the config's
// pointers (plant.a -> /plant/den or /plant/discrete/a, bsf.frequencies -> /disturbances).
bsf::Design design_of(const BsfSetup& s);

}  // namespace rgeso::io
