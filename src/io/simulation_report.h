// The report of `rgeso-tune simulate` (docs/report.md, key `simulation`;
// docs/implementation.md, "The adaptive loop in simulation"): report.json keys, Markdown,
// the stdout summary, simulation.csv and the SVG plots (the paper's Figs. 9-11).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "io/command_setup.h"
#include "simulation/bsf_loop.h"
#include "simulation/campaign.h"
#include "simulation/simulate.h"

namespace rgeso::io {

json simulation_json(const SimulationSetup& s, const simulation::Result& r);
std::string simulation_markdown(const SimulationSetup& s, const simulation::Result& r);
std::string simulation_summary(const simulation::Result& r);

// simulation.csv: t, r, d, then per run (adaptive, fixed) y, u, d_hat, residual and per
// disturbance the true frequency and the frequency in use; every `every`-th sample.
std::string simulation_csv(const simulation::Result& r, std::size_t every);

// The tracking campaign (simulate --campaign): report key simulation.campaign, its
// Markdown section and campaign.csv (one row per run).
json campaign_json(const simulation::CampaignOptions& o, const simulation::CampaignResult& r);
std::string campaign_markdown(const simulation::CampaignResult& r);
std::string campaign_csv(const simulation::CampaignResult& r);

// simulation.controller: bsf: the report key simulation (controller, adaptive.redesigns,
// redesign_time_us, the changes, the fixed BSF), its Markdown and simulation.csv (t, d,
// w_true_i, y/u of both runs, w_adaptive_i).
json bsf_simulation_json(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r);
std::string bsf_simulation_markdown(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r);
std::string bsf_simulation_csv(const simulation::BsfLoopResult& r);

// The rows of simulation.csv: every sample up to kCsvRows rows, else every k-th.
inline constexpr std::size_t kCsvRows = 20001;
std::size_t csv_stride(const simulation::Result& r);

// sim_output.svg (y), sim_input.svg (u), sim_frequencies.svg (in use against true),
// sim_residual.svg, sim_disturbance.svg (d and the estimate d_hat).
std::map<std::string, std::string> simulation_plots(const simulation::Result& r);

}  // namespace rgeso::io
