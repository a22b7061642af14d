// libFuzzer target of the config loader and the commands' runs (issues 16 and 27): each
// input goes through run_input (fuzz_input.h): parse_config, and as its sections allow
// the margins analysis, the robust check, the bsf and dob designs, the export's run
// (discretisation, sampled-data analysis, generated code, no files) and a tune on a
// tight budget. A finding is a crash, a sanitizer report, an exception other than the
// library's own (bad input: ConfigError / InvalidArgument; numerical trouble:
// NumericalError) or a timeout. Built only with clang and -DRGESO_FUZZ=ON
// (tests/fuzz/CMakeLists.txt, preset `fuzz`); seeded with configs/ and tests/fuzz/corpus/;
// run time-boxed by .ci/run. The corpus is replayed through the same function by the
// ctest fuzz.replay of every build (fuzz_replay.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)rgeso::fuzz::run_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
