// `rgeso-tune tradeoff CONFIG --goal KEY --values A:B:STEPS` (or the config's section
// `tradeoff` {goal, values}; flags override): the optimal w_o as the limit of one spec
// goal sweeps (docs/tuning.md, "Trade-off curves"). Writes report.json (key `tradeoff`),
// report.md, tradeoff.csv and tradeoff.svg. Exit 0 when every point ended with a verdict
// (optimal or infeasible: an infeasible limit is an answer, marked in the outputs); 1
// when tuning.max_seconds ended before the sweep did; 2 for bad input (unknown or
// non-numeric goal, bad A:B:STEPS, a limit outside the goal's range); 3 when the solvers
// failed at some point.
#include <memory>
#include <optional>
#include <string>

#include "algebra/errors.h"
#include "app.h"
#include "commands.h"
#include "digital/sampled_tune.h"
#include "io/plots.h"
#include "io/tradeoff_config.h"
#include "io/tradeoff_report.h"
#include "tuning/tradeoff.h"

namespace rgeso::app {
namespace {

struct TradeoffCli {
  std::string goal;
  std::string values;
};

// The sweep in continuous time, or on the sampled-data loop when the implementation
// section gives a rate (docs/digital.md); `domain` receives "continuous" or "sampled".
tuning::TradeoffResult sweep(const io::Config& cfg, const workflow::TradeoffOptions& s,
                             const std::optional<ObserverDesign>& start, const tuning::TuningOptions& opt,
                             std::string& domain) {
  const implementation::ImplementationOptions io_opt = cfg.implementation;
  domain = io_opt.sampling_frequency_hz ? "sampled" : "continuous";
  if (!io_opt.sampling_frequency_hz)
    return tuning::tradeoff(cfg.loop, cfg.disturbances, *cfg.spec, s.goal, s.values, start, opt);
  digital::check_sampled_spec(*cfg.spec);
  const tuning::Domain d = digital::sampled_domain(cfg.loop, cfg.disturbances, io_opt);
  return tuning::tradeoff(cfg.loop, cfg.disturbances, *cfg.spec, s.goal, s.values, start, opt, d);
}

int run_tradeoff(const CommonOptions& o, const TradeoffCli& cli) {
  // Command-line values first: a bad flag is reported before anything runs.
  std::vector<double> flag_values;
  if (!cli.values.empty()) flag_values = io::parse_tradeoff_values(cli.values);
  const io::Config cfg = load_config(o.config_path);
  if (!cfg.spec) throw io::ConfigError("/spec", "tradeoff needs a spec (the goal is one of its keys)");
  workflow::TradeoffOptions s = cfg.tradeoff;
  if (!cli.goal.empty()) s.goal = cli.goal;
  if (!flag_values.empty()) s.values = flag_values;
  if (s.goal.empty()) throw InvalidArgument("tradeoff.goal", "required: give --goal KEY or the config's tradeoff.goal");
  if (s.values.empty())
    throw InvalidArgument("tradeoff.values", "required: give --values A:B:STEPS or the config's tradeoff.values");
  tuning::TuningOptions opt = cfg.tuning;
  Spec probe = *cfg.spec;
  const std::string unit = tuning::find_goal(probe, s.goal).unit;
  std::optional<ObserverDesign> start;
  if (cfg.design) start = cfg.closed_loop(*cfg.design).design();
  std::string domain;
  const tuning::TradeoffResult r = sweep(cfg, s, start, opt, domain);

  Outputs out;
  out.report = report_header(o, "tradeoff");
  out.report["tradeoff"] = io::tradeoff_json(r, unit, domain);
  out.markdown = "# " + report_title(cfg, o, "trade-off of spec." + r.goal) + "\n\n" + io::tradeoff_markdown(r, unit);
  out.files["tradeoff.csv"] = io::tradeoff_csv(r);
  out.files["tradeoff.svg"] = io::tradeoff_svg(r, unit);
  say(o, io::tradeoff_summary(r));
  emit(o, out);
  if (r.budget_ended) return kRequirement;
  for (const auto& p : r.points)
    if (p.status == tuning::Status::failed) return kInternal;
  return kOk;
}

}  // namespace

Command tradeoff_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto cli = std::make_shared<TradeoffCli>();  // owned by the body
    sub.add_option("--goal", cli->goal, "the scalar numeric spec key whose limit sweeps (e.g. hinf_db, omega_min)");
    sub.add_option("--values", cli->values, "the limits A:B:STEPS (STEPS equal steps from A to B)");
    return [cli, &common]() -> int {
      io::Origins flags;  // the fields the given flags set: errors name the flag
      if (!cli->goal.empty()) flags["tradeoff.goal"] = "--goal";
      if (!cli->values.empty()) flags["tradeoff.values"] = "--values";
      return guarded([&] { return run_tradeoff(common, *cli); }, flags);
    };
  };
  return {"tradeoff", "the optimal omega_o as the limit of one spec goal sweeps (warm-started continuation)", setup};
}

}  // namespace rgeso::app
