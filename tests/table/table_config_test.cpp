// The table section on the config text: pointer resolution, axis expansion (values,
// linspace, logspace, follow keys), the point configs and their validation up front,
// the config hash, and the shipped configs/vcm_table.json.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/command_setup.h"
#include "test_util.h"

namespace rgeso::io {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The paper's VCM with its published design (configs/vcm_paper.json) and a table section.
json vcm_with(const json& table) {
  const std::string text = slurp(std::string(RGESO_SOURCE_DIR) + "/configs/vcm_paper.json");
  EXPECT_FALSE(text.empty()) << "configs/vcm_paper.json is missing";
  json c = json::parse(text);
  c["table"] = table;
  return c;
}

// The pointer and message of the ConfigError that plan_table (and check_points) throw.
std::pair<std::string, std::string> error_of(const json& config) {
  try {
    const TablePlan plan = plan_table(config);
    (void)check_points(plan);
  } catch (const ConfigError& e) {
    return {e.pointer(), e.what()};
  }
  return {"", "no error"};
}

TEST(TablePointers, ResolveAndSetAxisAndFollowKeys) {
  const json c = vcm_with({{"axes", {{{"pointer", "/disturbances/1/frequency"}, {"values", {380, 420}}, {"follow", {{{"pointer", "/disturbances/1/min"}, {"factor", 0.95}}, {{"pointer", "/disturbances/1/max"}, {"factor", 1.05}}}}}, {{"pointer", "/controller/gains/1"}, {"linspace", {4000, 5000, 3}}}}},
                           {"mode", "margins"}});
  const TablePlan plan = plan_table(c);
  ASSERT_EQ(plan.grid.size(), 6u);
  EXPECT_EQ(plan.pointers, (std::vector<std::string>{"/disturbances/1/frequency", "/controller/gains/1"}));
  EXPECT_EQ(plan.disturbances, 3u);
  const json p = point_config_json(plan, plan.grid.point(5));  // last point: 420, 5000
  EXPECT_FALSE(p.contains("table"));
  EXPECT_EQ(p["disturbances"][1]["frequency"].get<double>(), 420.0);
  EXPECT_TRUE(test::Close(p["disturbances"][1]["min"].get<double>(), 0.95 * 420, 1e-15));
  EXPECT_TRUE(test::Close(p["disturbances"][1]["max"].get<double>(), 1.05 * 420, 1e-15));
  EXPECT_EQ(p["controller"]["gains"][1].get<double>(), 5000.0);
  // Everything else is the config as written.
  json rest = p, base = c;
  base.erase("table");
  for (const char* ptr : {"/disturbances/1/frequency", "/disturbances/1/min", "/disturbances/1/max", "/controller/gains/1"})
    rest[json::json_pointer(ptr)] = base[json::json_pointer(ptr)];
  EXPECT_EQ(rest, base);
  const auto configs = check_points(plan);
  ASSERT_EQ(configs.size(), 6u);
  EXPECT_EQ(configs[5].config.loop.k[1], 5000.0);
  EXPECT_EQ(configs[4].config.disturbances[1].frequency, 420.0);
  EXPECT_EQ(configs[2].config.disturbances[1].frequency, 380.0);  // index 2 = (0, 2): last axis fastest
}

TEST(TablePointers, BadPointersNameTheKey) {
  auto axis = [](const std::string& ptr) { return json{{"axes", {{{"pointer", ptr}, {"values", {1, 2}}}}}}; };
  for (const char* ptr : {"/disturbances/5/frequency", "/no_such_key", "/plant", "/observer/type", "b0", "/table/mode"}) {
    const auto [where, what] = error_of(vcm_with(axis(ptr)));
    EXPECT_EQ(where, "/table/axes/0/pointer") << ptr << ": " << what;
  }
  // A key set twice (by an axis and a follow entry).
  json t = {{"axes", {{{"pointer", "/b0"}, {"values", {1, 2}}}, {{"pointer", "/plant/den/1"}, {"values", {1, 2}}, {"follow", {{{"pointer", "/b0"}}}}}}}};
  EXPECT_EQ(error_of(vcm_with(t)).first, "/table/axes/1/follow/0/pointer");
  EXPECT_EQ(error_of(vcm_with({{"axes", json::array()}})).first, "/table/axes");
  EXPECT_EQ(error_of(json::parse(slurp(std::string(RGESO_SOURCE_DIR) + "/configs/vcm_paper.json"))).first, "/table");
}

TEST(TableAxes, Expansion) {
  table::Axis a;
  a.linspace = std::vector<double>{180, 220, 5};
  EXPECT_EQ(axis_values(a, "/x"), (std::vector<double>{180, 190, 200, 210, 220}));
  a.linspace = std::vector<double>{3, 3, 1};
  EXPECT_EQ(axis_values(a, "/x"), (std::vector<double>{3}));
  table::Axis l;
  l.logspace = std::vector<double>{1, 1000, 4};
  const auto v = axis_values(l, "/x");
  ASSERT_EQ(v.size(), 4u);
  for (std::size_t j = 0; j < 4; ++j) EXPECT_TRUE(test::Close(v[j], std::pow(10.0, static_cast<double>(j)), 1e-14));
  EXPECT_EQ(v.back(), 1000.0);  // the end exactly as written
}

TEST(TableAxes, BadAxesNameTheKey) {
  auto with_axis = [](const json& ax) {
    json a = ax;
    a["pointer"] = "/b0";
    return vcm_with({{"axes", {a}}, {"mode", "margins"}});
  };
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"values", json::array()}}, "/table/axes/0/values"},
      {{{"linspace", {1, 2, 0}}}, "/table/axes/0/linspace/2"},
      {{{"linspace", {1, 2, 2.5}}}, "/table/axes/0/linspace/2"},
      {{{"logspace", {1, 2, -3}}}, "/table/axes/0/logspace/2"},
      {{{"linspace", {1, 2}}}, "/table/axes/0/linspace"},
      {{{"linspace", {2, 1, 3}}}, "/table/axes/0/linspace"},
      {{{"logspace", {0, 10, 3}}}, "/table/axes/0/logspace"},
      {{{"values", {3, 2}}}, "/table/axes/0/values/1"},
      {json::object(), "/table/axes/0"},
      {{{"values", {1, 2}}, {"linspace", {1, 2, 2}}}, "/table/axes/0"},
      {{{"values", {1, 2}}, {"step", 1}}, "/table/axes/0/step"},
  };
  for (const auto& [ax, where] : cases) {
    const auto [got, what] = error_of(with_axis(ax));
    EXPECT_EQ(got, where) << ax.dump() << ": " << what;
  }
}

