#include "io/dob_config.h"

#include "algebra/errors.h"
#include "io/fields_json.h"

namespace rgeso::io {

bool is_dob_config(const json& doc) { return doc.is_object() && doc.contains("dob"); }

DobConfig parse_dob_config(const std::string& text) { return parse_dob_config(parse_json_strict(text)); }

DobConfig parse_dob_config(const json& doc) {
  if (!doc.is_object()) throw ConfigError("", "the config must be a JSON object");
  DobConfig c;
  read_fields(doc, "", c.form);
  try {
    c.form.dob.validate();
    c.plant = dob::make_plant(c.form.plant.state_space, "plant.state_space", c.form.dob.rank_tolerance);
    if (c.form.dob.simulation && !c.form.dob.controller)
      throw InvalidArgument("dob.simulation", "needs dob.controller (the nominal control (37) of the simulated loops)");
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  c.name = c.form.name;
  c.options = c.form.dob;
  return c;
}

json dob_config_json(const DobConfig& c) { return write_fields(c.form); }

json dob_config_schema() {
  json s = schema_of<DobConfigForm>();
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "rgeso-tune dob config";
  return s;
}

}  // namespace rgeso::io
