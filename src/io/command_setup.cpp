#include "io/command_setup.h"

#include "algebra/errors.h"
#include "digital/sampled_tune.h"
#include "io/fields_json.h"
#include "simulation/simulate.h"

namespace rgeso::io {

BsfSetup parse_bsf_config(const std::string& text) {
  const json root = parse_json_strict(text);
  if (root.is_object() && root.contains("b0")) return parse_config(text).bsf_section();
  BsfConfigForm f;
  FieldReader reader(root, "");
  f.visit(reader);
  reader.finish();
  const std::vector<Disturbance> disturbances = disturbance_ranges(f.disturbances);
  const bsf::BsfOptions options = read_bsf_options(root.at("bsf"), disturbances);
  const bool continuous = !f.plant.num.empty() || !f.plant.den.empty();
  if (continuous && f.plant.discrete) throw ConfigError("/plant", "give either num and den or discrete, not both");
  if (!continuous && !f.plant.discrete) throw ConfigError("/plant", "needs num and den, or discrete");
  if (!continuous) return bsf_setup(f.name, *f.plant.discrete, disturbances, options);
  if (f.plant.num.empty()) throw missing_key("/plant/num");
  if (f.plant.den.empty()) throw missing_key("/plant/den");
  if (f.plant.den[0] == 0.0) throw ConfigError("/plant/den/0", "leading coefficient must be non-zero");
  return bsf_setup(f.name, Polynomial::from_descending(f.plant.num), Polynomial::from_descending(f.plant.den),
                   disturbances, options);
}

json every_config_schema() {
  json a = config_schema(), b = dob_config_schema();
  for (json* s : {&a, &b}) s->erase("$schema");
  return json{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"title", "rgeso-tune config (an RGESO config, or a dob config with plant.state_space)"},
              {"type", "object"},
              {"oneOf", json::array({a, b})}};
}

SimulationSetup simulation_setup(const Config& cfg) {
  simulation::SimulationOptions o = cfg.simulation_section();
  const ClosedLoop loop = cfg.closed_loop_of_design();
  implementation::ImplementationOptions impl = cfg.implementation;
  if (!impl.sampling_frequency_hz)
    throw ConfigError("/implementation/sampling_frequency_hz",
                      "simulate needs the controller's sampling frequency (a number in Hz; no search)");
  estimation::AnfOptions anf;
  if (o.anf) {
    if (cfg.disturbances.empty())
      throw ConfigError("/disturbances", "the ANF of simulate needs the disturbances (one per resonance)");
    anf = cfg.anf_options().anf;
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
  const simulation::SimulationOptions& options = cfg.simulation_section();
  BsfSimulationSetup s{cfg.bsf_section(), options, {}};
  const double T = s.bsf.plant.sample_time;
  if (s.options.anf) {
    s.anf = cfg.anf_options().anf;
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
  if (cfg.simulation && cfg.simulation->controller == simulation::LoopController::bsf)
    (void)bsf_simulation_setup(cfg);
  else
    (void)simulation_setup(cfg);
}

PointConfig parse_point_config(const TablePlan& plan, const std::vector<double>& x, const std::string& label) {
  try {
    PointConfig pc{parse_config(point_config_json(plan, x).dump())};
    if (plan.settings.mode == table::Mode::margins && !pc.config.design)
      throw ConfigError("/design", "table mode margins analyses the config's design: give one");
    if (plan.settings.mode == table::Mode::tune && !pc.config.spec)
      throw ConfigError("/spec", "table mode tune needs a spec (the constraints of (52))");
    return pc;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    const std::string rule = what.substr(what.find(": ") + 2);
    throw ConfigError(e.pointer(), label + ": " + rule);
  }
}

std::vector<PointConfig> check_points(const TablePlan& plan) {
  std::vector<PointConfig> out;
  out.reserve(plan.grid.size());
  for (std::size_t i = 0; i < plan.grid.size(); ++i) {
    const auto x = plan.grid.point(i);
    out.push_back(parse_point_config(plan, x, point_label(plan, "table point " + std::to_string(i), x)));
  }
  if (plan.settings.validate_between)
    for (const auto& cell : plan.grid.cells()) {
      const auto x = plan.grid.midpoint(cell);
      (void)parse_point_config(plan, x, point_label(plan, "midpoint of the cell at point " + std::to_string(plan.grid.index(cell)), x));
    }
  return out;
}

table::PointProblem point_problem(const TablePlan& plan, const PointConfig& pc) {
  const Config& c = pc.config;
  table::PointProblem p;
  p.mode = plan.settings.mode;
  p.loop = c.loop;
  p.disturbances = c.disturbances;
  p.spec = c.spec;
  p.resonance_omegas = c.resonance_frequencies();
  if (c.design) p.design = c.closed_loop(*c.design).design();
  p.tuning = c.tuning;
  p.robust_ranges = workflow::robust_ranges(c.disturbances, c.robust.variation);
  p.robust = c.robust.options;
  // A rate in the point's implementation section: the point on the sampled-data loop.
  implementation::ImplementationOptions io = c.implementation;
  if (io.sampling_frequency_hz) {
    io.validate();
    if (p.spec) digital::check_sampled_spec(*p.spec);
    p.sampled = io;
  }
  return p;
}

}  // namespace rgeso::io
