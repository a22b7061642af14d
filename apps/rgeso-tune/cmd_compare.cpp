// `rgeso-tune compare CONFIG`: GESO_1..4 of (62), bandwidths from (66), against the
// RGESO of the config's design (or, without one, the tuned design): Tables 4 and 6,
// the noise figures of G_n^u (Fig. 8), the G_r^y bandwidth (Fig. 7) and one SVG per
// response overlaying all five (Fig. 6: G_d^y). Exit 0 when every loop is stable and the
// RGESO meets its spec; 1 otherwise; 3 when the tuner failed.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app.h"
#include "io/report.h"
#include "io/svg.h"
#include "io/tuning_config.h"
#include "io/tuning_report.h"
#include "tuning/compare.h"
#include "tuning/realisation.h"
#include "tuning/tune.h"

namespace rgeso::app {

tuning::Result tune_config(const CommonOptions& o, const io::Config& cfg, tuning::Options& opt);  // cmd_tune.cpp

namespace {

std::vector<double> plot_grid(const tuning::CompareResult& c) {
  std::vector<double> all;
  for (const auto& e : c.entries) all.insert(all.end(), e.analysis.grid.begin(), e.analysis.grid.end());
  std::sort(all.begin(), all.end());
  std::vector<double> w;
  double last = 0.0;
  for (double x : all) {
    if (x < 1.0 || x > 1e7) continue;
    if (last == 0.0 || x / last > 1.001) {
      w.push_back(x);
      last = x;
    }
  }
  return w;
}

}  // namespace

int run_compare(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  if (!cfg.spec) throw io::ConfigError("/spec", "compare needs a spec (S_i of (66))");
  if (cfg.loop.observer != ObserverType::rgeso)
    throw io::ConfigError("/observer/type", "compare needs an rgeso observer (the GESOs are built from it)");
  Outputs out;
  std::optional<tuning::Result> tuned;
  tuning::Options opt;
  ObserverDesign design;
  if (cfg.design) {
    design = cfg.closed_loop_of_design().design();
  } else {
    opt = io::parse_tuning_options(cfg.tuning);
    tuned = tune_config(o, cfg, opt);
    if (!tuned->has_design) {
      out.report["tool"] = io::tool_json();
      out.report["command"] = "compare";
      out.report["config"] = o.config_path;
      out.report["tuning"] = io::tuning_json(*tuned, opt);
      say(o, "tuning " + tuning::to_string(tuned->status) + ": " + tuned->message + "\n");
      emit(o, out);
      return kInternal;
    }
    design = tuned->design;
  }
  const ClosedLoop rgeso(cfg.loop, design);
  const tuning::CompareResult c = tuning::compare_observers(rgeso, cfg.disturbances, *cfg.spec);
  const LoopAnalysis& a = c.entries.back().analysis;
  const std::vector<ConstraintValue> cs = evaluate_constraints(rgeso, a, *cfg.spec, cfg.resonance_frequencies());
  out.report = io::analysis_report("compare", o.config_path, rgeso, a, cs);
  out.report["comparison"] = io::comparison_json(c);
  out.report["comparison_frequency"] = c.compare_frequency;
  out.report["comparison_limit_db"] = c.compare_limit_db;
  out.report["realisation"] = io::realisation_json(rgeso_realisation(rgeso));
  if (tuned) out.report["tuning"] = io::tuning_json(*tuned, opt);
  const std::string title = cfg.name.empty() ? o.config_path : cfg.name;
  out.markdown = io::analysis_markdown(title + ": compare (RGESO)", rgeso, a, cs) + "\n" + io::comparison_markdown(c) +
                 (tuned ? "\n" + io::tuning_markdown(*tuned) : std::string());

  // Figs 6-8: one overlay per response.
  const std::vector<double> w = plot_grid(c);
  std::vector<io::BodeSeries> gdy, gnu, gry;
  for (const auto& e : c.entries) {
    const ClosedLoop l(e.structure, e.design);
    io::BodeSeries d{e.observer, w, {}}, n{e.observer, w, {}}, r{e.observer, w, {}};
    for (double x : w) {
      d.g.push_back(l.gdy(x));
      n.g.push_back(l.gnu(x));
      r.g.push_back(l.gry(x));
    }
    gdy.push_back(std::move(d));
    gnu.push_back(std::move(n));
    gry.push_back(std::move(r));
  }
  std::vector<io::BodeLimit> limits;
  const auto wd = cfg.resonance_frequencies();
  for (std::size_t i = 0; i < cfg.spec->attenuation_db.size(); ++i) limits.push_back({"S", wd[i], wd[i], cfg.spec->attenuation_db[i]});
  if (cfg.spec->hinf_db) limits.push_back({"M", 1.0, 1e7, *cfg.spec->hinf_db});
  out.files["compare_gdy.svg"] = io::svg_bode("G_d^y of GESO_1..4 and the RGESO (Fig. 6)", gdy, limits);
  out.files["compare_gry.svg"] = io::svg_bode("G_r^y of GESO_1..4 and the RGESO (Fig. 7)", gry);
  out.files["compare_gnu.svg"] = io::svg_bode("G_n^u of GESO_1..4 and the RGESO (Fig. 8)", gnu);
  add_bode_plots(out, rgeso, cfg, a.grid);

  std::string summary = "observer   omega_o     GM(dB)   PM(deg)  t_m(ms)   W_c(rad/s)  f_s(Hz)    noise@1e4(dB)\n";
  for (const auto& e : c.entries) {
    const Margins& m = e.analysis.margins;
    char b[256], gm[32] = "Inf";
    if (m.gain_margin_db) std::snprintf(gm, sizeof gm, "%.2f", *m.gain_margin_db);
    std::snprintf(b, sizeof b, "%-10s %-11.4g %-8s %-8.2f %-9.4f %-11.4g %-10.4g %.1f\n", e.observer.c_str(), e.design.omega_o, gm,
                  m.phase_margin_deg.value_or(NAN), m.delay_margin_s.value_or(NAN) * 1e3,
                  m.crossover_frequency.value_or(NAN), m.sampling_frequency_hz.value_or(NAN),
                  e.noise_gain_db.size() > 1 ? e.noise_gain_db[1].second : NAN);
    summary += b;
  }
  say(o, summary);
  emit(o, out);
  bool ok = all_satisfied(cs);
  for (const auto& e : c.entries) ok = ok && e.analysis.poles.stable;
  return ok ? kOk : kRequirement;
}

}  // namespace rgeso::app
