// Margins of two loops through the installed library (no CLI), each against an oracle:
//  - L = K / (s + 1)^3 (lti): the phase crosses -180 deg at w = sqrt(3), where
//    |L| = K / 8, so GM = 20 log10(8 / K); the gain crosses 1 at w_c = sqrt(K^(2/3) - 1)
//    with PM = 180 - 3 atan(w_c) deg.
//  - the VCM of the RGESO paper with its Table 4 RGESO design (observer): GM, PM and
//    t_m of Table 5, column w_o = 712.19 (to one unit in the last printed digit).
// Exit 0 when every number matches, 1 otherwise (printing both sides).
#include <cmath>
#include <cstdio>

#include "lti/frequency_response.h"
#include "observer/analysis.h"
#include "observer/loop.h"

namespace {

int failures = 0;

void check(const char* what, double got, double expected, double tol) {
  const bool ok = std::abs(got - expected) <= tol;
  std::printf("%-28s %.12g (expected %.12g, tolerance %g) %s\n", what, got, expected, tol, ok ? "ok" : "MISMATCH");
  if (!ok) ++failures;
}

}  // namespace

int main() {
  using namespace rgeso;

  const double K = 4.0;
  const Response L = [&](double w) { return K / std::pow(cplx(1.0, w), 3); };
  const Margins m = compute_margins(L, sample_adaptive(L, make_grid({{1.0, 0.0}})));
  if (!m.gain_margin_db || !m.phase_margin_deg) {
    std::printf("K/(s+1)^3: margins missing\n");
    return 1;
  }
  const double wc = std::sqrt(std::pow(K, 2.0 / 3.0) - 1.0);
  check("K/(s+1)^3 GM [dB]", *m.gain_margin_db, 20 * std::log10(8.0 / K), 1e-9);
  check("K/(s+1)^3 PM [deg]", *m.phase_margin_deg, 180.0 - 3 * std::atan(wc) * 180 / M_PI, 1e-9);

  LoopStructure s;
  const double b0 = 2.239e4;  // plant (58): b0 / (s^2 + 131.5 s + 84.9), gains of Section 6.2
  s.plant_num = Polynomial({b0});
  s.plant_den = Polynomial({84.9, 131.5, 1.0});
  s.b0 = b0;
  s.n = 2;
  s.q = 2;
  s.k = {20 * b0, 0.2 * b0};
  s.observer = ObserverType::rgeso;
  ObserverDesign d;  // Table 4, RGESO column
  d.omega_o = 712.19;
  d.resonances = {{200, 1.00e6, 2.21}, {400, 33.85, 0.23}, {600, 95.61, 0.36}};
  const LoopAnalysis a = analyse(ClosedLoop(s, d));
  if (!a.margins.gain_margin_db || !a.margins.phase_margin_deg || !a.margins.delay_margin_s || !a.poles.stable) {
    std::printf("VCM: margins missing or loop unstable\n");
    return 1;
  }
  check("VCM GM [dB] (Table 5)", *a.margins.gain_margin_db, -10.85, 0.01);
  check("VCM PM [deg] (Table 5)", *a.margins.phase_margin_deg, 81.21, 0.01);
  check("VCM t_m [ms] (Table 5)", *a.margins.delay_margin_s * 1e3, 0.2790, 0.0001);

  return failures == 0 ? 0 : 1;
}
