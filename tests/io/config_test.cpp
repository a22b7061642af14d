// Bad input: each kind is rejected with a ConfigError naming the JSON pointer of the
// offending key and the rule (exit code 2 in the CLI).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "algebra/linalg.h"
#include "io/config.h"
#include "observer/analysis.h"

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

// ---- hostile or careless input (issue 16): the limits of the config text (size,
// nesting, entries per container), the supported ranges of the numerics, and messages
// that stay on one line with the pointer escaped.

// The error parse_config throws for `text` (a failure when it accepts it).
ConfigError error_of(const std::string& text) {
  try {
    parse_config(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return ConfigError("", "accepted");
}

std::string with_robust(const std::string& value) {
  json j = json::parse(vcm_text());
  j.erase("robust");
  std::string t = j.dump();
  t.insert(t.size() - 1, ",\"robust\":" + value);
  return t;
}

TEST(ConfigLimits, DeepNestingIsRejectedAtTheLimit) {
  // 200 000 nested arrays overflowed the stack of the recursive DOM build before.
  const ConfigError e = error_of(with_robust(std::string(200000, '[') + std::string(200000, ']')));
  EXPECT_EQ(e.pointer(), "/robust");
  EXPECT_NE(e.rule().find("nested deeper than 64"), std::string::npos) << e.what();
  // The limit is exact: 64 levels in all (the root object is the first) parse.
  EXPECT_NO_THROW(parse_json_strict(with_robust(std::string(63, '[') + std::string(63, ']'))));
  const ConfigError over = error_of(with_robust(std::string(64, '[') + std::string(64, ']')));
  EXPECT_NE(over.rule().find("nested deeper than 64"), std::string::npos) << over.what();
}

TEST(ConfigLimits, FiveMillionUnclosedBracketsFailAtTheLimit) {
  // The pass stops at the 65th bracket: the error names the top-level array, and the
  // rest of the text is never read (the time is that of the copy of the text).
  const ConfigError e = error_of(std::string(5000000, '['));
  EXPECT_EQ(e.pointer(), "/0");
  EXPECT_NE(e.rule().find("nested deeper than 64"), std::string::npos) << e.what();
}

TEST(ConfigLimits, LongArraysAndObjectsAreRejected) {
  std::string a = "[";
  for (int i = 0; i < 1000000; ++i) a += i ? ",1" : "1";
  a += "]";
  ConfigError e = error_of(with_robust(a));
  EXPECT_EQ(e.pointer(), "/robust/100000");  // the first entry past the limit
  EXPECT_NE(e.rule().find("more than 100000 entries"), std::string::npos) << e.what();
  std::string o = "{";
  for (int i = 0; i < 100001; ++i) o += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":1";
  o += "}";
  e = error_of(with_robust(o));
  EXPECT_EQ(e.pointer(), "/robust/k100000");
  EXPECT_NE(e.rule().find("more than 100000 keys"), std::string::npos) << e.what();
}

// Issue 27, defect 2: vcm_paper.json plus a key holding 99 999 empty objects took 10 s
// (nlohmann's callback parser searched the parent array after each closed object), 20
// such keys over 2 minutes. One key parses (and is an unknown key); 20 keys, 2 million
// values, break the total cap, named at the first value past it (the time is checked
// by docs/performance.md's measurement, not here).
std::string with_keys_of_empty_objects(int keys) {
  std::string objects = "[";
  for (int i = 0; i < 99999; ++i) objects += i ? ",{}" : "{}";
  objects += "]";
  std::string t = vcm_text();
  const std::size_t close = t.rfind('}');
  std::string extra;
  for (int k = 0; k < keys; ++k) extra += ",\"x" + std::to_string(k) + "\":" + objects;
  t.insert(close, extra);
  return t;
}

TEST(ConfigLimits, ManyEmptyObjectsParseOrBreakTheTotalCap) {
  const json one = parse_json_strict(with_keys_of_empty_objects(1));
  ASSERT_EQ(one.at("x0").size(), 99999u);
  EXPECT_TRUE(one.at("x0").at(99998).is_object());
  expect_error(with_keys_of_empty_objects(1), "/x0", "unknown key");
  // Values before the keys: the document's own ones; the root object is the first value.
  const std::size_t before = [] {
    std::size_t n = 0;
    const std::function<void(const json&)> count = [&](const json& j) {
      ++n;
      if (j.is_structured())
        for (const json& c : j) count(c);
    };
    count(json::parse(vcm_text()));
    return n;
  }();
  // Each key holds 100 000 values (the array and its objects); the 1 000 001st value is
  // in key x = (1000000 - before) / 100000 at index ((1000000 - before) % 100000) - 1.
  const std::size_t left = kMaxConfigValues - before;
  const ConfigError e = error_of(with_keys_of_empty_objects(20));
  EXPECT_EQ(e.pointer(), "/x" + std::to_string(left / 100000) + "/" + std::to_string(left % 100000 - 1));
  EXPECT_NE(e.rule().find("more than 1000000 values in all"), std::string::npos) << e.what();
}

TEST(ConfigLimits, HugeTextIsRejectedBeforeParsing) {
  std::string t = vcm_text();
  t.insert(t.size() - 2, std::string(50u << 20, ' '));  // 50 MB of blanks: valid JSON
  const ConfigError e = error_of(t);
  EXPECT_EQ(e.pointer(), "");
  EXPECT_NE(e.rule().find("more than the limit of 8388608"), std::string::npos) << e.what();
}

TEST(ConfigMessages, ControlCharactersAndPointerEscapes) {
  // An unknown key "\u00f1\r\nx": the pointer keeps the key's bytes (RFC 6901 escapes
  // only ~ and /); display_pointer shows it on one line.
  std::string t = vcm_text();
  t.insert(t.find('{') + 1, "\"\\u00f1\\r\\nx\": 1, \"a/b~c\": 2,");
  ConfigError e = error_of(t);
  const std::string key = "\xc3\xb1\r\nx";
  const std::string& p = e.pointer();
  EXPECT_TRUE(p == "/" + key || p == "/a~1b~0c") << e.what();
  EXPECT_EQ(display_pointer("/" + key), "/\xc3\xb1\\r\\nx");
  EXPECT_EQ(display_pointer("/a~1b~0c"), "/a~1b~0c");
  EXPECT_EQ(display_pointer("/a\\b\x01"), "/a\\\\b\\u0001");  // a backslash doubled: unambiguous
  EXPECT_EQ(display_pointer(""), "/");
  EXPECT_EQ(escape_control("a\tb\x7f"), "a\\tb\\u007f");
  const std::string shown = display_pointer(p) + ": " + escape_control(e.rule());
  EXPECT_EQ(shown.find_first_of("\r\n"), std::string::npos) << shown;
}

TEST(ConfigMessages, BytesOutsideUtf8AreEscapedAsHex) {
  // A path may hold any bytes, JSON only UTF-8 (issue 27, defect 4). The oracle of what is
  // well-formed: RFC 3629's table (no overlong form, no surrogate, nothing above
  // U+10FFFF), and nlohmann's own check when the result is dumped.
  EXPECT_EQ(escape_control("p\xff\xfe.json"), "p\\xff\\xfe.json");
  EXPECT_EQ(escape_control("caf\xe9.json"), "caf\\xe9.json");  // Latin-1 e-acute
  const std::string valid = "\xc3\xa9 \xe2\x82\xac \xed\x9f\xbf \xf0\x9f\x98\x80 \xf4\x8f\xbf\xbf";  // U+00E9 U+20AC U+D7FF U+1F600 U+10FFFF
  EXPECT_EQ(escape_control(valid), valid);
  EXPECT_EQ(escape_control("\xc0\xaf"), "\\xc0\\xaf");                  // overlong "/"
  EXPECT_EQ(escape_control("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");          // overlong "/"
  EXPECT_EQ(escape_control("\xed\xa0\x80"), "\\xed\\xa0\\x80");          // surrogate U+D800
  EXPECT_EQ(escape_control("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // U+110000
  EXPECT_EQ(escape_control("a\xe2\x82"), "a\\xe2\\x82");                 // cut short by the end
  EXPECT_EQ(escape_control("\xe2\x82" "a"), "\\xe2\\x82a");             // cut short by a byte
  for (const std::string s : {"p\xff\xfe.json", "\xc0\xaf\n\xe2\x82", "\xf4\x90\x80\x80\xc3\xa9"}) {
    const std::string e = escape_control(s);
    EXPECT_EQ(escape_control(e), e);  // a fixed point
    EXPECT_NO_THROW((void)json(e).dump()) << e;
    EXPECT_THROW((void)json(s).dump(), json::type_error) << e;  // the input itself is not JSON text
  }
}

// The config with `pointer` set to `value` (through the DOM: the rest as shipped).
std::string with(const std::string& pointer, const json& value) {
  json j = json::parse(vcm_text());
  j[json::json_pointer(pointer)] = value;
  return j.dump();
}

TEST(ConfigRanges, AbsurdMagnitudesNameTheKeyAndTheRange) {
  struct Case {
    const char* pointer;
    json value;
    const char* ptr;
    const char* rule;
  } cases[] = {
      {"/b0", 1e300, "/b0", "must have a magnitude of at most 1e+40 (the supported range of b0"},
      {"/b0", 1e-300, "/b0", "must have a magnitude of at least 1e-40"},
      {"/design/omega_o", 1e100, "/design/omega_o", "must be in [0.001, 10000000] rad/s (the supported range of frequencies"},
      {"/design/omega_o", 1e-4, "/design/omega_o", "got 0.0001"},
      {"/design/zeta_n/1", 1e9, "/design/zeta_n/1", "the supported range of zeta"},
      {"/disturbances/2/max", 2e7, "/disturbances/2/max", "the supported range of frequencies"},
      {"/controller/gains/0", -1e61, "/controller/gains/0", "at most 1e+60"},
      {"/plant/num/0", 1e41, "/plant/num/0", "the supported range of plant coefficients"},
      // Found by tests/io/mutation_test.cpp as uncertified closed-loop poles (exit 3): a
      // b0 10^8 times below the VCM's num[0] / den[0] = 22390, and k_1 = -9.2e18 (poles
      // +-3.0e9 of s^2 + 4478 s + k_1).
      {"/b0", 22390e-8, "/b0", "the supported ratio has a magnitude in [1e-06, 1000000]"},
      {"/b0", -22390e6 * 1.5, "/b0", "(ratio -6.6666666666"},
      {"/controller/gains/0", -9.2e18, "/controller/gains",
       "rad/s: the supported magnitudes of the controller's poles are at most 10000000 rad/s"},
  };
  for (const Case& c : cases) {
    const ConfigError e = error_of(with(c.pointer, c.value));
    EXPECT_EQ(e.pointer(), c.ptr) << c.pointer;
    EXPECT_NE(e.rule().find(c.rule), std::string::npos) << c.pointer << ": " << e.what();
  }
  // The ends of the ranges are accepted (the shipped design, moved to them).
  EXPECT_NO_THROW(parse_config(with("/design/omega_o", 1e7)));
  EXPECT_NO_THROW(parse_config(with("/design/zeta_n/0", 1e-6)));
  EXPECT_NO_THROW(parse_config(with("/b0", 22390 / 9.9e5)));  // ratio 9.9e5
  EXPECT_NO_THROW(parse_config(with("/b0", -22390 * 0.99e6)));  // ratio -1.01e-6
  EXPECT_NO_THROW(parse_config(with("/controller/gains", json::array({9e12, 1e7}))));  // poles -1e6, -9e6
}

TEST(ConfigRanges, PlantOrderAndNumberOfDisturbances) {
  json den = json::array({1});
  for (int i = 0; i < 999; ++i) den.push_back(1);
  ConfigError e = error_of(with("/plant/den", den));  // 1 000 coefficients: order 999
  EXPECT_EQ(e.pointer(), "/plant/den");
  EXPECT_NE(e.rule().find("plant order 999 exceeds the supported maximum of 8"), std::string::npos) << e.what();
  for (int i = 0; i < 199000; ++i) den.push_back(1);  // 200 000: the text's limit comes first
  e = error_of(with("/plant/den", den));
  EXPECT_EQ(e.pointer(), "/plant/den/100000");
  json d = json::parse(vcm_text());
  json many = json::array();
  for (int k = 1; k <= 12; ++k) many.push_back({{"frequency", 200.0 * k}});
  d["disturbances"] = many;
  e = error_of(d.dump());
  EXPECT_EQ(e.pointer(), "/disturbances");
  EXPECT_NE(e.rule().find("more than the supported maximum of 11"), std::string::npos) << e.what();
}

TEST(ConfigRanges, PolesOnTheImaginaryAxisAreRefusedWithTheReason) {
  // (s^2 + 200^2)(s + 1): an undamped mode exactly at the first disturbance frequency.
  ConfigError e = error_of(with("/plant/den", json::array({1, 1, 40000, 40000})));
  EXPECT_EQ(e.pointer(), "/plant/den");
  EXPECT_NE(e.rule().find("roots on the imaginary axis at s = +-j200 rad/s"), std::string::npos) << e.what();
  // Poles far outside the supported frequencies: -1.3e10 and -6.5e-9 rad/s.
  e = error_of(with("/plant/den", json::array({1, 1.315e10, 84.9})));
  EXPECT_EQ(e.pointer(), "/plant/den");
  EXPECT_NE(e.rule().find("the supported magnitudes of the plant's poles and zeros are 0 and [1e-06, 100000000]"),
            std::string::npos) << e.what();
  e = error_of(with("/plant/num", json::array({1, 1e9})));  // a zero at -1e9
  EXPECT_EQ(e.pointer(), "/plant/num");
  // A light damping (zeta = 1e-4) is a plant like any other; an integrator is supported.
  EXPECT_NO_THROW(parse_config(with("/plant/den", json::array({1, 0.04, 40000}))));
  EXPECT_NO_THROW(parse_config(with("/plant/den", json::array({1, 131.5, 0}))));
}

// largest_root_lower_bound against polynomials of known roots: exact for (s + a)^N (every
// term of the bound is a), never above the largest root magnitude rho, and at least
// rho / (2 N) (Fujiwara's bound rho <= 2 max_k |c_{N-k} / c_N|^(1/k)).
TEST(ConfigRanges, LargestRootLowerBound) {
  EXPECT_NEAR(largest_root_lower_bound(Polynomial::from_roots(std::vector<cplx>(14, cplx(-712.19, 0.0)))), 712.19,
              1e-10 * 712.19);
  const std::vector<std::vector<cplx>> cases = {
      {{-1e18, 0}, {-100, 0}, {-3, 4}, {-3, -4}},
      {{0, 5e3}, {0, -5e3}, {-1, 0}},
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}},  // the 4th roots of unity: only c_0 is non-zero
      {{-2e20, 0}, {236, 717}, {236, -717}, {-0.115, 400}, {-0.115, -400}}};
  for (const auto& roots : cases) {
    double rho = 0.0;
    for (const cplx& r : roots) rho = std::max(rho, std::abs(r));
    const double b = largest_root_lower_bound(Polynomial::from_roots(roots, 22390.0));
    const double N = static_cast<double>(roots.size());
    EXPECT_LE(b, rho * (1 + 1e-12)) << rho;
    EXPECT_GE(b, rho / (2 * N)) << rho;
  }
}

// Issue 27: 22390 / (s + 51.876) with relative_order 6, y measured (q = 1), n_o = 6, m = 8
// and the shipped design ended in exit 3 ("pole not certified") in margins, robust-check
// and compare. Its closed loop has a pole near -1e18 rad/s beside poles of 1e2 rad/s (the
// model's sixth-order gains acting on a first-order plant): outside the supported range
// of closed-loop poles, exit 2 at /relative_order. The fastest pole from the eigenvalues of
// the closed-loop state space (well conditioned there: it is 16 decades from the rest)
// bounds the reported figure from above, and 2 N times it from below.
TEST(ConfigRanges, ClosedLoopPolesFarBeyondTheSupportedFrequencies) {
  json j = vcm();
  j["plant"] = {{"num", {22390}}, {"den", {1, 51.876}}};
  j["relative_order"] = 6;
  j["measured_derivatives"] = 1;
  j["observer"] = {{"type", "rgeso"}, {"plant_states", 6}, {"disturbance_states", 8}};
  j["controller"] = {{"bandwidth", 1000}};
  const ConfigError e = error_of(j.dump());
  EXPECT_EQ(e.pointer(), "/relative_order");
  EXPECT_NE(e.rule().find("above the plant's relative degree 1"), std::string::npos) << e.what();
  EXPECT_NE(e.rule().find("beyond the supported 1000000000 rad/s"), std::string::npos) << e.what();
  // The same loop built without the check (the shipped config's design, the structure
  // set by hand): its fastest eigenvalue against the bound.
  Config c = parse_config(vcm().dump());
  c.loop.plant_num = Polynomial({22390});
  c.loop.plant_den = Polynomial({51.876, 1});
  c.loop.n = 6;
  c.loop.q = 1;
  c.loop.n_o = 6;
  c.loop.m = 8;
  c.loop.k = controller_gains_from_bandwidth(6, 1000, 0.0);
  const ClosedLoop loop = c.closed_loop_of_design();
  const ScaledStateSpace cl = closed_loop_state_space(loop);
  double rho = 0.0;
  for (const cplx& p : eigenvalues_balanced(cl.ss.A)) rho = std::max(rho, std::abs(p) * cl.alpha);
  const Polynomial gc = loop.characteristic_polynomial();
  const double b = largest_root_lower_bound(gc);
  EXPECT_LE(b, rho * (1 + 1e-9));
  EXPECT_GE(b, rho / (2 * gc.degree()));
  const std::string shown = format_value(b);
  EXPECT_NE(e.rule().find("at least " + shown + " rad/s"), std::string::npos) << shown << " / " << e.what();
}

}  // namespace
}  // namespace rgeso::io
