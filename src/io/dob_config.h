// The config of `rgeso-tune dob` (docs/dob.md): `name` (optional), `description`,
// `plant.state_space` {A, B, C, F} and the section `dob` (dob::DobOptions), read through
// their visit() lists. A config with a top-level "dob" key and no "b0" is a dob config
// (it has no transfer-function plant, b0 or observer of the RGESO configs); a `dob`
// section in an RGESO config (with b0) is the DOB of `compare --methods dob`, on the
// state-space form of the config's transfer-function plant (compare_dob_setup).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/polynomial.h"
#include "dob/options.h"
#include "dob/plant.h"
#include "io/json_reader.h"
#include "observer/spec.h"

namespace rgeso::io {

struct StateSpacePlantForm {
  dob::StateSpaceForm state_space;
  template <class Archive>
  void visit(Archive& a) {
    a.section("state_space", state_space, "x' = A x + B u + F d, y = C x", any_value().required());
  }
};

struct DobConfigForm {
  std::string name, description;
  StateSpacePlantForm plant;
  dob::DobOptions dob;
  template <class Archive>
  void visit(Archive& a) {
    a("name", name, "title of the reports (default: the config path)");
    a("description", description, "free text");
    a.section("plant", plant, "the nominal plant in state space", any_value().required());
    a.section("dob", dob, "the low-order DOB and its optional controller and simulation", any_value().required());
  }
};

struct DobConfig {
  DobConfigForm form;  // as written, defaults filled in
  std::string name;
  dob::Plant plant;  // checked (dimensions, finite, F != 0, C full row rank)
  dob::DobOptions options;
};

// Whether the parsed document is a dob config (an object with the key "dob" and without
// "b0").
bool is_dob_config(const json& doc);

// The one command a config's form allows when the command line names none: "dob" for a
// dob config (is_dob_config), "tune" for anything else, text that is not JSON included
// (tune then reports what is wrong with it).
std::string command_of_form(const std::string& text);

// Parses and validates; ConfigError at the JSON pointer (/plant/state_space/A/2,
// /dob/tau) for unknown keys, wrong types, non-finite numbers, broken rules and plant
// matrices of wrong or inconsistent sizes.
DobConfig parse_dob_config(const std::string& text);
DobConfig parse_dob_config(const json& doc);

// The config as read back (every key, defaults filled in).
json dob_config_json(const DobConfig& c);

// The JSON Schema (draft 2020-12) of a dob config, from the same declarations.
json dob_config_schema();

// The DOB of `compare --methods dob` in an RGESO config (docs/compare.md): the options of
// the `dob` section (dob.omega absent: the disturbances' frequencies, one harmonic per
// disturbance; dob.controller required; dob.simulation not allowed, it is the dob
// command's) and the plant dob::controllable_form(plant.num, plant.den, q) with
// q = measured_derivatives (y, ..., y^(q-1) measured, the disturbance at the input).
// ConfigError at /dob without a dob section, at /dob/... or /measured_derivatives.
struct CompareDobSetup {
  dob::Plant plant;
  dob::DobOptions options;
  int measured_derivatives = 0;                // q
  std::optional<std::size_t> written_R_rows;  // dob.R given as a matrix: its rows
};
CompareDobSetup compare_dob_setup(const json& section, const Polynomial& plant_num, const Polynomial& plant_den,
                                  int measured_derivatives, const std::vector<Disturbance>& disturbances);

// Builds the design of `s` and its nominal control (what the dob row needs), so that a
// plant without a low-order DOB of this form is bad input named at /dob before any row
// is computed; ConfigError with the design's rule and the plant's dimensions.
void check_compare_dob(const CompareDobSetup& s);

}  // namespace rgeso::io
