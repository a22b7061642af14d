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
#include "io/commands.h"

namespace rgeso::app {

namespace {

struct SimulateCli {
  bool campaign = false;
  std::optional<std::size_t> runs;
  std::optional<std::uint64_t> seed;
};

int run_simulate(const CommonOptions& o, const SimulateCli& cli) {
  const io::Config cfg = load_config(o.config_path);
  std::optional<simulation::CampaignOptions> co;
  if (cli.campaign) {
    co.emplace();
    if (cli.runs) co->runs = *cli.runs;
    if (cli.seed) co->seed = *cli.seed;
  }
  return emit_output(o, io::simulate_output(cfg, o.config_path, co));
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
