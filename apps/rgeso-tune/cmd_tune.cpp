// `rgeso-tune tune CONFIG` (and `rgeso-tune CONFIG`): solve (52), re-check, margins,
// robust check of the result (docs/tuning.md). Exit 0 only for a re-checked optimal
// design that is stable and robustly stable; 1 for an infeasible spec or a design that
// is not robust; 3 when the solvers failed (no design is reported then).
#include <cstdio>
#include <memory>
#include <unistd.h>

#include "app.h"
#include "commands.h"
#include "io/commands.h"

namespace rgeso::app {

io::TuneHooks terminal_hooks(const CommonOptions& o) {
  io::TuneHooks h;
  if (o.quiet || !::isatty(STDERR_FILENO)) return h;
  h.progress = [](const tuning::Progress& p) {
    std::fprintf(stderr, "\rglobal phase: %d/%d evaluations, best omega_o %.5g rad/s (violation %.3g dB)   ",
                 p.evaluations, p.budget, p.best_omega_o, p.best_violation_db);
    std::fflush(stderr);
  };
  h.tuned = [](const tuning::Result& r) {
    std::fprintf(stderr, "\rglobal phase done: %d evaluations in %.2f s%40s\n", r.global_evaluations,
                 r.global_seconds, "");
  };
  return h;
}

namespace {

int run_tune(const CommonOptions& o, const std::string& fs) {
  return emit_output(o, io::tune_output(load_config(o.config_path), o.config_path, fs, terminal_hooks(o)));
}

}  // namespace

Command tune_command() {
  auto setup = [](CLI::App& sub, const CommonOptions& common) -> Body {
    auto fs = std::make_shared<std::string>();
    sub.add_option("--fs", *fs,
                   "tune on the sampled-data loop at this sampling frequency (Hz), or auto: the lowest rate with a "
                   "design meeting the spec");
    return [fs, &common]() -> int {
      io::Origins flags;
      if (!fs->empty()) flags["implementation.sampling_frequency_hz"] = "--fs";
      return guarded([&] { return run_tune(common, *fs); }, flags);
    };
  };
  return {"tune", "solve the tuning problem (52), then margins and the robust check of the result", setup};
}

}  // namespace rgeso::app
