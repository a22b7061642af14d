// `rgeso-tune export CONFIG [--fs HZ|auto] [--method tustin|zoh] [--delay-samples K]`
// (docs/implementation.md): the discrete controller at f_s, its sampled-data analysis
// beside the continuous one, controller.h/.c/.json/.m and test_vectors.csv, and with an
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
#include "io/anf_config.h"
#include "implementation/export.h"
#include "io/fields_json.h"
#include "io/implementation_config.h"
#include "io/implementation_report.h"
#include "io/report.h"

namespace rgeso::app {
namespace {

using namespace rgeso::implementation;

struct ExportCli {
  std::string fs;
  std::string method;
  std::optional<int> delay;
};

int run_export(const CommonOptions& o, const ExportCli& cli) {
  // Flags first: a bad flag is reported before anything runs.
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

  const io::Config cfg = load_config(o.config_path);
  ImplementationOptions opt = io::parse_implementation_options(cfg.implementation);
  if (fs_flag) opt.sampling_frequency_hz = *fs_flag;
  if (method_flag) opt.method = *method_flag;
  if (cli.delay) opt.delay_samples = *cli.delay;
  opt.validate();
  // The anf section (the ANF exported beside the controller): checked now, read again at
  // the controller's sample time below.
  auto anf_at = [&](double T) {
    io::json a = cfg.anf;
    a["sample_time"] = T;
    return anf_export(io::parse_anf_options(a, cfg.disturbances));
  };
  if (!cfg.anf.is_null()) (void)io::parse_anf_options(cfg.anf, cfg.disturbances);

  const ClosedLoop loop = cfg.closed_loop_of_design();
  const LoopAnalysis cont = analyse(loop);
  std::vector<ConstraintValue> cc;
  const std::vector<double> freqs = cfg.resonance_frequencies();
  if (cfg.spec) cc = evaluate_constraints(loop, cont, *cfg.spec, freqs);
  const double wmax = highest_required_frequency(loop, cfg.disturbances, cc);
  Requirements req;
  req.spec = cfg.spec ? &*cfg.spec : nullptr;
  req.design_frequencies = freqs;

  io::ExportFindings f;
  if (opt.sampling_frequency_hz) {
    const double nyquist = 3.14159265358979323846 * *opt.sampling_frequency_hz;
    if (!(nyquist > wmax))
      throw InvalidArgument("implementation.sampling_frequency_hz",
                            "the Nyquist frequency pi f_s = " + format_value(nyquist) +
                                " rad/s must lie above the highest disturbance, resonance and constraint frequency " +
                                format_value(wmax) + " rad/s");
  } else {
    f.search = minimum_sampling_frequency(loop, cont, cc, cfg.disturbances, opt.method, opt.delay_samples, req);
    opt.sampling_frequency_hz = f.search->sampling_frequency_hz;
  }
  f.options = opt;
  const DiscreteController c = discretise(loop, 1.0 / *opt.sampling_frequency_hz, opt.method, opt.delay_samples);
  f.continuous = &cont;
  f.continuous_constraints = cc;
  f.controller = &c;
  f.sampled = analyse_sampled(loop, cont, c, req.spec, freqs);
  f.degradation = compare(cont, cc, f.sampled);
  std::optional<DiscreteController> cf;
  if (opt.precision == Precision::single_precision) {
    cf = rounded_to_float(c);
    f.rounded = analyse_sampled(loop, cont, *cf, req.spec, freqs);
    f.rounded_degradation = compare(cont, cc, *f.rounded);
    f.shifts = float_section_shifts(c);
  }
  f.warnings = io::float_warnings(f);
  f.section_form = resolve_section_form(c, opt.precision, opt.section_form);
  if (!cfg.anf.is_null()) f.anf = anf_at(c.sample_time);
  if (f.anf && opt.precision == Precision::single_precision && f.anf->method != estimation::Method::cascaded_rpe)
    f.warnings.push_back("the direct ANF (" + estimation::to_string(f.anf->method) +
                         ") in float is not reliable: measured on the VCM's ANF test signal at 5 kHz, its float run leaves "
                         "the double estimates (rlm: NaN); keep precision double for it or use cascaded_rpe "
                         "(docs/implementation.md)");

  const GeneratedCode code = generate_code(c, opt.precision, f.section_form);
  Outputs out;
  out.report = report_header(o, "export");
  out.report["design"] = io::design_json(loop);
  out.report["implementation"] = io::implementation_json(f);
  out.markdown = "# " + report_title(cfg, o, "discrete controller export") + "\n\n" + io::implementation_markdown(f);
  out.files["controller.h"] = code.header;
  out.files["controller.c"] = code.source;
  out.files["controller.m"] = code.octave;
  out.files["controller.json"] = io::controller_json(c, opt.precision, f.section_form).dump(2) + "\n";
  out.files["test_vectors.csv"] = io::test_vectors_csv(test_vectors(c), c.q);
  if (f.anf) {
    const GeneratedAnf anf = generate_anf_code(*f.anf, opt.precision);
    out.files["anf.h"] = anf.header;
    out.files["anf.c"] = anf.source;
    out.files["anf.json"] = io::anf_json(*f.anf, opt.precision).dump(2) + "\n";
    out.files["anf_vectors.csv"] = io::anf_vectors_csv(anf_vectors(*f.anf));
  }
  say(o, io::implementation_summary(f));
  emit(o, out);
  const bool ok = f.degradation.ok() && (!f.rounded || f.rounded_degradation.ok()) && (!f.search || f.search->found);
  return ok ? kOk : kRequirement;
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
