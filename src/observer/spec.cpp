#include "observer/spec.h"

#include <cmath>

#include "algebra/errors.h"

namespace rgeso {

std::string to_string(DesignFrequencies d) { return d == DesignFrequencies::nominal ? "nominal" : "max"; }

void Spec::validate(std::size_t n) const {
  check_fields(*this, "spec");
  for (const auto& [v, key] : {std::pair{&attenuation_db, "attenuation_db"}, {&band_db, "band_db"}, {&band_fraction, "band_fraction"}})
    if (!v->empty() && v->size() != n)
      throw InvalidArgument(std::string("spec.") + key, "needs one value per disturbance (" + std::to_string(n) +
                                                            "), got " + std::to_string(v->size()));
  if (band_db.empty() != band_fraction.empty())
    throw InvalidArgument(band_db.empty() ? "spec.band_db" : "spec.band_fraction",
                          "band_db and band_fraction go together (both or neither)");
  if (!(zeta_max > zeta_min)) throw InvalidArgument("spec.zeta_max", "must be greater than zeta_min, got " + format_value(zeta_max));
}

std::vector<double> design_frequencies(const std::vector<Disturbance>& d, DesignFrequencies which) {
  std::vector<double> w;
  for (const auto& x : d) w.push_back(which == DesignFrequencies::nominal ? x.frequency : x.max);
  return w;
}

namespace {
double db(cplx g) { return 20.0 * std::log10(std::abs(g)); }

ConstraintValue upper(std::string name, int index, double freq, double value, double limit, bool in_db) {
  ConstraintValue c;
  c.name = std::move(name);
  c.index = index;
  c.frequency = freq;
  c.value = value;
  c.limit = limit;
  c.in_db = in_db;
  const double tol = in_db ? kConstraintToleranceDb : kConstraintToleranceRel * std::max(1.0, std::abs(limit));
  c.violation = std::max(0.0, value - limit);
  c.satisfied = value <= limit + tol;
  c.active = std::abs(value - limit) <= tol;
  return c;
}
}  // namespace

std::vector<ConstraintValue> evaluate_constraints(const ClosedLoop& loop, const LoopAnalysis& a, const Spec& spec,
                                                  const std::vector<double>& w) {
  std::vector<ConstraintValue> out;
  for (std::size_t i = 0; i < spec.attenuation_db.size(); ++i)
    out.push_back(upper("attenuation", static_cast<int>(i), w[i], db(loop.gdy(w[i])), spec.attenuation_db[i], true));
  for (std::size_t i = 0; i < spec.band_db.size(); ++i) {
    const double lo = w[i] * (1.0 - spec.band_fraction[i]), hi = w[i] * (1.0 + spec.band_fraction[i]);
    out.push_back(upper("band_low", static_cast<int>(i), lo, db(loop.gdy(lo)), spec.band_db[i], true));
    out.push_back(upper("band_high", static_cast<int>(i), hi, db(loop.gdy(hi)), spec.band_db[i], true));
  }
  if (spec.hinf_db)
    out.push_back(upper("hinf", -1, a.gdy_peak.frequency, 20.0 * std::log10(a.gdy_peak.gain), *spec.hinf_db, true));
  {
    // w_o >= w_l, written as -w_o <= -w_l for the common "upper" logic.
    ConstraintValue c = upper("omega_min", -1, 0.0, loop.design().omega_o, spec.omega_min, false);
    const double tol = kConstraintToleranceRel * std::max(1.0, spec.omega_min);
    c.violation = std::max(0.0, spec.omega_min - c.value);
    c.satisfied = c.value >= spec.omega_min - tol;
    c.active = std::abs(c.value - spec.omega_min) <= tol;
    out.push_back(c);
  }
  {
    ConstraintValue c = upper("stability", -1, 0.0, a.poles.spectral_abscissa, spec.stability_margin > 0 ? -spec.stability_margin : 0.0, false);
    c.satisfied = a.poles.stable && a.poles.spectral_abscissa <= -spec.stability_margin;
    out.push_back(c);
  }
  return out;
}

bool all_satisfied(const std::vector<ConstraintValue>& c) {
  for (const auto& x : c)
    if (!x.satisfied) return false;
  return true;
}

}  // namespace rgeso
