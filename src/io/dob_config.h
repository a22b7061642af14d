// The config of `rgeso-tune dob` (docs/dob.md): `name` (optional), `description`,
// `plant.state_space` {A, B, C, F} and the section `dob` (dob::DobOptions), read through
// their visit() lists. A config with a top-level "dob" key is a dob config (it has no
// transfer-function plant, b0 or observer of the RGESO configs).
#pragma once

#include <string>

#include "dob/options.h"
#include "dob/plant.h"
#include "io/json_reader.h"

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

// Whether the parsed document is a dob config (an object with the key "dob").
bool is_dob_config(const json& doc);

// Parses and validates; ConfigError at the JSON pointer (/plant/state_space/A/2,
// /dob/tau) for unknown keys, wrong types, non-finite numbers, broken rules and plant
// matrices of wrong or inconsistent sizes.
DobConfig parse_dob_config(const std::string& text);
DobConfig parse_dob_config(const json& doc);

// The config as read back (every key, defaults filled in).
json dob_config_json(const DobConfig& c);

// The JSON Schema (draft 2020-12) of a dob config, from the same declarations.
json dob_config_schema();

}  // namespace rgeso::io
