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
#include "io/commands.h"
#include "io/fields_json.h"
#include "io/implementation_config.h"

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
  ImplementationOptions opt = cfg.implementation;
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

int run_export(const CommonOptions& o, const ExportCli& cli) {
  io::Config cfg;
  const ImplementationOptions opt = options_of(o, cli, cfg);
  return emit_output(o, io::export_output(cfg, o.config_path, opt));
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
