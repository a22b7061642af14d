// A deterministic mutation test of the config loader and the analysis (issue 16; the
// libFuzzer target of tests/fuzz/ does the same with coverage guidance when clang is
// there): thousands of mutated shipped configs go through parse_config (which validates
// every section) and, when they parse and give a design, through the margins analysis.
// Every outcome must be an answer (exit 0/1) or bad input (exit 2) with a one-line
// message naming where: never a crash, never an internal or numerical failure (exit 3),
// which would mean a value the supported ranges let through that the numerics cannot
// take. Seeded (RGESO_TEST_SEED), sized by RGESO_TEST_COUNT (mutations per config).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "algebra/errors.h"
#include "io/config.h"
#include "io/fields_json.h"
#include "observer/analysis.h"
#include "test_util.h"

namespace rgeso::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Every number, string, array and object of `j`, by pointer.
void paths(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) paths(it.value(), at / it.key(), out);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) paths(j[i], at / i, out);
}

// One structural mutation of a value (a JSON value, so the text stays JSON).
json mutate_value(const json& v, std::mt19937_64& rng) {
  static const json replacements[] = {
      0, -1, 1, 1e300, -1e300, 1e-300, 1e100, 1e-100, 1e7, 1e-3, 2.5,
      1e8, -1e8, 1000000, 200000, 8, 9, 64, true, nullptr, "x", "rgeso",
      "geso", json::array(), json::object(), json::array({1}), json::array({0, 0}), json::array({1e300, 1}),
      json::array({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}), "\u00f1\r\n", 4294967297LL, -9223372036854775807LL};
  std::uniform_int_distribution<int> kind(0, 5);
  switch (kind(rng)) {
    case 0:
      return replacements[std::uniform_int_distribution<std::size_t>(0, std::size(replacements) - 1)(rng)];
    case 1:
      if (v.is_number()) return v.get<double>() * std::pow(10.0, std::uniform_int_distribution<int>(-12, 12)(rng));
      return 1;
    case 2:
      if (v.is_number()) return -v.get<double>();
      return json::array({v});
    case 3:
      if (v.is_array() && !v.empty()) {  // shorten or lengthen a list
        json a = v;
        if (rng() % 2) a.erase(a.size() - 1);
        else a.push_back(a.back());
        return a;
      }
      return v.is_number() ? json(v.get<double>() + 1) : json(nullptr);
    case 4:
      if (v.is_object()) {
        json o = v;
        o["unknown\u00f1\n"] = 1;
        return o;
      }
      return json::array();
    default:
      return v.is_number() ? json(std::nextafter(v.get<double>(), 0.0)) : json(0);
  }
}

// One mutation of the text: structural (a value replaced or a key removed) or textual
// (truncated, a byte changed, a run of brackets).
std::string mutate(const json& base, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  const int k = kind(rng);
  if (k <= 6) {
    json j = base;
    std::vector<json::json_pointer> ps;
    paths(j, json::json_pointer(), ps);
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      ps.clear();
      paths(j, json::json_pointer(), ps);
      if (ps.size() < 2) break;  // nothing left but the root
      const json::json_pointer p = ps[std::uniform_int_distribution<std::size_t>(1, ps.size() - 1)(rng)];
      if (k == 6 && !p.empty()) {  // remove the key or entry
        json& parent = j[p.parent_pointer()];
        if (parent.is_object()) parent.erase(p.back());
        else if (parent.is_array() && !parent.empty()) parent.erase(parent.size() - 1);
      } else {
        j[p] = mutate_value(j[p], rng);
      }
    }
    return j.dump();
  }
  std::string t = base.dump(1);
  std::uniform_int_distribution<std::size_t> at(0, t.size() - 1);
  if (k == 7) return t.substr(0, at(rng));
  if (k == 8) {
    t[at(rng)] = static_cast<char>(rng() % 256);
    return t;
  }
  t.insert(at(rng), std::string(1 + rng() % 100, rng() % 2 ? '[' : '{'));
  return t;
}

