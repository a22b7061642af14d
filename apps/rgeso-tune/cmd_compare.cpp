// `rgeso-tune compare CONFIG`: GESO_1..4 of (62), bandwidths from (66), against the
// RGESO of the config's design (or, without one, the tuned design): Tables 4 and 6,
// the noise figures of G_n^u (Fig. 8), the G_r^y bandwidth (Fig. 7) and one SVG per
// response overlaying all five (Fig. 6: G_d^y). Exit 0 when every loop is stable and the
// RGESO meets its spec; 1 otherwise; 3 when the tuner failed.
// With --methods rgeso,geso,bsf,dob (docs/compare.md) the report key `comparison` is
// instead one method-neutral row per design (src/comparison), with both disturbance
// responses of every method and their overlay plots. The run is io::compare_output.
#include <memory>
#include <optional>

#include "app.h"
#include "commands.h"
#include "io/commands.h"

namespace rgeso::app {

Command compare_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto methods = std::make_shared<std::optional<std::string>>();
    sub.add_option("--methods", *methods,
                   "methods side by side, comma-separated: rgeso, geso, bsf, dob (default: GESO_1..4 against the RGESO)");
    return [methods, &common]() -> int {
      return guarded(
          [&] {
            return emit_output(common, io::compare_output(load_config(common.config_path), common.config_path,
                                                          *methods, terminal_hooks(common)));
          },
          {{"methods", "--methods"}});
    };
  };
  return {"compare", "GESO_1..4 of (62) against the RGESO (Tables 4, 6; Figs 6-8), or --methods side by side", setup};
}

}  // namespace rgeso::app
