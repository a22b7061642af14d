// Fixed work for instruction counting (docs/performance.md):
//   valgrind --tool=callgrind ./build/tests/count_margins
// computes the VCM margins 200 times; callgrind's "I refs" / 200 is the cost of one.
#include <cstdio>

#include "observer/analysis.h"
#include "vcm_fixture.h"

int main() {
  using namespace rgeso;
  const auto st = test::vcm_structure();
  const auto d = test::table4_design();
  double acc = 0.0;
  for (int i = 0; i < 200; ++i) {
    const ClosedLoop loop(st, d);
    const Margins m = loop_margins(loop);
    acc += *m.phase_margin_deg;
  }
  std::printf("mean phase margin %.6f deg\n", acc / 200);
  return 0;
}
