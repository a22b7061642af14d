#include "io/simulation_config.h"

#include "algebra/errors.h"
#include "io/anf_config.h"
#include "io/fields_json.h"
#include "io/implementation_config.h"
#include "simulation/simulate.h"

namespace rgeso::io {

simulation::SimulationOptions parse_simulation_options(const json& j) {
  simulation::SimulationOptions o;
  read_fields(j, "/simulation", o);
  return o;
}

json simulation_options_json(const simulation::SimulationOptions& o) { return write_fields(o); }

SimulationSetup simulation_setup(const Config& cfg) {
  if (cfg.simulation.is_null())
    throw ConfigError("/simulation", "simulate needs a simulation section with at least duration_s");
  simulation::SimulationOptions o = parse_simulation_options(cfg.simulation);
  const ClosedLoop loop = cfg.closed_loop_of_design();
  implementation::ImplementationOptions impl = parse_implementation_options(cfg.implementation);
  if (!impl.sampling_frequency_hz)
    throw ConfigError("/implementation/sampling_frequency_hz",
                      "simulate needs the controller's sampling frequency (a number in Hz; no search)");
  estimation::AnfOptions anf;
  if (o.anf) {
    if (cfg.disturbances.empty())
      throw ConfigError("/disturbances", "the ANF of simulate needs the disturbances (one per resonance)");
    anf = parse_anf_options(cfg.anf, cfg.disturbances).anf;
  }
  try {
    impl.validate();
    implementation::DiscreteController c = implementation::discretise(loop, 1.0 / *impl.sampling_frequency_hz, impl);
    simulation::check(o, cfg.disturbances, loop, c.sample_time, anf);
    return {loop, impl, std::move(c), o, anf};
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
}

BsfSimulationSetup bsf_simulation_setup(const Config& cfg) {
  if (cfg.simulation.is_null())
    throw ConfigError("/simulation", "simulate needs a simulation section with at least duration_s");
  BsfSimulationSetup s{bsf_setup(cfg), parse_simulation_options(cfg.simulation), {}};
  const double T = s.bsf.plant.sample_time;
  if (s.options.anf) {
    s.anf = parse_anf_options(cfg.anf, cfg.disturbances).anf;
    s.anf.sample_time = T;
  }
  try {
    s.options.validate();
    if (!(s.options.duration_s / T <= simulation::kMaxSamples))
      throw InvalidArgument("simulation.duration_s", "at most " + format_value(simulation::kMaxSamples) +
                                                         " samples of the BSF's T = " + format_value(T) + " s");
    if (s.options.window_s > s.options.duration_s)
      throw InvalidArgument("simulation.window_s",
                            "must not exceed duration_s = " + format_value(s.options.duration_s) + " s");
    simulation::check_schedules(s.options, cfg.disturbances);
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  return s;
}

void check_simulation(const Config& cfg) {
  if (!cfg.simulation.is_null() && parse_simulation_options(cfg.simulation).controller == simulation::LoopController::bsf)
    (void)bsf_simulation_setup(cfg);
  else
    (void)simulation_setup(cfg);
}

}  // namespace rgeso::io
