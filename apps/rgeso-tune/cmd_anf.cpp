// `rgeso-tune anf CONFIG`: the adaptive-notch-filter Monte Carlo of Section 6.1
// (Tables 2 and 3) with the parameters of the config's "anf" section (docs/anf.md).
// Exit status: 0 when it ran and every supervised run converged; 1 when a supervised
// Table 2 case has a run that did not converge (the paper claims the supervision (46)
// makes every run converge); 2 bad input; 3 numerical/internal failure.
#include "app.h"
#include "commands.h"
#include "io/anf_config.h"
#include "io/anf_report.h"
#include "io/report.h"

namespace rgeso::app {

int run_anf(const CommonOptions& o);

int run_anf(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  const estimation::CampaignOptions options = io::parse_anf_options(cfg.anf, cfg.disturbances);
  const estimation::CampaignResult result = estimation::run_campaign(options);
  Outputs out;
  out.report["tool"] = io::tool_json();
  out.report["command"] = "anf";
  out.report["config"] = o.config_path;
  out.report["anf"] = io::anf_json(options, result);
  const std::string title = (cfg.name.empty() ? o.config_path : cfg.name) + ": adaptive notch filters";
  out.markdown = io::anf_markdown(title, options, result);
  out.files = io::anf_files(options, result);
  say(o, io::anf_summary(result));
  emit(o, out);
  return io::anf_requirement_met(result) ? kOk : kRequirement;
}

void register_anf(CLI::App& app, CommonOptions& common, int& rc) {
  auto* sub = app.add_subcommand("anf", "adaptive notch filter Monte Carlo (Tables 2, 3)");
  add_common_options(sub, common);
  sub->callback([&common, &rc] { rc = guarded([&] { return run_anf(common); }); });
}

}  // namespace rgeso::app
