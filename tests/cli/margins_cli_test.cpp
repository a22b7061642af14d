// End to end: `rgeso-tune margins` on the shipped configs (the paper's Tables 5 and 6),
// `validate`, --json, --version, and bad input (exit 2, a message naming the key, no
// report file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/cli_util.h"
#include "nyquist_check.h"
#include "svg_marks.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json margins_report(const std::string& config, int expected_code) {
  const std::string out = temp_dir("m_" + fs::path(config).stem().string());
  const CliResult r = run_cli("margins " + source_path(config) + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, expected_code) << config << ": " << r.err;
  EXPECT_TRUE(fs::exists(out + "/report.json")) << config;
  for (const char* f : {"report.md", "bode_gdy.svg", "bode_gry.svg", "bode_gnu.svg", "bode_loop.svg", "nyquist.svg"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << config << " " << f;
  return read_json(out + "/report.json");
}

// bode_loop.svg marks every crossing of report.json's margins as MATLAB's `margin` does:
// a group per crossing with its frequency and margin, whose dashed lines stand at that
// frequency on the plot's own log axis (read from its decade tick labels), and the
// reported margins in the title. Oracle: report.json and the axis labels of the SVG.
TEST(MarginsCli, BodeLoopMarksTheReportedCrossings) {
  const std::string out = temp_dir("m_bode_loop");
  const CliResult r = run_cli("margins " + source_path("configs/vcm_paper.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 1) << r.err;  // the published RGESO misses P_2, P_3
  const json m = read_json(out + "/report.json")["margins"];
  const std::string svg = slurp(out + "/bode_loop.svg");
  const auto ticks = svg_decade_ticks(svg);
  ASSERT_GE(ticks.size(), 2u);
  struct Kind {
    const char* cls;
    const char* list;
    const char* margin;
  };
  for (const Kind& k : {Kind{"gain-crossing", "gain_crossings", "phase_margin_deg"},
                        Kind{"phase-crossing", "phase_crossings", "gain_margin_db"}}) {
    const auto groups = svg_groups(svg, k.cls);
    ASSERT_EQ(groups.size(), m[k.list].size()) << k.cls;
    ASSERT_FALSE(groups.empty()) << k.cls;
    for (const json& c : m[k.list]) {
      const double w = c["frequency"].get<double>();
      bool found = false;
      for (const auto& g : groups) {
        if (std::abs(std::stod(g.data.at("frequency")) / w - 1.0) > 1e-9) continue;
        found = true;
        EXPECT_NEAR(std::stod(g.data.at("margin")), c[k.margin].get<double>(), 1e-9 * std::abs(c[k.margin].get<double>()));
        int dashed = 0;
        for (const auto& l : g.lines) {
          EXPECT_NEAR(l.x1, svg_log_x(ticks, w), 0.05) << k.cls << " at " << w;  // pixels to 2 decimals
          dashed += l.dashed;
        }
        EXPECT_EQ(dashed, 2) << k.cls << " at " << w;  // through both panels
      }
      EXPECT_TRUE(found) << k.cls << " at " << w << " not marked";
    }
  }
  // The title (the document's first text) names the reported margins, as `margin` does.
  char title[160];
  std::snprintf(title, sizeof title, "GM = %.4g dB (at %.4g rad/s), PM = %.4g deg (at %.4g rad/s)",
                m["gain_margin_db"].get<double>(), m["gain_margin_frequency"].get<double>(),
                m["phase_margin_deg"].get<double>(), m["crossover_frequency"].get<double>());
  const std::size_t first_text = svg.find("<text ");
  const std::size_t b = svg.find('>', first_text) + 1;
  EXPECT_NE(svg.substr(b, svg.find('<', b) - b).find(title), std::string::npos) << title;
  EXPECT_EQ(svg_groups(svg, "margin-reference").size(), 1u);  // 0 dB and -180 deg
}

// nyquist.svg marks report.json's modulus margin and disk margin on the curve it draws
// (tests/nyquist_check.h: the nearest point of the curve to -1, the circle, the
// exclusion disk of alpha), on the VCM (n = 2, q = 2, lightly damped resonances, GM < 0)
// and on a q = 1 loop with an integrator in the plant (|L| grows without bound at low
// frequency: the compressed far field), Gp = 5 / (s (s + 3)) with a reduced observer
// (tests/implementation/loops.h, reduced_observer_loop).
TEST(MarginsCli, NyquistMarksTheReportedModulusAndDiskMargins) {
  const std::string integrator = write_temp_config("nyquist_integrator", R"({
    "name": "Gp = 5 / (s (s + 3)), q = 1",
    "plant": {"num": [5], "den": [1, 3, 0]},
    "b0": 5, "relative_order": 2, "measured_derivatives": 1,
    "controller": {"bandwidth": 25, "damping": 0.8, "state_feedback": "observer"},
    "observer": {"type": "rgeso", "plant_states": 1, "disturbance_states": 2},
    "disturbances": [{"frequency": 30}, {"frequency": 70}],
    "design": {"omega_o": 200, "zeta_n": [6, 3], "zeta_d": [0.3, 0.7]}
  })");
  for (const std::string& cfg : {source_path("configs/vcm_paper.json"), integrator}) {
    const std::string out = temp_dir("m_nyquist_" + fs::path(cfg).stem().string());
    const CliResult r = run_cli("margins " + cfg + " -o " + out + " --quiet");
    ASSERT_LE(r.code, 1) << cfg << ": " << r.err;
    const json m = read_json(out + "/report.json")["margins"];
    SCOPED_TRACE(cfg);
    const std::string svg = slurp(out + "/nyquist.svg");
    expect_nyquist_marks(svg, m["modulus_margin"].get<double>(), m["disk_margin"]["alpha"].get<double>());
    // The closest point is where the report's sensitivity peak is, and so is the disk
    // margin's frequency.
    const auto closest = svg_groups(svg, "closest-point");
    ASSERT_EQ(closest.size(), 1u);
    if (m["sensitivity_peak_frequency"].is_null()) {  // the limit at infinity (the VCM's): L = 0 there
      EXPECT_EQ(closest[0].data.at("frequency"), "inf");
      EXPECT_EQ(closest[0].data.at("re"), "0");
    } else {
      EXPECT_TRUE(Close(std::stod(closest[0].data.at("frequency")), m["sensitivity_peak_frequency"].get<double>(), 1e-11));
    }
    EXPECT_TRUE(Close(std::stod(svg_groups(svg, "disk-margin")[0].data.at("frequency")),
                      m["disk_margin"]["frequency"].get<double>(), 1e-11));
    const auto first = svg_complex_points(svg_groups(svg, "nyquist-curve")[0].data.at("points")).front();
    if (cfg == integrator) {
      EXPECT_GT(std::abs(first), 1e3);  // the far field the compression holds
    }
  }
}

// One unit in the last printed digit (the paper's rounding of the last digit is not
// consistent; see tests/observer/vcm_tables_test.cpp).
void expect_printed(double value, double printed, double unit, const char* what) {
  EXPECT_NEAR(value, printed, unit) << what;
}

struct Table6Column {
  const char* config;
  bool gm_inf;
  double gm, pm, tm_ms, wc, wc_unit, fs, fs_unit;
};

// Table 6 (Piao et al. 2024), columns GESO_1 .. GESO_4 and RGESO: GM, PM, t_m, W_c, f_s.
TEST(MarginsCli, Table6EveryCell) {
  const Table6Column cols[] = {
      {"configs/vcm_geso1.json", true, 0, 89.51, 0.0031, 5.04e5, 1e3, 1.60e5, 1e3},
      {"configs/vcm_geso2.json", true, 0, 75.85, 0.0027, 4.90e5, 1e3, 1.56e5, 1e3},
      {"configs/vcm_geso3.json", false, -20.07, 51.03, 0.0258, 3.45e4, 1e2, 1.10e4, 1e2},
      {"configs/vcm_geso4.json", false, -10.01, 43.32, 0.0458, 1.65e4, 1e2, 5.25e3, 1e1},
      {"configs/vcm_paper.json", false, -10.85, 81.21, 0.2790, 5080, 1, 1.62e3, 1e1},
  };
  for (const auto& c : cols) {
    // Every GESO_i meets S_i; the published RGESO misses P_2, P_3 (exit 1).
    const json r = margins_report(c.config, std::string(c.config).find("paper") != std::string::npos ? 1 : 0);
    const json& m = r["margins"];
    if (c.gm_inf) EXPECT_TRUE(m["gain_margin_db"].is_null()) << c.config;
    else expect_printed(m["gain_margin_db"].get<double>(), c.gm, 0.01, c.config);
    expect_printed(m["phase_margin_deg"].get<double>(), c.pm, 0.01, c.config);
    expect_printed(m["delay_margin_s"].get<double>() * 1e3, c.tm_ms, 0.0001, c.config);
    expect_printed(m["crossover_frequency"].get<double>(), c.wc, c.wc_unit, c.config);
    expect_printed(m["sampling_frequency_hz"].get<double>(), c.fs, c.fs_unit, c.config);
    EXPECT_TRUE(r["closed_loop"]["stable"].get<bool>()) << c.config;
  }
}

// Table 5 (Piao et al. 2024), columns w_o = 2000, 1000, 900, 800 (712.19 is vcm_paper).
TEST(MarginsCli, Table5EveryCell) {
  struct Col { const char* config; double gm, pm, tm_ms, wc; } cols[] = {
      {"configs/vcm_table5_wo2000.json", -21.28, 77.12, 0.2057, 6544},
      {"configs/vcm_table5_wo1000.json", -14.07, 79.79, 0.2572, 5415},
      {"configs/vcm_table5_wo900.json", -13.05, 80.24, 0.2643, 5299},
      {"configs/vcm_table5_wo800.json", -11.93, 80.73, 0.2718, 5183},
  };
  for (const auto& c : cols) {
    const json r = margins_report(c.config, 1);
    const json& m = r["margins"];
    expect_printed(m["gain_margin_db"].get<double>(), c.gm, 0.01, c.config);
    expect_printed(m["phase_margin_deg"].get<double>(), c.pm, 0.01, c.config);
    expect_printed(m["delay_margin_s"].get<double>() * 1e3, c.tm_ms, 0.0001, c.config);
    expect_printed(m["crossover_frequency"].get<double>(), c.wc, 1, c.config);
  }
}

// The published design (Table 4; docs/tuning.md) meets S_i (at the nominal frequencies)
// and M (active, about 918 rad/s) but misses P_2 and P_3 (-63 to -65 dB), meets P_1
// (-88.5 dB).
TEST(MarginsCli, PublishedDesignConstraintTable) {
  const json r = margins_report("configs/vcm_paper.json", 1);
  EXPECT_EQ(r["tool"]["name"], "rgeso-tune");
  EXPECT_EQ(r["command"], "margins");
  EXPECT_FALSE(r["spec_met"].get<bool>());
  int seen = 0;
  for (const json& c : r["constraints"]) {
    const std::string name = c["name"];
    const int i = c.value("index", -1);
    if (name == "attenuation") {
      EXPECT_TRUE(c["satisfied"].get<bool>()) << i;
      EXPECT_NEAR(c["value_db"].get<double>(), -100.0, 0.15) << i;
    } else if (name == "band_low" || name == "band_high") {
      const double v = c["value_db"];
      if (i == 0) {
        EXPECT_TRUE(c["satisfied"].get<bool>());
        EXPECT_NEAR(v, -88.5, 0.1);
      } else {
        EXPECT_FALSE(c["satisfied"].get<bool>()) << name << " " << i;
        EXPECT_GT(v, -65.1);
        EXPECT_LT(v, -62.5);
        EXPECT_NEAR(c["violation"].get<double>(), v + 80.0, 1e-9);
      }
    } else if (name == "hinf") {
      EXPECT_NEAR(c["value_db"].get<double>(), -40.0, 0.005);
      EXPECT_TRUE(c["active"].get<bool>());
      EXPECT_NEAR(c["frequency"].get<double>(), 918, 2);
    } else if (name == "stability") {
      EXPECT_TRUE(c["satisfied"].get<bool>());
    }
    ++seen;
  }
  EXPECT_EQ(seen, 3 + 6 + 1 + 1 + 1);
  const json& m = r["margins"];
  EXPECT_EQ(m["phase_crossings"].size(), 4u);  // near 200.3, 393.2, 399.7 and 948.2 rad/s
  EXPECT_NEAR(m["gain_margin_frequency"].get<double>(), 948.2, 0.1);
}

TEST(MarginsCli, JsonOnStdoutAndVersion) {
  const std::string out = temp_dir("json");
  const CliResult r = run_cli("margins " + source_path("configs/vcm_geso4.json") + " --json -o " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);  // stdout is the report and nothing else
  EXPECT_EQ(j, read_json(out + "/report.json"));
  const CliResult v = run_cli("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("rgeso-tune 0.1.0"), std::string::npos) << v.out;
  const CliResult val = run_cli("validate " + source_path("configs/vcm_paper.json"));
  EXPECT_EQ(val.code, 0) << val.err;
}

// Bad input: exit 2, a one-line message naming the JSON pointer, and no report file.
TEST(MarginsCli, BadInputExitsTwoWithoutReport) {
  struct Case { const char* name; std::string text; const char* pointer; } cases[] = {
      {"empty", "", "/:"},
      {"malformed", "{\"plant\": ", "/:"},
      {"unknown", R"({"plant":{"num":[1],"den":[1,1,1]},"b0":1,"relative_order":2,"measured_derivatives":2,
        "controller":{"gains":[1,1]},"observer":{"type":"geso","plant_states":0,"disturbance_states":1},
        "design":{"omega_o":10},"extra":1})", "/extra"},
      {"b0zero", R"({"plant":{"num":[1],"den":[1,1,1]},"b0":0,"relative_order":2,"measured_derivatives":2,
        "controller":{"gains":[1,1]},"observer":{"type":"geso","plant_states":0,"disturbance_states":1},
        "design":{"omega_o":10}})", "/b0"},
      {"nodesign", R"({"plant":{"num":[1],"den":[1,1,1]},"b0":1,"relative_order":2,"measured_derivatives":2,
        "controller":{"gains":[1,1]},"observer":{"type":"geso","plant_states":0,"disturbance_states":1}})", "/design"},
  };
  for (const auto& c : cases) {
    const std::string cfg = write_temp_config(c.name, c.text);
    const std::string out = temp_dir(std::string("bad_") + c.name);
    const CliResult r = run_cli("margins " + cfg + " -o " + out);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.pointer), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": one line: " << r.err;
    EXPECT_FALSE(fs::exists(out + "/report.json")) << c.name;
    EXPECT_FALSE(fs::exists(out + "/report.md")) << c.name;
  }
  const CliResult missing = run_cli("margins /nonexistent/x.json");
  EXPECT_EQ(missing.code, 2);
  const CliResult usage = run_cli("margins");
  EXPECT_EQ(usage.code, 2);
  const CliResult badopt = run_cli("margins " + source_path("configs/vcm_paper.json") + " --frobnicate");
  EXPECT_EQ(badopt.code, 2);
}


