// The robustness condition of Section 3.2 (docs/dob.md): with the uncertainty in the
// input direction (single input, F parallel to B, as in the canonical form (20)) and
// rho = b / b_hat, the fast boundary-layer matrix A_sigma of (26)-(27) has the
// characteristic polynomial
//   P(lambda; rho) = rho Delta(lambda) - (rho - 1) D_tau(lambda),
//   D_tau(lambda) = tau^p D(lambda / tau) = lambda prod_k (lambda^2 + (tau omega_k)^2),
// (p = 3: (27)). P(.; 1) = Delta is Hurwitz, so rho = 1 is admissible; the admissible
// rho form open intervals whose ends are the rho > 0 at which a root crosses the
// imaginary axis. For p = 3 the interval is (28).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dob/design.h"

namespace rgeso::dob {

// (26): A_sigma for b / b_hat = rho, in the scaled coordinates sigma_i = tau^(i-1)
// delta_i (eigenvalues in lambda = tau s).
Matrix a_sigma(const HarmonicModel& h, double rho);

// P(lambda; rho) of the header, ascending powers of lambda.
Polynomial a_sigma_polynomial(const HarmonicModel& h, double rho);

// The admissible interval of b / b_hat that contains 1: (lo, hi), hi = +inf when every
// larger ratio is admissible; lo >= 0.
struct BRatioRange {
  double lo = 0.0;
  double hi = 0.0;
};

// From the crossings: rho = -D_tau(j nu) / E(j nu) at the nu > 0 where E = Delta -
// D_tau is imaginary on the imaginary axis (D_tau(j nu) is always imaginary).
BRatioRange b_ratio_range(const HarmonicModel& h);

// (28) for p = 3 in closed form: alpha_2 (rho alpha_1 - (rho - 1)(tau omega)^2) >
// alpha_0, solved for rho > 0.
BRatioRange routh_28(const HarmonicModel& h);

// Whether the analysis applies to `plant`: one input and F parallel to B (the
// uncertainty and the disturbance both enter through the input). Empty when it
// applies, otherwise the reason.
std::optional<std::string> b_ratio_not_applicable(const Plant& plant, double rank_tolerance);

}  // namespace rgeso::dob