// Exit class of the in-process pipeline: parse + validate + margins.
int run_pipeline(const std::string& text, std::string& message) {
  try {
    const Config cfg = parse_config(text);
    if (!cfg.design) return 0;
    const ClosedLoop loop = cfg.closed_loop_of_design();
    const LoopAnalysis a = analyse(loop);
    std::vector<ConstraintValue> cs;
    if (cfg.spec) cs = evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
    return a.poles.stable && all_satisfied(cs) ? 0 : 1;
  } catch (const ConfigError& e) {
    message = display_pointer(e.pointer()) + ": " + escape_control(e.rule());
    if (!e.pointer().empty() && e.pointer()[0] != '/') message = "BAD POINTER " + message;
    return 2;
  } catch (const InvalidArgument& e) {
    message = display_pointer(field_location(e.field())) + ": " + escape_control(e.rule());
    if (e.field().empty()) message = "BAD POINTER " + message;
    return 2;
  } catch (const NumericalError& e) {
    message = e.what();
    return 3;
  } catch (const std::exception& e) {
    message = std::string("internal: ") + e.what();
    return 4;
  }
}

// Seeds of tests/fuzz/corpus/ that reproduce an open defect ending in exit class 3 (the
// fuzz target takes a NumericalError as an outcome, this test does not): their
// mutations' exit 3 are counted apart instead of failing. Each must still end in exit 3
// itself, so the entry goes once the defect is fixed. None today (issue 27, defect 5:
// 22390/(s + 51.876) with n = 6, q = 1, m = 8 is now refused at /relative_order).
const std::set<std::string> kOpenExit3 = {};

TEST(Mutation, MutatedConfigsAreAnswersOrBadInput) {
  const std::uint64_t seed = rgeso::test::test_seed(16);
  const int per_config = rgeso::test::test_count(300);
  std::mt19937_64 rng(seed);
  std::vector<fs::path> configs;
  for (const auto& e : fs::directory_iterator(fs::path(RGESO_SOURCE_DIR) / "configs")) configs.push_back(e.path());
  for (const auto& e : fs::directory_iterator(fs::path(RGESO_SOURCE_DIR) / "tests" / "fuzz" / "corpus"))
    configs.push_back(e.path());
  std::sort(configs.begin(), configs.end());
  ASSERT_GE(configs.size(), 13u);
  int counts[5] = {0, 0, 0, 0, 0}, failures = 0, open_exit3 = 0;
  for (const fs::path& p : configs) {
    const std::string text = slurp(p);
    json base;
    try {
      base = json::parse(text);
    } catch (const json::exception&) {
      base = json::object();  // a malformed seed of the corpus: its text is mutated below
    }
    const bool open_defect = kOpenExit3.count(p.filename().string()) > 0;
    if (open_defect) {
      std::string message;
      EXPECT_EQ(run_pipeline(text, message), 3)
          << p.filename() << " no longer ends in exit class 3 (" << message << "): remove it from kOpenExit3";
    }
    for (int i = 0; i < per_config; ++i) {
      const std::string m = base.empty() ? text.substr(0, rng() % (text.size() + 1)) : mutate(base, rng);
      std::string message;
      const int code = run_pipeline(m, message);
      ++counts[code];
      if (open_defect && code == 3) {
        ++open_exit3;
        continue;
      }
      // Exit class 0/1/2 only: an exit 3 here is a value the supported ranges let through
      // that the numerics cannot take (the uncertified closed-loop poles this test once
      // found led to the ranges of the controller poles and of b0 against the plant).
      const bool bad = code > 2 || message.find_first_of("\r\n") != std::string::npos ||
                       message.rfind("BAD POINTER", 0) == 0;
      if (bad && ++failures <= 10)
        ADD_FAILURE() << p.filename() << " mutation " << i << ": exit class " << code << ": " << message
                      << "\n  config: " << m.substr(0, 2000);
    }
  }
  std::cout << "[ MUTATION ] exit 0: " << counts[0] << ", 1: " << counts[1] << ", 2: " << counts[2]
            << ", 3: " << counts[3] << " (" << open_exit3 << " of them of the open defects' seeds), internal: " << counts[4]
            << "\n";
  EXPECT_EQ(failures, 0);
  EXPECT_GT(counts[0] + counts[1], 0);  // some mutations still run: the test reaches the analysis
}

}  // namespace
}  // namespace rgeso::io
