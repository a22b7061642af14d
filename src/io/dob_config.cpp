#include "io/dob_config.h"

#include "algebra/errors.h"
#include "dob/controllers.h"
#include "dob/design.h"
#include "io/fields_json.h"

namespace rgeso::io {

namespace {

// dob.R written as a matrix (k rows) must be w x w, w the rank of (13), known from the design.
void check_R_size(std::optional<std::size_t> written_rows, const dob::DobDesign& d) {
  if (!written_rows) return;
  const std::size_t k = *written_rows;
  if (k != static_cast<std::size_t>(d.w))
    throw ConfigError("/dob/R", "is a " + std::to_string(k) + " x " + std::to_string(k) + " matrix, but R I_w has w = " +
                                    std::to_string(d.w) + " for this plant (the rank of (13), docs/dob.md); give " +
                                    (d.w == 0 ? "a number" : std::to_string(d.w) + " x " + std::to_string(d.w) + " or a number"));
}

std::optional<std::size_t> written_R_rows(const json& dob_section) {
  if (!dob_section.is_object() || !dob_section.contains("R") || !dob_section.at("R").is_array()) return std::nullopt;
  return dob_section.at("R").size();
}

}  // namespace

bool is_dob_config(const json& doc) { return doc.is_object() && doc.contains("dob") && !doc.contains("b0"); }

std::string command_of_form(const std::string& text) {
  try {
    return is_dob_config(parse_json_strict(text)) ? "dob" : "tune";
  } catch (const ConfigError&) {
    return "tune";
  }
}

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
  if (doc.at("dob").is_object() && doc.at("dob").contains("R") && doc.at("dob").at("R").is_array()) {
    try {
      check_R_size(written_R_rows(doc.at("dob")), dob::design_dob(c.plant, c.options));
    } catch (const InvalidArgument& e) {
      throw_config_error(e);
    }
  }
  return c;
}

json dob_config_json(const DobConfig& c) { return write_fields(c.form); }

json dob_config_schema() {
  json s = schema_of<DobConfigForm>();
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "rgeso-tune dob config";
  return s;
}

CompareDobSetup compare_dob_setup(const json& section, const Polynomial& plant_num, const Polynomial& plant_den,
                                  int measured_derivatives, const std::vector<Disturbance>& disturbances) {
  CompareDobSetup s;
  if (section.is_object() && section.contains("simulation"))
    throw ConfigError("/dob/simulation",
                      "not used in an RGESO config: the simulation is the dob command's, in a config with "
                      "plant.state_space (docs/dob.md)");
  read_fields(section, "/dob", s.options);
  if (!s.options.controller)
    throw ConfigError("/dob/controller",
                      "required in an RGESO config: compare --methods dob closes the DOB's loop with the nominal "
                      "control (37) (docs/compare.md)");
  if (!section.contains("omega"))
    for (const Disturbance& d : disturbances) s.options.omega.push_back(d.frequency);
  s.measured_derivatives = measured_derivatives;
  s.written_R_rows = written_R_rows(section);
  try {
    s.options.validate();
    s.plant = dob::controllable_form(plant_num, plant_den, measured_derivatives, "measured_derivatives");
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  return s;
}

void check_compare_dob(const CompareDobSetup& s) {
  try {
    const dob::DobDesign d = dob::design_dob(s.plant, s.options);
    check_R_size(s.written_R_rows, d);
    (void)dob::prop_observer(d);
    (void)dob::nominal_gains(d.plant, *s.options.controller, d.rank_tolerance);
  } catch (const InvalidArgument& e) {
    if (e.field() != "dob") throw_config_error(e);
    throw ConfigError("/dob", e.rule() + " (the DOB's plant: the controllable form of plant.num / plant.den, n = " +
                                  std::to_string(s.plant.n()) + ", with y, ..., y^(q-1) measured, q = " +
                                  "measured_derivatives = " + std::to_string(s.measured_derivatives) + "; docs/compare.md)");
  }
}

}  // namespace rgeso::io
