// `rgeso-tune compare CONFIG`: GESO_1..4 of (62), bandwidths from (66), against the
// RGESO of the config's design (or, without one, the tuned design): Tables 4 and 6,
// the noise figures of G_n^u (Fig. 8), the G_r^y bandwidth (Fig. 7) and one SVG per
// response overlaying all five (Fig. 6: G_d^y). Exit 0 when every loop is stable and the
// RGESO meets its spec; 1 otherwise; 3 when the tuner failed.
// With --methods rgeso,geso,bsf,dob (docs/compare.md) the report key `comparison` is
// instead one method-neutral row per design (src/comparison), with both disturbance
// responses of every method and their overlay plots.
#include <algorithm>
#include <memory>
#include <optional>

#include "app.h"
#include "commands.h"
#include "comparison/comparison.h"
#include "comparison/geso.h"
#include "io/bsf_config.h"
#include "io/dob_config.h"
#include "io/plots.h"
#include "io/report.h"
#include "io/result_fields.h"
#include "io/tuning_report.h"
#include "tuning/realisation.h"

namespace rgeso::app {

namespace {

std::vector<std::string> split_methods(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',') {
      if (cur.empty()) throw InvalidArgument("methods", "a comma-separated list of method names, got \"" + s + "\"");
      out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  return out;
}

// The RGESO of the comparison: the config's design, or the tuned one (`tuned` set).
struct Rgeso {
  ObserverDesign design;
  std::optional<tuning::Result> tuned;
  tuning::TuningOptions options;
};

// The context of `compare --methods`: the RGESO, and the bsf and dob inputs of the
// methods that need them (bad input named by its config key; no low-order DOB for the
// plant: exit 2 at /dob).
comparison::Context methods_context(const io::Config& cfg, const ObserverDesign& design,
                                    const std::vector<std::string>& names) {
  comparison::Context ctx;
  ctx.structure = cfg.loop;
  ctx.rgeso = design;
  ctx.disturbances = cfg.disturbances;
  ctx.spec = *cfg.spec;
  if (std::find(names.begin(), names.end(), "bsf") != names.end()) {
    const io::BsfSetup& s = cfg.bsf_section();
    (void)io::design_of(s);
    ctx.bsf_plant = s.plant;
    ctx.bsf_options = s.options;
  }
  if (std::find(names.begin(), names.end(), "dob") != names.end()) {
    const io::CompareDobSetup& s = cfg.dob_section();
    io::check_compare_dob(s);
    ctx.dob_plant = s.plant;
    ctx.dob_options = s.options;
  }
  return ctx;
}

int run_methods(const CommonOptions& o, const io::Config& cfg, const Rgeso& g, const std::string& methods) {
  const std::vector<std::string> names = split_methods(methods);
  const comparison::Context ctx = methods_context(cfg, g.design, names);
  const std::vector<comparison::Row> rows = comparison::compare(ctx, names);
  const std::vector<double> bands = comparison::band_fractions(ctx);
  const ClosedLoop rgeso(cfg.loop, g.design);
  const LoopAnalysis a = analyse(rgeso);
  const std::vector<ConstraintValue> cs = evaluate_constraints(rgeso, a, *cfg.spec, cfg.resonance_frequencies());
  Outputs out = analysis_outputs(o, "compare", cfg, rgeso, a, cs, "compare --methods " + methods);
  out.report.update(io::write_result(io::MethodNamesResult{names}));
  out.report["comparison"] = io::method_rows_json(rows, bands);
  if (g.tuned) out.report["tuning"] = io::tuning_json(*g.tuned, g.options);
  out.markdown += "\n" + io::method_rows_markdown(rows, cfg.disturbances, bands);
  out.files.merge(io::method_plots(rows, cfg.disturbances));
  say(o, io::method_rows_summary(rows));
  emit(o, out);
  bool ok = all_satisfied(cs);
  for (const auto& r : rows) ok = ok && r.stable;
  return ok ? kOk : kRequirement;
}

int run_observers(const CommonOptions& o, const io::Config& cfg, const Rgeso& g) {
  const ClosedLoop rgeso(cfg.loop, g.design);
  const comparison::CompareResult c = comparison::compare_observers(rgeso, cfg.disturbances, *cfg.spec);
  const LoopAnalysis& a = c.entries.back().analysis;
  const std::vector<ConstraintValue> cs = evaluate_constraints(rgeso, a, *cfg.spec, cfg.resonance_frequencies());
  Outputs out = analysis_outputs(o, "compare", cfg, rgeso, a, cs, "compare (RGESO)");
  out.report["comparison"] = io::comparison_json(c);
  out.report.update(io::write_result(io::ComparisonPointResult{c.compare_frequency, c.compare_limit_db}));
  out.report["realisation"] = io::realisation_json(rgeso_realisation(rgeso));
  if (g.tuned) out.report["tuning"] = io::tuning_json(*g.tuned, g.options);
  out.markdown += "\n" + io::comparison_markdown(c) + (g.tuned ? "\n" + io::tuning_markdown(*g.tuned) : std::string());
  out.files.merge(io::comparison_plots(c, cfg));
  say(o, io::comparison_summary(c));
  emit(o, out);
  bool ok = all_satisfied(cs);
  for (const auto& e : c.entries) ok = ok && e.analysis.poles.stable;
  return ok ? kOk : kRequirement;
}

int run_compare(const CommonOptions& o, const std::optional<std::string>& methods) {
  const io::Config cfg = load_config(o.config_path);
  if (!cfg.spec) throw io::ConfigError("/spec", "compare needs a spec (S_i of (66))");
  if (cfg.loop.observer != ObserverType::rgeso)
    throw io::ConfigError("/observer/type", "compare needs an rgeso observer (the GESOs are built from it)");
  Rgeso g;
  if (cfg.design) {
    g.design = cfg.closed_loop_of_design().design();
  } else {
    g.options = cfg.tuning;
    g.tuned = tune_config(o, cfg, g.options);
    if (!g.tuned->has_design) return report_tuning_failure(o, "compare", cfg, *g.tuned, g.options);
    g.design = g.tuned->design;
  }
  return methods ? run_methods(o, cfg, g, *methods) : run_observers(o, cfg, g);
}

}  // namespace

Command compare_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto methods = std::make_shared<std::optional<std::string>>();
    sub.add_option("--methods", *methods,
                   "methods side by side, comma-separated: rgeso, geso, bsf, dob (default: GESO_1..4 against the RGESO)");
    return [methods, &common]() -> int {
      return guarded([&] { return run_compare(common, *methods); }, {{"methods", "--methods"}});
    };
  };
  return {"compare", "GESO_1..4 of (62) against the RGESO (Tables 4, 6; Figs 6-8), or --methods side by side", setup};
}

}  // namespace rgeso::app
