// Options declared once (visit() lists): a config written from its parsed form parses
// back to the same form; the JSON Schema generated from the declarations accepts every
// shipped config and rejects what the reader rejects; the docs' key tables are the
// declarations'.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/anf_config.h"
#include "io/config.h"
#include "io/dob_config.h"
#include "io/analysis_result.h"
#include "io/fields_json.h"
#include "io/result_fields.h"
#include "io/result_tables.h"
#include "io/robust_report.h"
#include "io/robust_config.h"
#include "io/tuning_config.h"
#include "simulation/options.h"
#include "schema_checker.h"

namespace rgeso::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<fs::path> shipped_configs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(RGESO_SOURCE_DIR) / "configs"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every leaf of `given` is in `written` with the same value; a number given for a list
// (a per-disturbance scalar) is every element of the written list.
void expect_contains(const json& given, const json& written, const std::string& ptr) {
  if (given.is_object()) {
    ASSERT_TRUE(written.is_object()) << ptr;
    for (auto it = given.begin(); it != given.end(); ++it) {
      ASSERT_TRUE(written.contains(it.key())) << ptr << "/" << it.key() << " was not written";
      expect_contains(it.value(), written[it.key()], ptr + "/" + it.key());
    }
  } else if (given.is_array()) {
    ASSERT_TRUE(written.is_array()) << ptr;
    ASSERT_EQ(given.size(), written.size()) << ptr;
    for (std::size_t i = 0; i < given.size(); ++i) expect_contains(given[i], written[i], ptr + "/" + std::to_string(i));
  } else if (written.is_array()) {  // one value given for a list
    for (const json& x : written) EXPECT_EQ(x, given) << ptr;
  } else if (given.is_number()) {
    EXPECT_EQ(written.get<double>(), given.get<double>()) << ptr;
  } else {
    EXPECT_EQ(written, given) << ptr;
  }
}

// parse -> write -> parse -> write: the same form both times, and the library structs
// of both parses agree field by field.
void expect_round_trip(const std::string& text, const std::string& what) {
  SCOPED_TRACE(what);
  const Config a = parse_config(text);
  const json ja = config_json(a);
  const Config b = parse_config(ja.dump());
  EXPECT_EQ(config_json(b), ja);
  expect_contains(json::parse(text), ja, "");
  EXPECT_EQ(a.loop.plant_num.coefficients(), b.loop.plant_num.coefficients());
  EXPECT_EQ(a.loop.plant_den.coefficients(), b.loop.plant_den.coefficients());
  EXPECT_EQ(a.loop.k, b.loop.k);
  EXPECT_EQ(a.loop.n_o, b.loop.n_o);
  EXPECT_EQ(a.loop.observer, b.loop.observer);
  ASSERT_EQ(a.disturbances.size(), b.disturbances.size());
  for (std::size_t i = 0; i < a.disturbances.size(); ++i) {
    EXPECT_EQ(a.disturbances[i].min, b.disturbances[i].min);
    EXPECT_EQ(a.disturbances[i].max, b.disturbances[i].max);
  }
  ASSERT_EQ(a.spec.has_value(), b.spec.has_value());
  if (a.spec) {
    EXPECT_EQ(a.spec->attenuation_db, b.spec->attenuation_db);
    EXPECT_EQ(a.spec->band_fraction, b.spec->band_fraction);
    EXPECT_EQ(a.spec->hinf_db, b.spec->hinf_db);
  }
  ASSERT_EQ(a.design.has_value(), b.design.has_value());
  if (a.design) {
    EXPECT_EQ(a.design->omega_o, b.design->omega_o);
    EXPECT_EQ(a.design->zeta_n, b.design->zeta_n);
    EXPECT_EQ(a.design->zeta_d, b.design->zeta_d);
  }
}

TEST(RoundTrip, EveryShippedConfig) {
  const auto configs = shipped_configs();
  ASSERT_GE(configs.size(), 10u) << "the shipped configs are missing";
  for (const fs::path& p : configs) {
    if (is_dob_config(json::parse(slurp(p)))) {  // a `dob` config: its own reader and writer
      SCOPED_TRACE(p.filename().string());
      const json ja = dob_config_json(parse_dob_config(slurp(p)));
      EXPECT_EQ(dob_config_json(parse_dob_config(ja.dump())), ja);
      expect_contains(json::parse(slurp(p)), ja, "");
      continue;
    }
    expect_round_trip(slurp(p), p.filename().string());
  }
}