TEST(TablePoints, InvalidPointNamedWithItsIndexBeforeAnyWork) {
  // The frequency axis without follow keys: 250 breaks max = 220 at point 1.
  const auto [where, what] = error_of(vcm_with({{"axes", {{{"pointer", "/disturbances/0/frequency"}, {"values", {190, 250}}}}},
                                                {"mode", "margins"}}));
  EXPECT_EQ(where, "/disturbances/0/max");
  EXPECT_NE(what.find("table point 1 (/disturbances/0/frequency = 250)"), std::string::npos) << what;
  // b0 = 0 is invalid: a point of the b0 axis.
  const auto [w2, m2] = error_of(vcm_with({{"axes", {{{"pointer", "/b0"}, {"values", {-1, 0, 1}}}}}, {"mode", "margins"}}));
  EXPECT_EQ(w2, "/b0");
  EXPECT_NE(m2.find("table point 1"), std::string::npos) << m2;
  // margins mode needs a design, tune mode a spec.
  json nodesign = vcm_with({{"axes", {{{"pointer", "/b0"}, {"values", {1, 2}}}}}, {"mode", "margins"}});
  nodesign.erase("design");
  EXPECT_EQ(error_of(nodesign).first, "/design");
}

TEST(TableHash, IgnoresFormattingNotValues) {
  const json c = vcm_with({{"axes", {{{"pointer", "/b0"}, {"values", {1, 2}}}}}});
  const json reformatted = json::parse(c.dump(7));
  EXPECT_EQ(config_hash(c), config_hash(reformatted));
  json changed = c;
  changed["table"]["axes"][0]["values"][1] = 2.0000001;
  EXPECT_NE(config_hash(c), config_hash(changed));
  EXPECT_EQ(config_hash(c).size(), 16u);
}

TEST(VcmTable, FifteenPointsFrequencyThenB0) {
  const std::string text = slurp(std::string(RGESO_SOURCE_DIR) + "/configs/vcm_table.json");
  ASSERT_FALSE(text.empty()) << "configs/vcm_table.json is missing";
  const TablePlan plan = plan_table(text);
  ASSERT_EQ(plan.grid.size(), 15u);
  EXPECT_EQ(plan.settings.mode, table::Mode::tune);
  EXPECT_EQ(plan.grid.axes()[0], (std::vector<double>{180, 190, 200, 210, 220}));
  ASSERT_EQ(plan.grid.axes()[1].size(), 3u);
  EXPECT_TRUE(test::Close(plan.grid.axes()[1][0], 0.9 * 22390, 1e-12));
  EXPECT_TRUE(test::Close(plan.grid.axes()[1][2], 1.1 * 22390, 1e-12));
  const auto configs = check_points(plan);
  // Point 3 = (1, 0): 190 rad/s, b0 = 20151 with the plant's gain following.
  EXPECT_EQ(configs[3].config.disturbances[0].frequency, 190.0);
  EXPECT_TRUE(test::Close(configs[3].config.disturbances[0].min, 171.0, 1e-14));
  EXPECT_TRUE(test::Close(configs[3].config.disturbances[0].max, 209.0, 1e-14));
  EXPECT_EQ(configs[3].config.loop.b0, 20151.0);
  EXPECT_EQ(configs[3].config.loop.plant_num.coefficients().back(), 20151.0);
}

}  // namespace
}  // namespace rgeso::io
