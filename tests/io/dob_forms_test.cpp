// The matrix forms of a dob config that the paper and MATLAB users write: F as an n x 1
// matrix (a list of rows of one number, as B is written) and dob.R as the w x w matrix
// R I_w. Oracle: the same config with the flat forms (F a list, R a number) parses to
// the same plant and options; a matrix that is not of that form is bad input at the
// pointer of the entry that breaks it. Also the command a config's form allows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dob/design.h"
#include "io/dob_config.h"
#include "schema_checker.h"

namespace rgeso::io {
namespace {

json dc_motor() {
  std::ifstream f(std::string(RGESO_SOURCE_DIR) + "/configs/dc_motor_dob.json");
  std::ostringstream s;
  s << f.rdbuf();
  EXPECT_FALSE(s.str().empty()) << "configs/dc_motor_dob.json is missing";
  return json::parse(s.str());
}

json as_rows(const json& flat) {
  json rows = json::array();
  for (const json& x : flat) rows.push_back(json::array({x}));
  return rows;
}

std::string pointer_of(const json& doc) {
  try {
    (void)parse_dob_config(doc);
  } catch (const ConfigError& e) {
    return e.pointer();
  }
  return "(accepted)";
}

TEST(DobForms, FAsRowsOfOneNumberIsTheFlatColumn) {
  const json flat = dc_motor();
  json rows = flat;
  rows["plant"]["state_space"]["F"] = as_rows(flat["plant"]["state_space"]["F"]);
  const DobConfig a = parse_dob_config(flat), b = parse_dob_config(rows);
  EXPECT_EQ(a.plant.F, b.plant.F);
  EXPECT_EQ(a.form.plant.state_space.F, b.form.plant.state_space.F);
  // The simulation's true plant reads F the same way.
  if (flat["dob"].contains("simulation")) {
    json sim = flat;
    sim["dob"]["simulation"]["plant"]["F"] = as_rows(flat["dob"]["simulation"]["plant"]["F"]);
    EXPECT_EQ(parse_dob_config(sim).options.simulation->plant.F, a.options.simulation->plant.F);
  }
  // Both forms pass the schema `rgeso-tune schema` prints.
  EXPECT_TRUE(test::schema_errors(dob_config_schema(), rows).empty());
}

TEST(DobForms, FRowsOfOtherLengthsAreRejectedAtTheRow) {
  json d = dc_motor();
  d["plant"]["state_space"]["F"] = json::array({json::array({0}), json::array({0, 1}), json::array({1})});
  EXPECT_EQ(pointer_of(d), "/plant/state_space/F/1");
  d["plant"]["state_space"]["F"] = json::array({json::array({0}), 0, json::array({1})});  // mixed forms
  EXPECT_EQ(pointer_of(d), "/plant/state_space/F/1");
  d["plant"]["state_space"]["F"] = json::array({json::array({0}), json::array({"x"}), json::array({1})});
  EXPECT_EQ(pointer_of(d), "/plant/state_space/F/1/0");
  // n rows of one number but n wrong: the plant's own size rule, at F.
  d["plant"]["state_space"]["F"] = json::array({json::array({0}), json::array({1})});
  EXPECT_EQ(pointer_of(d).rfind("/plant/state_space/F", 0), 0u) << pointer_of(d);
}

TEST(DobForms, RAsTheMatrixRTimesIdentityIsTheNumber) {
  const json flat = dc_motor();
  const DobConfig a = parse_dob_config(flat);
  const int w = dob::design_dob(a.plant, a.options).w;
  ASSERT_GE(w, 1) << "the DC motor's (13) has rank w = 1 (docs/dob.md)";
  const double R = flat["dob"]["R"].get<double>();
  json m = flat;
  m["dob"]["R"] = json::array();
  for (int i = 0; i < w; ++i) {
    json row = json::array();
    for (int k = 0; k < w; ++k) row.push_back(i == k ? R : 0.0);
    m["dob"]["R"].push_back(row);
  }
  const DobConfig b = parse_dob_config(m);
  ASSERT_TRUE(b.options.R.has_value());
  EXPECT_EQ(*b.options.R, R);
  EXPECT_TRUE(test::schema_errors(dob_config_schema(), m).empty());
}

TEST(DobForms, RNotAMultipleOfTheIdentityIsRejectedAtTheEntry) {
  json d = dc_motor();
  d["dob"]["R"] = json::array({json::array({-1000, 1}), json::array({0, -1000})});
  EXPECT_EQ(pointer_of(d), "/dob/R/0/1");
  d["dob"]["R"] = json::array({json::array({-1000, 0}), json::array({0, -999})});
  EXPECT_EQ(pointer_of(d), "/dob/R/1/1");
  d["dob"]["R"] = json::array({json::array({-1000, 0}), json::array({0})});  // not square
  EXPECT_EQ(pointer_of(d), "/dob/R/1");
  d["dob"]["R"] = json::array({json::array({1000})});  // the rule R < 0 holds for the matrix's R
  EXPECT_EQ(pointer_of(d), "/dob/R/0/0");
  d["dob"]["R"] = json::array();
  EXPECT_EQ(pointer_of(d), "/dob/R");
}

TEST(DobForms, RMatrixOfAnotherSizeThanWIsRejected) {
  json d = dc_motor();
  const DobConfig a = parse_dob_config(d);
  const int w = dob::design_dob(a.plant, a.options).w;
  json m = json::array();
  for (int i = 0; i <= w; ++i) {  // (w + 1) x (w + 1)
    json row = json::array();
    for (int k = 0; k <= w; ++k) row.push_back(i == k ? -1000.0 : 0.0);
    m.push_back(row);
  }
  d["dob"]["R"] = m;
  try {
    (void)parse_dob_config(d);
    ADD_FAILURE() << "a " << w + 1 << " x " << w + 1 << " R passed for w = " << w;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/dob/R");
    EXPECT_NE(e.rule().find("w = " + std::to_string(w)), std::string::npos) << e.rule();
  }
}

TEST(ConfigForm, TheOneCommandOfADobConfigIsDob) {
  EXPECT_EQ(command_of_form(dc_motor().dump()), "dob");
  EXPECT_EQ(command_of_form(R"({"b0": 1, "dob": {}})"), "tune");  // an RGESO config with compare's dob section
  EXPECT_EQ(command_of_form(R"({"b0": 1})"), "tune");
  EXPECT_EQ(command_of_form("not json"), "tune");  // tune reports what is wrong
}

}  // namespace
}  // namespace rgeso::io