json vcm() { return json::parse(slurp(fs::path(RGESO_SOURCE_DIR) / "configs" / "vcm_paper.json")); }

TEST(RoundTrip, GeneratedVariants) {
  std::vector<std::pair<std::string, json>> variants;
  json j = vcm();
  j["spec"]["attenuation_db"] = -90;  // one number for every disturbance
  j["spec"]["band_fraction"] = 0.05;
  j["controller"] = {{"bandwidth", 300.0}, {"damping", 0.8}, {"reference", "position"}, {"state_feedback", "observer"}};
  j["observer"]["plant_states"] = 2;
  variants.emplace_back("scalars and bandwidth", j);
  j = vcm();
  j["observer"]["type"] = "geso";
  j["design"] = {{"omega_o", 9521}};
  j.erase("disturbances");
  j.erase("spec");
  variants.emplace_back("geso without disturbances", j);
  j = vcm();
  j["disturbances"] = json::array({{{"frequency", 50}}, {{"frequency", 70}, {"max", 80}}});
  j["spec"] = {{"omega_min", 10}, {"hinf_db", -20}, {"design_frequencies", "max"}, {"stability_margin", 2.5}};
  j["design"] = {{"omega_o", 100}, {"zeta_n", {1, 2}}, {"zeta_d", {3, 4}}};
  j["tuning"] = {{"starts", 7}, {"global_algorithm", "isres"}, {"exact_hessian", false}, {"tolerance", 1e-7},
                 {"acceptable_tolerance", 1e-5}, {"omega_o_max", 1e4}, {"seed", 4294967295LL}};
  j["robust"] = {{"variation", 0.2}, {"sweep", {{"from", 0.1}, {"to", 0.3}, {"step", 0.1}}}, {"delay", false},
                 {"delay_pade_order", 6}, {"certified_variation", false}, {"points_per_decade", 10000},
                 {"plant_perturbation", {{"fraction", 0.25}, {"samples", 10}, {"corners", false}}}};
  j["anf"] = {{"methods", {"sgn"}}, {"supervision", true}, {"delta_max", 10}, {"prefilter", {{"enabled", true}}},
              {"amplitudes", {1, 0.5}}, {"tracking", {{"enabled", false}}}, {"trace", {{"points", 10}}}};
  variants.emplace_back("two disturbances, every section", j);
  for (const auto& [name, v] : variants) expect_round_trip(v.dump(), name);

  // The values that differ from the defaults survive the trip.
  const Config c = parse_config(config_json(parse_config(j.dump())).dump());
  const tuning::TuningOptions& t = c.tuning;
  EXPECT_EQ(t.starts, 7);
  EXPECT_EQ(t.global_algorithm, tuning::GlobalAlgorithm::isres);
  EXPECT_FALSE(t.exact_hessian);
  EXPECT_EQ(t.seed, 4294967295u);
  const workflow::RobustRunOptions& r = c.robust;
  EXPECT_EQ(r.variation, 0.2);
  ASSERT_EQ(r.sweep.size(), 3u);
  EXPECT_DOUBLE_EQ(r.sweep[2], 0.3);
  EXPECT_FALSE(r.delay);
  EXPECT_EQ(r.delay_options.pade_order, 6);
  ASSERT_TRUE(r.perturbation);
  EXPECT_EQ(r.perturbation->samples, 10);
  ASSERT_TRUE(c.anf);
  const estimation::CampaignOptions& a = *c.anf;
  EXPECT_EQ(a.methods, std::vector<estimation::Method>{estimation::Method::sgn});
  EXPECT_EQ(a.supervision, std::vector<bool>{true});
  EXPECT_EQ(a.anf.delta_max, 10);
  EXPECT_TRUE(a.anf.prefilter.enabled);
  EXPECT_DOUBLE_EQ(a.anf.prefilter.low, 25.0);   // half the lowest range bound (50)
  EXPECT_DOUBLE_EQ(a.anf.prefilter.high, 160.0);  // twice the highest (80), below 0.9 pi/dT
  EXPECT_FALSE(a.tracking);
  EXPECT_EQ(a.trace_points, 10u);
  // delta_max: +infinity is written as null and read back as +infinity.
  EXPECT_TRUE(write_fields(estimation::CampaignOptions{})["delta_max"].is_null());
}

