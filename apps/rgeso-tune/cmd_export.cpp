// `rgeso-tune export CONFIG [--fs HZ|auto] [--method tustin|zoh] [--delay-samples K]`
// (docs/implementation.md): the discrete controller at f_s, its sampled-data analysis
// beside the continuous one, controller.h/.c/.json/.m, test_vectors.csv, the sampled
// loop's plots (bode_loop_sampled.svg, bode_gdy_sampled.svg, nyquist_sampled.svg), and with an
// `anf` section the ANF in C (anf.h/.c/.json, anf_vectors.csv). Exit 0 when
// the sampled-data loop (and, with precision float, the loop with rounded coefficients)
// keeps every requirement the continuous one meets; 1 otherwise; 2 for bad input.
#include <memory>
#include <optional>

#include "algebra/errors.h"
#include "app.h"
#include "commands.h"
#include "implementation/anf_export.h"
#include "implementation/codegen.h"
#include "implementation/export.h"
#include "io/anf_config.h"
#include "io/fields_json.h"
#include "io/implementation_config.h"
#include "io/implementation_report.h"
#include "io/plots.h"
#include "io/report.h"
#include "workflow/export_run.h"

namespace rgeso::app {
namespace {

using namespace rgeso::implementation;

struct ExportCli {
  std::string fs;
  std::string method;
  std::optional<int> delay;
};

// The implementation section with the flags laid over it; bad flags are reported
// before the config is read.
ImplementationOptions options_of(const CommonOptions& o, const ExportCli& cli, io::Config& cfg) {
  std::optional<std::optional<double>> fs_flag;
  if (!cli.fs.empty()) fs_flag = io::parse_sampling_frequency(cli.fs);
  std::optional<DiscretisationMethod> method_flag;
  if (!cli.method.empty()) {
    try {
      method_flag = io::parse_enum<DiscretisationMethod>(io::json(cli.method), "--method");
    } catch (const io::ConfigError& e) {
      throw InvalidArgument("implementation.method", "must be one of " + io::enum_names<DiscretisationMethod>());
    }
  }
  if (cli.delay && (*cli.delay < 0 || *cli.delay > 100))
    throw InvalidArgument("implementation.delay_samples", "must be in [0, 100], got " + std::to_string(*cli.delay));
  cfg = load_config(o.config_path);
  ImplementationOptions opt = io::parse_implementation_options(cfg.implementation);
  if (fs_flag) opt.sampling_frequency_hz = *fs_flag;
  if (method_flag) opt.method = *method_flag;
  // The flag is the whole delay in samples: it replaces delay_s as well.
  if (cli.delay) {
    opt.delay_samples = *cli.delay;
    opt.delay_s.reset();
  }
  opt.validate();
  return opt;
}

// The ANF exported beside the controller (the config's anf section read at the
// controller's sample time), and the export's warnings.
void add_anf_and_warnings(const io::Config& cfg, workflow::ExportRun& run) {
  run.warnings = io::float_warnings(run);
  if (!cfg.anf.is_null()) {
    io::json a = cfg.anf;
    a["sample_time"] = run.controller.sample_time;
    run.anf = anf_export(io::parse_anf_options(a, cfg.disturbances));
  }
  if (run.anf && run.options.precision == Precision::single_precision &&
      run.anf->method != estimation::Method::cascaded_rpe)
    run.warnings.push_back("the direct ANF (" + estimation::to_string(run.anf->method) +
                           ") in float is not reliable: measured on the VCM's ANF test signal at 5 kHz, its float run "
                           "leaves the double estimates (rlm: NaN; with delta_normalised finite but apart, NaN on "
                           "vcm_simulate.json at 20 kHz); keep precision double for it or use cascaded_rpe "
                           "(docs/implementation.md)");
}

Outputs export_outputs(const CommonOptions& o, const io::Config& cfg, const ClosedLoop& loop,
                       const workflow::ExportRun& run) {
  const DiscreteController& c = run.controller;
  const GeneratedCode code = generate_code(c, run.options.precision, run.section_form);
  Outputs out;
  out.report = report_header(o, "export");
  out.report["design"] = io::design_json(loop);
  out.report["implementation"] = io::implementation_json(run);
  out.markdown = "# " + report_title(cfg, o, "discrete controller export") + "\n\n" + io::implementation_markdown(run);
  out.files["controller.h"] = code.header;
  out.files["controller.c"] = code.source;
  out.files["controller.m"] = code.octave;
  out.files["controller.json"] = io::controller_json(c, run.options.precision, run.section_form).dump(2) + "\n";
  out.files["test_vectors.csv"] = io::test_vectors_csv(test_vectors(c), c.q);
  out.files.merge(io::sampled_plots(loop, cfg, run));
  if (run.anf) {
    const GeneratedAnf anf = generate_anf_code(*run.anf, run.options.precision);
    out.files["anf.h"] = anf.header;
    out.files["anf.c"] = anf.source;
    out.files["anf.json"] = io::anf_json(*run.anf, run.options.precision).dump(2) + "\n";
    out.files["anf_vectors.csv"] = io::anf_vectors_csv(anf_vectors(*run.anf));
  }
  return out;
}

int run_export(const CommonOptions& o, const ExportCli& cli) {
  io::Config cfg;
  const ImplementationOptions opt = options_of(o, cli, cfg);
  // The anf section is checked before any work (read again at the controller's sample time).
  if (!cfg.anf.is_null()) (void)io::parse_anf_options(cfg.anf, cfg.disturbances);
  const ClosedLoop loop = cfg.closed_loop_of_design();
  workflow::ExportRun run = workflow::run_export(loop, cfg.disturbances, cfg.spec ? &*cfg.spec : nullptr,
                                                 cfg.resonance_frequencies(), opt);
  add_anf_and_warnings(cfg, run);
  const Outputs out = export_outputs(o, cfg, loop, run);
  say(o, io::implementation_summary(run));
  emit(o, out);
  return run.ok() ? kOk : kRequirement;
}

}  // namespace

Command export_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto cli = std::make_shared<ExportCli>();
    sub.add_option("--fs", cli->fs, "sampling frequency in Hz, or auto: the lowest meeting the requirements");
    sub.add_option("--method", cli->method, "tustin (resonances prewarped at w_i) or zoh");
    sub.add_option("--delay-samples", cli->delay, "computation delay in samples (default 1)");
    return [cli, &common]() -> int {
      io::Origins flags;
      if (!cli->fs.empty()) flags["implementation.sampling_frequency_hz"] = "--fs";
      if (!cli->method.empty()) flags["implementation.method"] = "--method";
      if (cli->delay) flags["implementation.delay_samples"] = "--delay-samples";
      return guarded([&] { return run_export(common, *cli); }, flags);
    };
  };
  return {"export", "discrete controller, sampled-data analysis and firmware code", setup};
}

}  // namespace rgeso::app
