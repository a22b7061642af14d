// `rgeso-tune robust-check CONFIG [--variation F] [--sweep F1:F2:STEP]
//                                 [--perturb F --samples K --seed S] [--jobs J]` (docs/robust.md).
// Exit 0 only when the family is robustly_stable (and, when requested, every perturbed
// plant gives a stable loop); 1 when inconclusive or not_robust; 2 for bad input; 3 for
// a numerical failure.
#include <iostream>
#include <memory>
#include <optional>

#include "algebra/errors.h"
#include "app.h"
#include "commands.h"
#include "io/commands.h"
#include "io/format.h"
#include "io/robust_config.h"
#include "workflow/robust_run.h"

namespace rgeso::app {
namespace {

struct RobustCli {
  std::optional<double> variation;
  std::string sweep;
  std::optional<double> perturb;
  std::optional<int> samples;
  std::optional<long long> seed;
  std::optional<int> jobs;
};

// The flags' values, checked before anything runs (errors name the options' fields;
// guarded() maps those set by flags to the flag).
std::vector<double> checked_flags(const RobustCli& cli) {
  std::vector<double> sweep;
  if (!cli.sweep.empty()) sweep = io::parse_sweep(cli.sweep);
  workflow::RobustRunOptions flags;
  flags.variation = cli.variation;
  check_fields(flags, "robust");
  if ((cli.samples || cli.seed) && !cli.perturb)
    throw InvalidArgument(cli.samples ? "robust.plant_perturbation.samples" : "robust.plant_perturbation.seed",
                          "--samples and --seed need --perturb F");
  if (cli.seed && *cli.seed < 0)
    throw InvalidArgument("robust.plant_perturbation.seed", "must be >= 0, got " + std::to_string(*cli.seed));
  if (cli.jobs && (*cli.jobs < 1 || *cli.jobs > 1024))
    throw InvalidArgument("robust.jobs", "must be in [1, 1024], got " + std::to_string(*cli.jobs));
  return sweep;
}

// The config's "robust" section with the flags laid over it.
workflow::RobustRunOptions options_of(const io::Config& cfg, const RobustCli& cli, const std::vector<double>& sweep) {
  workflow::RobustRunOptions s = cfg.robust;
  if (cli.variation) s.variation = cli.variation;
  if (cli.jobs) s.options.jobs = *cli.jobs;
  if (!sweep.empty()) s.sweep = sweep;
  if (cli.perturb) {
    robust::PlantPerturbationOptions mc = s.perturbation.value_or(robust::PlantPerturbationOptions{});
    mc.fraction = *cli.perturb;
    if (cli.samples) mc.samples = *cli.samples;
    if (cli.seed) mc.seed = static_cast<std::uint64_t>(*cli.seed);
    mc.validate();
    s.perturbation = mc;
  }
  return s;
}

int run_robust_check(const CommonOptions& o, const RobustCli& cli) {
  const std::vector<double> sweep = checked_flags(cli);
  const io::Config cfg = load_config(o.config_path);
  return emit_output(o, io::robust_check_output(cfg, o.config_path, options_of(cfg, cli, sweep)));
}

}  // namespace

Command robust_check_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto cli = std::make_shared<RobustCli>();  // owned by the body
    sub.add_option("--variation", cli->variation, "check the ranges f_i (1 -+ F) instead of the config's min/max");
    sub.add_option("--sweep", cli->sweep, "also check every F in F1:F2:STEP (report key robust.sweep)");
    sub.add_option("--perturb", cli->perturb, "plant Monte Carlo: coefficients within +-F (Section 6.3)");
    sub.add_option("--samples", cli->samples, "plant Monte Carlo: number of random plants (default 1000)");
    sub.add_option("--seed", cli->seed, "plant Monte Carlo: seed (default 1)");
    sub.add_option("--jobs", cli->jobs, "threads of the robust check (default: the cores present; results do not depend on it)");
    return [cli, &common]() -> int {
      io::Origins flags;  // the fields the given flags set: errors name the flag
      if (cli->variation) flags["robust.variation"] = "--variation";
      if (!cli->sweep.empty()) flags["robust.sweep"] = "--sweep";
      if (cli->perturb) flags["robust.plant_perturbation.fraction"] = "--perturb";
      if (cli->samples) flags["robust.plant_perturbation.samples"] = "--samples";
      if (cli->seed) flags["robust.plant_perturbation.seed"] = "--seed";
      if (cli->jobs) flags["robust.jobs"] = "--jobs";
      return guarded([&] { return run_robust_check(common, *cli); }, flags);
    };
  };
  return {"robust-check", "value-set robust stability over the disturbance-frequency box", setup};
}

}  // namespace rgeso::app
