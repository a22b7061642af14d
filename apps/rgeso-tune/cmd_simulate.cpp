// `rgeso-tune simulate CONFIG` (docs/implementation.md, "The adaptive loop in
// simulation"): the plant, the discrete controller at the implementation section's f_s,
// the ANF fed with the observer's disturbance estimate retuning the sections, beside
// the fixed design. Writes simulation.csv, the sim_*.svg plots, report.json (key
// `simulation`) and report.md. Exit 0 when it ran; 2 for bad input (every key named by
// its pointer, the duration cap at /simulation/duration_s); 3 when the loop diverges.
// A signal ends the run at once (130 / 143, main()'s signal thread), nothing written.
#include <memory>
#include <optional>

#include "app.h"
#include "commands.h"
#include "io/format.h"
#include "io/report.h"
#include "io/simulation_config.h"
#include "io/simulation_report.h"

namespace rgeso::app {

namespace {

struct SimulateCli {
  bool campaign = false;
  std::optional<std::size_t> runs;
  std::optional<std::uint64_t> seed;
};

// simulation.controller: bsf.
int run_bsf(const CommonOptions& o, const io::Config& cfg) {
  const io::BsfSimulationSetup s = io::bsf_simulation_setup(cfg);
  const simulation::BsfLoopResult r = simulation::simulate_bsf(s.bsf.plant, s.bsf.options, cfg.disturbances,
                                                               s.options, s.anf);
  Outputs out;
  out.report = report_header(o, "simulate");
  out.report["simulation"] = io::bsf_simulation_json(s, r);
  out.markdown = "# " + report_title(cfg, o, "Landau's indirect adaptive BSF loop in simulation") + "\n\n" +
                 io::bsf_simulation_markdown(s, r);
  out.files["simulation.csv"] = io::bsf_simulation_csv(r);
  say(o, "simulated " + std::to_string(r.t.size()) + " samples (bsf); adaptive attenuation " +
             io::format_number(r.adaptive.attenuation_db, "%.2f") + " dB, fixed BSF " +
             io::format_number(r.fixed.attenuation_db, "%.2f") + " dB, " + std::to_string(r.adaptive.redesigns) +
             " redesigns\n");
  emit(o, out);
  return kOk;
}

int run_simulate(const CommonOptions& o, const SimulateCli& cli) {
  const io::Config cfg = load_config(o.config_path);
  if (!cfg.simulation.is_null() &&
      io::parse_simulation_options(cfg.simulation).controller == simulation::LoopController::bsf) {
    if (cli.campaign) throw io::ConfigError("/simulation/controller", "--campaign runs the rgeso controller only");
    return run_bsf(o, cfg);
  }
  const io::SimulationSetup s = io::simulation_setup(cfg);
  std::optional<simulation::CampaignResult> camp;
  simulation::CampaignOptions co;
  if (cli.runs) co.runs = *cli.runs;
  if (cli.seed) co.seed = *cli.seed;
  if (cli.campaign) camp = simulation::campaign(s.loop, s.controller, cfg.disturbances, s.options, s.anf, co);
  const simulation::Result r =
      simulation::simulate(s.loop, s.controller, cfg.disturbances, s.options, s.anf);
  Outputs out;
  out.report = report_header(o, "simulate");
  out.report["design"] = io::design_json(s.loop);
  out.report["simulation"] = io::simulation_json(s, r);
  out.markdown = "# " + report_title(cfg, o, "the adaptive loop in simulation") + "\n\n" + io::simulation_markdown(s, r);
  out.files = io::simulation_plots(r);
  out.files["simulation.csv"] = io::simulation_csv(r, io::csv_stride(r));
  if (camp) {
    out.report["simulation"]["campaign"] = io::campaign_json(co, *camp);
    out.markdown += io::campaign_markdown(*camp);
    out.files["campaign.csv"] = io::campaign_csv(*camp);
  }
  say(o, io::simulation_summary(r));
  emit(o, out);
  return kOk;
}

}  // namespace

Command simulate_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto cli = std::make_shared<SimulateCli>();
    sub.add_flag("--campaign", cli->campaign,
                 "also run the tracking campaign: seeded random steps and ramps at several noise levels (campaign.csv)");
    sub.add_option("--campaign-runs", cli->runs, "campaign: random patterns per noise level (default 12)");
    sub.add_option("--campaign-seed", cli->seed, "campaign: pattern seed (default 1)");
    return [cli, &common]() -> int {
      io::Origins flags;
      if (cli->runs) flags["simulation.campaign.runs"] = "--campaign-runs";
      return guarded([&] { return run_simulate(common, *cli); }, flags);
    };
  };
  return {"simulate", "the adaptive loop (plant, discrete controller, ANF) in simulation", setup};
}

}  // namespace rgeso::app
