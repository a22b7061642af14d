// libFuzzer target of the config loader and the analysis entry points (issue 16):
// parse_config (the text's limits, the supported ranges, every section present) and,
// for a config that parses with a design, the margins analysis, the constraints of its
// spec and, for an RGESO design with disturbances, the robust check of the config's
// ranges on a tight budget. A finding is a crash, a sanitizer report, an exception other
// than the library's own (bad input: ConfigError / InvalidArgument; numerical trouble:
// NumericalError) or a timeout. Each input stays fast: the supported ranges bound N and
// the plant order before any numerics, and the robust check runs on one thread with a
// few box splits, no certified variation, no witness search and a 1 s wall-time cap.
// Built only with clang and -DRGESO_FUZZ=ON (tests/fuzz/CMakeLists.txt, preset `fuzz`);
// seeded with configs/ and tests/fuzz/corpus/ (malformed configs); run time-boxed by
// .ci/run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "algebra/errors.h"
#include "io/config.h"
#include "io/robust_config.h"
#include "observer/analysis.h"
#include "robust/robust_check.h"

namespace {

// The robust check's options on a budget that keeps one input well under a second.
rgeso::robust::RobustOptions tight_budget(rgeso::robust::RobustOptions o) {
  o.points_per_decade = std::min(o.points_per_decade, 10);
  o.max_box_splits = std::min(o.max_box_splits, 20);
  o.max_tests = std::min(o.max_tests, 400);
  o.max_box_depth = std::min(o.max_box_depth, 6);
  o.random_members = std::min(o.random_members, 4);
  o.certify_variation = false;
  o.witness_search = false;
  o.jobs = 1;
  o.max_seconds = 1.0;
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rgeso;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::Config cfg = io::parse_config(text);
    if (!cfg.design) return 0;
    const ClosedLoop loop = cfg.closed_loop_of_design();
    const LoopAnalysis a = analyse(loop);
    if (cfg.spec) (void)evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
    if (cfg.loop.observer == ObserverType::rgeso && !cfg.disturbances.empty()) {
      const workflow::RobustRunOptions s = io::parse_robust_options(cfg.robust);
      (void)robust::check_family(loop, cfg.disturbances, tight_budget(s.options));
    }
  } catch (const io::ConfigError&) {
  } catch (const InvalidArgument&) {
  } catch (const NumericalError&) {
  }
  return 0;
}
