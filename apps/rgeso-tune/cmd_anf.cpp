// `rgeso-tune anf CONFIG`: the adaptive-notch-filter Monte Carlo of Section 6.1
// (Tables 2 and 3) with the parameters of the config's "anf" section (docs/anf.md).
// Exit status: 0 when it ran and every supervised run converged; 1 when a supervised
// Table 2 case has a run that did not converge (estimation/requirement.h); 2 bad
// input; 3 numerical/internal failure.
#include "app.h"
#include "commands.h"
#include "estimation/requirement.h"
#include "io/anf_report.h"

namespace rgeso::app {

namespace {

int run_anf(const CommonOptions& o) {
  const io::Config cfg = load_config(o.config_path);
  const estimation::CampaignOptions options = cfg.anf_options();
  const estimation::CampaignResult result = estimation::run_campaign(options);
  Outputs out;
  out.report = report_header(o, "anf");
  out.report["anf"] = io::anf_json(options, result);
  out.markdown = io::anf_markdown(report_title(cfg, o, "adaptive notch filters"), options, result);
  out.files = io::anf_files(result);
  say(o, io::anf_summary(result));
  emit(o, out);
  return estimation::anf_requirement_met(result) ? kOk : kRequirement;
}

}  // namespace

Command anf_command() {
  return simple_command("anf", "adaptive notch filter Monte Carlo (Tables 2, 3)", &run_anf);
}

}  // namespace rgeso::app
