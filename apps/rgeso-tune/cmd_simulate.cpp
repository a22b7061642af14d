// `rgeso-tune simulate CONFIG` (docs/implementation.md, "The adaptive loop in
// simulation"): the plant, the discrete controller at the implementation section's f_s,
// the ANF fed with the observer's disturbance estimate retuning the sections, beside
// the fixed design. Writes simulation.csv, the sim_*.svg plots, report.json (key
// `simulation`) and report.md. Exit 0 when it ran; 2 for bad input (every key named by
// its pointer, the duration cap at /simulation/duration_s); 3 when the loop diverges.
// A signal ends the run at once (130 / 143, main()'s signal thread), nothing written.
#include "app.h"
#include "commands.h"
#include "io/report.h"
#include "io/simulation_config.h"
#include "io/simulation_report.h"

namespace rgeso::app {

namespace {

int run_simulate(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  const io::SimulationSetup s = io::simulation_setup(cfg);
  const simulation::Result r =
      simulation::simulate(s.loop, s.controller, cfg.disturbances, s.options, s.anf);
  Outputs out;
  out.report = report_header(o, "simulate");
  out.report["design"] = io::design_json(s.loop);
  out.report["simulation"] = io::simulation_json(s, r);
  out.markdown = "# " + report_title(cfg, o, "the adaptive loop in simulation") + "\n\n" + io::simulation_markdown(s, r);
  out.files = io::simulation_plots(r);
  out.files["simulation.csv"] = io::simulation_csv(r, io::csv_stride(r));
  say(o, io::simulation_summary(r));
  emit(o, out);
  return kOk;
}

}  // namespace

Command simulate_command() {
  return simple_command("simulate", "the adaptive loop (plant, discrete controller, ANF) in simulation", &run_simulate);
}

}  // namespace rgeso::app
