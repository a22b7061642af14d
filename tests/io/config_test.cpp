// Bad input: each kind is rejected with a ConfigError naming the JSON pointer of the
// offending key and the rule (exit code 2 in the CLI).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/config.h"

namespace rgeso::io {
namespace {

std::string vcm_text() {
  std::ifstream f(std::string(RGESO_SOURCE_DIR) + "/configs/vcm_paper.json");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

json vcm() { return json::parse(vcm_text()); }

// The shipped text with the first `what` replaced by `with`.
std::string vcm_with(const std::string& what, const std::string& with) {
  std::string t = vcm_text();
  t.replace(t.find(what), what.size(), with);
  return t;
}

// Expects a ConfigError whose pointer is `ptr` and whose message contains `rule`.
void expect_error(const std::string& text, const std::string& ptr, const std::string& rule) {
  try {
    parse_config(text);
    ADD_FAILURE() << "accepted; expected an error at " << ptr;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), ptr) << e.what();
    EXPECT_NE(std::string(e.what()).find(rule), std::string::npos) << e.what();
  }
}

void expect_error_json(const json& j, const std::string& ptr, const std::string& rule) { expect_error(j.dump(), ptr, rule); }

TEST(Config, ShippedVcmParses) {
  const Config c = parse_config(vcm_text());
  EXPECT_EQ(c.loop.n, 2);
  EXPECT_EQ(c.disturbances.size(), 3u);
  ASSERT_TRUE(c.design);
  EXPECT_DOUBLE_EQ(c.design->omega_o, 712.19);
  EXPECT_DOUBLE_EQ(c.loop.k[0], 447800);
  EXPECT_EQ(c.spec->attenuation_db.size(), 3u);
}

TEST(Config, MalformedEmptyAndDuplicate) {
  expect_error("", "", "empty");
  expect_error("   \n", "", "empty");
  expect_error("{\"b0\": 1,", "", "malformed JSON");
  expect_error("[1, 2]", "", "must be an object");
  expect_error(vcm_with("\"b0\"", "\"b0\": 1, \"b0\""), "/b0", "duplicate key");
  expect_error(vcm_with("\"max\": 440", "\"max\": 440, \"max\": 450"), "/disturbances/1/max", "duplicate key");
}

TEST(Config, NonFiniteAndOverflow) {
  expect_error(vcm_with("712.19", "1e400"), "/design/omega_o", "overflow");
  expect_error(vcm_with("712.19", "NaN"), "", "malformed JSON");
}

TEST(Config, WrongTypesMissingAndUnknownKeys) {
  json j = vcm();
  j["b0"] = "22390";
  expect_error_json(j, "/b0", "must be a number");
  j = vcm();
  j["relative_order"] = 2.5;
  expect_error_json(j, "/relative_order", "integer");
  j = vcm();
  j.erase("plant");
  expect_error_json(j, "/plant", "missing");
  j = vcm();
  j["observer"].erase("type");
  expect_error_json(j, "/observer/type", "missing");
  j = vcm();
  j["spec"]["hinf"] = -40;
  expect_error_json(j, "/spec/hinf", "unknown key");
  j = vcm();
  j["colour"] = "red";
  expect_error_json(j, "/colour", "unknown key");
  j = vcm();
  j["observer"]["type"] = "eso";
  expect_error_json(j, "/observer/type", "rgeso");
}

TEST(Config, PlantAndGainRules) {
  json j = vcm();
  j["plant"]["num"] = {1, 0, 0, 0};
  expect_error_json(j, "/plant", "improper");
  j = vcm();
  j["plant"]["den"] = {0, 1, 131.5};
  expect_error_json(j, "/plant/den/0", "leading coefficient");
  j = vcm();
  j["b0"] = 0;
  expect_error_json(j, "/b0", "non-zero");
  j = vcm();
  j["controller"]["gains"] = {1, 2, 3};
  expect_error_json(j, "/controller/gains", "relative_order");
  j = vcm();
  j["plant"]["num"] = {1, 5};  // relative degree 1 < q = 2
  expect_error_json(j, "/measured_derivatives", "relative degree");
}

TEST(Config, FrequencyAndListRules) {
  json j = vcm();
  j["disturbances"][2]["frequency"] = -600;
  expect_error_json(j, "/disturbances/2/frequency", "positive");
  j = vcm();
  j["disturbances"][2]["max"] = 590;
  expect_error_json(j, "/disturbances/2/max", "min <= frequency <= max");
  j = vcm();
  j["disturbances"][0]["min"] = 190.5;
  j["disturbances"][0]["frequency"] = 190;
  expect_error_json(j, "/disturbances/0/min", "min <= frequency <= max");
  j = vcm();
  j["spec"]["attenuation_db"] = {-100, -100};
  expect_error_json(j, "/spec/attenuation_db", "one value per disturbance");
  j = vcm();
  j["design"]["zeta_d"] = {2.21, 0.23};
  expect_error_json(j, "/design/zeta_d", "one value per disturbance");
  j = vcm();
  j["design"]["zeta_n"][1] = 0;
  expect_error_json(j, "/design/zeta_n/1", "positive");
  j = vcm();
  j["spec"]["band_fraction"] = 1.5;
  expect_error_json(j, "/spec/band_fraction", "0 < gamma < 1");
  j = vcm();
  j["spec"]["attenuation_db"] = -100;  // scalar applies to every disturbance
  EXPECT_EQ(parse_config(j.dump()).spec->attenuation_db.size(), 3u);
}

TEST(Config, ObserverOrderRules) {
  json j = vcm();
  j["measured_derivatives"] = 1;
  expect_error_json(j, "/observer/plant_states", "n - q <= n_o <= n");
  j["observer"]["plant_states"] = 3;
  expect_error_json(j, "/observer/plant_states", "n - q <= n_o <= n");
  j["observer"]["plant_states"] = 2;
  j["plant"]["num"] = {22390};
  EXPECT_NO_THROW(parse_config(j.dump()));
  j = vcm();
  j["observer"]["disturbance_states"] = 0;
  expect_error_json(j, "/observer/disturbance_states", "from 1 to 8");
}

TEST(Config, BandwidthGainsAre47) {
  json j = vcm();
  j["controller"] = {{"bandwidth", 100.0}, {"damping", 0.7}};
  const Config c = parse_config(j.dump());
  EXPECT_DOUBLE_EQ(c.loop.k[0], 1e4);   // k1 = w_c^2
  EXPECT_DOUBLE_EQ(c.loop.k[1], 140.0);  // k2 = 2 zeta w_c
  j["controller"]["gains"] = {1, 2};
  expect_error_json(j, "/controller", "either gains or bandwidth");
}

}  // namespace
}  // namespace rgeso::io