// Issue config of the false crossing near 0 rad/s: controller.bandwidth with n = 3 gives
// K a repeated root, and the GESO loop on a plant with an integrator has no phase
// crossing at all (its phase stays above -180 deg), so the GM is infinite (null) and
// phase_crossings is empty. |1 + L| exceeds 1 at every finite frequency here, so the
// modulus margin is the limit 1 as w -> inf (L strictly proper), whose frequency is null.
TEST(MarginsCli, NoPhaseCrossingGivesNullGainMargin) {
  const std::string cfg = write_temp_config("no_phase_crossing", R"({
    "plant": {"num": [5000.0], "den": [1.0, 100.0, 2400.0, 0.0]},
    "b0": 5000.0, "relative_order": 3, "measured_derivatives": 3,
    "controller": {"bandwidth": 10.0},
    "observer": {"type": "geso", "plant_states": 0, "disturbance_states": 1},
    "design": {"omega_o": 50.0}})");
  const std::string out = temp_dir("m_no_phase_crossing");
  const CliResult r = run_cli("margins " + cfg + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = read_json(out + "/report.json");
  EXPECT_TRUE(j["margins"]["gain_margin_db"].is_null()) << j["margins"].dump();
  EXPECT_TRUE(j["margins"]["phase_crossings"].empty()) << j["margins"]["phase_crossings"].dump();
  EXPECT_LE(j["margins"]["modulus_margin"].get<double>(), 1.0 + 1e-12);
  EXPECT_NEAR(j["margins"]["modulus_margin"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(j["margins"]["sensitivity_peak_frequency"].is_null());
}

}  // namespace
}  // namespace rgeso::test