TEST(Schema, IsDraft202012WithTheTopLevelKeys) {
  const json s = json::parse(config_schema().dump());  // valid JSON text
  EXPECT_EQ(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(s["type"], "object");
  EXPECT_EQ(s["additionalProperties"], false);
  for (const char* k : {"name", "description", "plant", "b0", "relative_order", "measured_derivatives", "controller",
                        "observer", "disturbances", "spec", "design", "robust", "tuning", "anf"})
    EXPECT_TRUE(s["properties"].contains(k)) << k;
  for (const char* k : {"plant", "b0", "relative_order", "measured_derivatives", "controller", "observer"})
    EXPECT_NE(std::find(s["required"].begin(), s["required"].end(), k), s["required"].end()) << k;
  EXPECT_EQ(s["properties"]["tuning"]["properties"]["starts"]["minimum"], 1);
  EXPECT_EQ(s["properties"]["robust"]["properties"]["points_per_decade"]["maximum"], 10000);
}

TEST(Schema, AcceptsEveryShippedConfigAndGeneratedVariant) {
  const json s = config_schema();
  for (const fs::path& p : shipped_configs()) {
    if (is_dob_config(json::parse(slurp(p)))) {
      const json ds = dob_config_schema();
      const auto errors = test::schema_errors(ds, json::parse(slurp(p)));
      EXPECT_TRUE(errors.empty()) << p.filename() << ": " << (errors.empty() ? "" : errors.front());
      const auto written = test::schema_errors(ds, dob_config_json(parse_dob_config(slurp(p))));
      EXPECT_TRUE(written.empty()) << p.filename() << " as written: " << (written.empty() ? "" : written.front());
      continue;
    }
    const auto errors = test::schema_errors(s, json::parse(slurp(p)));
    EXPECT_TRUE(errors.empty()) << p.filename() << ": " << (errors.empty() ? "" : errors.front());
    // What the reader writes back is valid too.
    const auto written = test::schema_errors(s, config_json(parse_config(slurp(p))));
    EXPECT_TRUE(written.empty()) << p.filename() << " as written: " << (written.empty() ? "" : written.front());
  }
}

// Key names and types: a mutation the reader rejects at a pointer, the schema rejects too.
TEST(Schema, RejectsWhatTheReaderRejects) {
  const json s = config_schema();
  const std::pair<const char*, json> cases[] = {
      {"/colour", "red"},
      {"/spec/hinf", -40},
      {"/tuning/startz", 3},
      {"/tuning/starts", 0},
      {"/tuning/starts", 2.5},
      {"/tuning/global_algorithm", "simplex"},
      {"/robust/variation", 1.5},
      {"/robust/plant_perturbation/fraction", "half"},
      {"/robust/sweep", json{{"from", 0.1}}},
      {"/anf/methods", json::array({"rlm", "rlm"})},
      {"/anf/supervision", "yes"},
      {"/anf/trace/colour", "red"},
      {"/anf/lambda_inf", 1.5},
      {"/observer/type", "eso"},
      {"/relative_order", 9},
      {"/disturbances/0/frequency", -1},
      {"/design/zeta_n/1", 0},
  };
  for (const auto& [ptr, value] : cases) {
    json j = vcm();
    j[json::json_pointer(ptr)] = value;
    EXPECT_FALSE(test::schema_errors(s, j).empty()) << ptr << " = " << value.dump() << " passes the schema";
    bool rejected = false;
    try {
      (void)parse_config(j.dump());  // every section is parsed there
    } catch (const ConfigError& e) {
      rejected = true;
    }
    EXPECT_TRUE(rejected) << ptr << " = " << value.dump() << " passes the reader";
  }
}

// The block between `<!-- OPEN -->` and `<!-- CLOSE -->` in `doc` holds `expected`; with
// RGESO_UPDATE_DOCS=1 it is rewritten instead.
void check_generated_block(const std::string& doc, const std::string& open_name, const std::string& close_name,
                           const std::string& expected) {
  const fs::path path = fs::path(RGESO_SOURCE_DIR) / doc;
  std::string text = slurp(path);
  const std::string open = "<!-- " + open_name + " -->\n", close = "<!-- " + close_name + " -->";
  const std::size_t a = text.find(open);
  ASSERT_NE(a, std::string::npos) << doc << " has no " << open;
  const std::size_t b = text.find(close, a);
  ASSERT_NE(b, std::string::npos) << doc;
  const std::string actual = text.substr(a + open.size(), b - a - open.size());
  if (std::getenv("RGESO_UPDATE_DOCS") != nullptr) {
    if (actual != expected) std::ofstream(path) << text.replace(a + open.size(), b - a - open.size(), expected);
    return;
  }
  EXPECT_EQ(actual, expected) << doc << ": regenerate with RGESO_UPDATE_DOCS=1 ./build/tests/io_tests";
}

// The key tables in docs/ are generated from the declarations. With RGESO_UPDATE_DOCS=1
// the test rewrites them (between `<!-- keys: NAME -->` and `<!-- /keys -->`).
TEST(DocsTables, MatchTheDeclarations) {
  struct Table {
    const char* doc;
    const char* name;
    std::vector<KeyRow> rows;
  };
  std::vector<Table> tables = {{"docs/config.md", "config", {}}, {"docs/tuning.md", "tuning", {}},
                               {"docs/robust.md", "robust", {}}, {"docs/anf.md", "anf", {}},
                               {"docs/dob.md", "dob", {}}, {"docs/bsf.md", "bsf", {}},
                               {"docs/batch.md", "table", {}}, {"docs/implementation.md", "implementation", {}},
                               {"docs/config.md", "simulation", {}}};
  schema_of<ConfigForm>(&tables[0].rows);
  schema_of<tuning::TuningOptions>(&tables[1].rows);
  schema_of<workflow::RobustRunOptions>(&tables[2].rows);
  schema_of<estimation::CampaignOptions>(&tables[3].rows);
  schema_of<DobConfigForm>(&tables[4].rows);
  schema_of<bsf::BsfOptions>(&tables[5].rows);
  schema_of<table::TableOptions>(&tables[6].rows);
  schema_of<implementation::ImplementationOptions>(&tables[7].rows);
  schema_of<simulation::SimulationOptions>(&tables[8].rows);
  for (const Table& t : tables) check_generated_block(t.doc, "keys: " + std::string(t.name), "/keys", markdown_key_table(t.rows));
}

// The report-key tables in docs/ come from the result declarations the same way
// (between `<!-- results: NAME -->` and `<!-- /results -->`; io/result_tables.h).
TEST(DocsTables, ReportKeysMatchTheResultDeclarations) {
  for (const ResultTable& t : result_tables())
    check_generated_block(t.doc, "results: " + t.name, "/results", markdown_result_table(t.rows));
}

// A result written through its declaration reads back the same (the table's path), with
// null for the non-finite numbers and absent keys left out.
TEST(ResultFields, WriteAndReadBackAnAnalysis) {
  AnalysisResult r;
  r.design.omega_o = 1234.5;
  r.design.zeta_n = {1e6, 2e6};
  r.design.observer = ObserverType::geso;
  r.closed_loop.poles = {{-1.0, 2.0}, {-3.0, 0.0}};
  r.closed_loop.stable = true;
  r.margins.margins.gain_margin_db = 6.5;
  r.margins.margins.gain_crossings = {{100.0, 45.0, false}, {300.0, -10.0, true}};
  r.margins.modulus_margin = 0.5;
  r.margins.sensitivity_peak_frequency = INFINITY;
  r.margins.disk_margin.alpha = 0.7;
  r.warnings = {"w"};
  ConstraintResult c;
  c.name = ConstraintKind::phase_margin;
  c.value = 31.0;
  c.limit = 30.0;
  r.constraints = {c};
  const json j = write_result(r);
  EXPECT_TRUE(j["margins"]["phase_margin_deg"].is_null());              // an empty optional
  EXPECT_TRUE(j["margins"]["sensitivity_peak_frequency"].is_null());    // +inf
  EXPECT_FALSE(j["constraints"][0].contains("index"));                  // `when`: left out
  EXPECT_EQ(j["closed_loop"]["poles"][0], json::array({-1.0, 2.0}));
  EXPECT_EQ(j["constraints"][0]["name"], "phase_margin");
  AnalysisResult back;
  read_result(j, "", back);
  EXPECT_EQ(back.design.omega_o, 1234.5);
  EXPECT_EQ(back.design.zeta_n, r.design.zeta_n);
  EXPECT_EQ(back.design.observer, ObserverType::geso);
  EXPECT_EQ(back.closed_loop.poles, r.closed_loop.poles);
  EXPECT_EQ(back.margins.margins.gain_margin_db, 6.5);
  EXPECT_FALSE(back.margins.margins.phase_margin_deg);
  ASSERT_EQ(back.margins.margins.gain_crossings.size(), 2u);
  EXPECT_TRUE(back.margins.margins.gain_crossings[1].tangential);
  EXPECT_TRUE(std::isnan(back.margins.sensitivity_peak_frequency));  // null reads back as NaN
  EXPECT_EQ(back.margins.disk_margin.alpha, 0.7);
  ASSERT_EQ(back.constraints.size(), 1u);
  EXPECT_EQ(back.constraints[0].name, ConstraintKind::phase_margin);
  EXPECT_FALSE(back.constraints[0].index);
  EXPECT_EQ(back.constraints[0].value, 31.0);
  EXPECT_EQ(write_result(back), j);  // the second trip is exact
  // A wrong type is named at its pointer.
  json bad = j;
  bad["margins"]["disk_margin"]["alpha"] = "x";
  try {
    read_result(bad, "", back);
    ADD_FAILURE() << "read a string as a number";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/margins/disk_margin/alpha");
  }
}

TEST(FieldLocation, OneMappingForPointersAndFlags) {
  EXPECT_EQ(field_location("tuning.starts"), "/tuning/starts");
  EXPECT_EQ(field_location("robust.plant_perturbation.fraction"), "/robust/plant_perturbation/fraction");
  EXPECT_EQ(field_location("spec.band_fraction.2"), "/spec/band_fraction/2");
  const Origins flags{{"robust.plant_perturbation.fraction", "--perturb"}, {"robust.variation", "--variation"}};
  EXPECT_EQ(field_location("robust.plant_perturbation.fraction", flags), "--perturb");
  EXPECT_EQ(field_location("robust.plant_perturbation.samples", flags), "/robust/plant_perturbation/samples");
  EXPECT_EQ(field_location("robust.variation_max", flags), "/robust/variation_max");  // a prefix is a whole name
  EXPECT_EQ(field_location("tuning.starts", {{"tuning", "/x/tuning"}}), "/x/tuning/starts");
  EXPECT_EQ(field_location("anf.bounds", {{"anf.bounds", "/disturbances"}}), "/disturbances");
}

TEST(FieldRules, TheLibraryAndTheReaderShareOneRule) {
  // points_per_decade: [1, 10000] for the library's validate() and for the config.
  robust::RobustOptions o;
  o.points_per_decade = 10001;
  try {
    o.validate();
    ADD_FAILURE() << "accepted 10001";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "robust.points_per_decade");
    EXPECT_EQ(e.rule(), "must be in [1, 10000], got 10001");
  }
  try {
    parse_robust_options(json{{"points_per_decade", 10001}});
    ADD_FAILURE() << "accepted 10001";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/robust/points_per_decade");
    EXPECT_EQ(std::string(e.what()), "/robust/points_per_decade: must be in [1, 10000], got 10001");
  }
  // A section found elsewhere is named where it is.
  try {
    parse_tuning_options(json{{"acceptable_tolerance", 1e-9}}, "/compare/tuning");
    ADD_FAILURE() << "accepted acceptable_tolerance < tolerance";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/compare/tuning/acceptable_tolerance");
  }
}

}  // namespace
}  // namespace rgeso::io
