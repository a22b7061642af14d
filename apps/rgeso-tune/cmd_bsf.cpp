// `rgeso-tune bsf CONFIG`: Landau's band-stop-filter RST design with its Youla-Kucera
// form (docs/bsf.md) on the config's plant (ZOH at bsf.sampling_frequency_hz, or
// plant.discrete) and disturbances. Exit status: 0 when the closed loop is stable and
// the direct and YK designs agree; 1 when not; 2 bad input; 3 numerical failure.
#include <cmath>

#include "app.h"
#include "bsf/analysis.h"
#include "commands.h"
#include "io/bsf_config.h"
#include "io/bsf_report.h"
#include "io/plots.h"

namespace rgeso::app {

namespace {

// YK and direct are one unique minimal solution: they agree to rounding times the
// conditioning of the two Sylvester systems; more than this is reported as a failure.
constexpr double kAgreement = 1e-6;

int run_bsf(const CommonOptions& o) {
  const io::BsfSetup setup = io::parse_bsf_config(read_config_text(o.config_path));
  const bsf::Design d = io::design_of(setup);
  const bsf::Analysis a = bsf::analyse(d, d.direct);
  Outputs out;
  out.report = report_header(o, "bsf");
  out.report["bsf"] = io::bsf_json(d, a);
  const std::string title = (setup.name.empty() ? o.config_path : setup.name) + ": band-stop-filter design";
  out.markdown = io::bsf_markdown(title, d, a);
  out.files = io::bsf_plots(d, a);
  say(o, io::bsf_summary(d, a));
  emit(o, out);
  double scale = 0.0;
  for (const Polynomial* p : {&d.direct.r, &d.direct.s})
    for (double c : p->coefficients()) scale = std::max(scale, std::abs(c));
  const bool agree = d.yk_direct_difference <= kAgreement * scale;
  return a.poles.stable && agree ? kOk : kRequirement;
}

}  // namespace

Command bsf_command() {
  return simple_command("bsf", "Landau's band-stop-filter RST design with the Youla-Kucera parametrisation", &run_bsf);
}

}  // namespace rgeso::app
