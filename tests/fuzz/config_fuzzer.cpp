// libFuzzer target of the config loader and the analysis entry points (issue 16):
// parse_config (every section validated) and, for a config that parses with a design,
// the margins analysis, the constraints of its spec and the robust check's ranges. A
// finding is a crash, a sanitizer report, an exception other than the library's own
// (bad input: ConfigError / InvalidArgument; numerical trouble: NumericalError) or a
// timeout. Built only with clang and -DRGESO_FUZZ=ON (tests/fuzz/CMakeLists.txt); seeded
// with configs/ and tests/fuzz/corpus/ (malformed configs); run time-boxed by .ci/run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "algebra/errors.h"
#include "io/config.h"
#include "observer/analysis.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rgeso;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::Config cfg = io::parse_config(text);
    if (!cfg.design) return 0;
    const ClosedLoop loop = cfg.closed_loop_of_design();
    const LoopAnalysis a = analyse(loop);
    if (cfg.spec) (void)evaluate_constraints(loop, a, *cfg.spec, cfg.resonance_frequencies());
  } catch (const io::ConfigError&) {
  } catch (const InvalidArgument&) {
  } catch (const NumericalError&) {
  }
  return 0;
}
