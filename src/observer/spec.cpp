#include "observer/spec.h"

#include <cmath>

#include "algebra/errors.h"

namespace rgeso {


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
  if (robust_ranges && robust_variation)
    throw InvalidArgument("spec.robust_variation", "is either a fraction or \"ranges\", not both");
}

std::vector<double> design_frequencies(const std::vector<Disturbance>& d, DesignFrequencies which) {
  std::vector<double> w;
  w.reserve(d.size());
  for (const auto& x : d) w.push_back(which == DesignFrequencies::nominal ? x.frequency : x.max);
  return w;
}

namespace {
constexpr bool kAtFrequency[] = {
#define RGESO_CONSTRAINT_KIND_AT(kind, at_frequency) at_frequency,
    RGESO_CONSTRAINT_KINDS(RGESO_CONSTRAINT_KIND_AT)
#undef RGESO_CONSTRAINT_KIND_AT
};

double db(cplx g) { return 20.0 * std::log10(std::abs(g)); }

// A constraint value <= limit (at_least false) or value >= limit (at_least true): satisfied
// and active within kConstraintToleranceDb (dB) or kConstraintToleranceRel relative.
ConstraintValue bound(ConstraintKind kind, int index, double freq, double value, double limit, bool in_db,
                      bool at_least = false) {
  ConstraintValue c;
  c.kind = kind;
  c.index = index;
  c.frequency = freq;
  c.value = value;
  c.limit = limit;
  c.in_db = in_db;
  // Relative to the limit with a floor of 1 in the limit's unit, except for the delay
  // margin, whose limits (seconds) are far below 1: a floor would accept a delay margin
  // 0.3 % short of a 0.35 ms goal.
  const double scale = kind == ConstraintKind::delay_margin ? std::abs(limit) : std::max(1.0, std::abs(limit));
  const double tol = in_db ? kConstraintToleranceDb : kConstraintToleranceRel * scale;
  c.violation = std::max(0.0, at_least ? limit - value : value - limit);
  c.satisfied = at_least ? value >= limit - tol : value <= limit + tol;
  c.active = std::abs(value - limit) <= tol;
  return c;
}
}  // namespace

bool at_frequency(ConstraintKind k) { return kAtFrequency[static_cast<std::size_t>(k)]; }

ConstraintKind constraint_kind_from_string(const std::string& name) {
  return enum_value(kConstraintKindNames, name, "constraint");
}

std::vector<ConstraintValue> evaluate_constraints(const ClosedLoop& loop, const LoopAnalysis& a, const Spec& spec,
                                                  const std::vector<double>& design_freqs) {
  using K = ConstraintKind;
  std::vector<ConstraintValue> out;
  for (std::size_t i = 0; i < spec.attenuation_db.size(); ++i)
    out.push_back(bound(K::attenuation, static_cast<int>(i), design_freqs[i], db(loop.gdy(design_freqs[i])), spec.attenuation_db[i], true));
  for (std::size_t i = 0; i < spec.band_db.size(); ++i) {
    const double lo = design_freqs[i] * (1.0 - spec.band_fraction[i]), hi = design_freqs[i] * (1.0 + spec.band_fraction[i]);
    out.push_back(bound(K::band_low, static_cast<int>(i), lo, db(loop.gdy(lo)), spec.band_db[i], true));
    out.push_back(bound(K::band_high, static_cast<int>(i), hi, db(loop.gdy(hi)), spec.band_db[i], true));
  }
  if (spec.hinf_db)
    out.push_back(bound(K::hinf, -1, a.gdy_peak.frequency, 20.0 * std::log10(a.gdy_peak.gain), *spec.hinf_db, true));
  out.push_back(bound(K::omega_min, -1, 0.0, loop.design().omega_o, spec.omega_min, false, /*at_least=*/true));
  // Stable means every pole strictly inside (closed_loop_poles' tolerance), not only an
  // abscissa at the limit: no tolerance on the satisfied side.
  ConstraintValue st = bound(K::stability, -1, 0.0, a.poles.spectral_abscissa,
                             spec.stability_margin > 0 ? -spec.stability_margin : 0.0, false);
  st.satisfied = a.poles.stable && a.poles.spectral_abscissa <= -spec.stability_margin;
  out.push_back(st);
  for (auto& c : margin_constraints(a, spec)) out.push_back(c);
  return out;
}

std::vector<ConstraintValue> margin_constraints(const LoopAnalysis& a, const Spec& spec) {
  using K = ConstraintKind;
  std::vector<ConstraintValue> out;
  const Margins& m = a.margins;
  // No crossing of the kind: the margin is infinite and the goal holds.
  if (spec.phase_margin_min_deg) {
    double v = INFINITY, w = 0.0;
    for (const auto& c : m.gain_crossings)
      if (c.phase_margin_deg < v) {
        v = c.phase_margin_deg;
        w = c.frequency;
      }
    out.push_back(bound(K::phase_margin, -1, w, v, *spec.phase_margin_min_deg, false, true));
  }
  if (spec.gain_margin_min_db) {
    double v = INFINITY, w = 0.0;
    for (const auto& c : m.phase_crossings)
      if (std::abs(c.gain_margin_db) < v) {
        v = std::abs(c.gain_margin_db);
        w = c.frequency;
      }
    out.push_back(bound(K::gain_margin, -1, w, v, *spec.gain_margin_min_db, false, true));
  }
  if (spec.modulus_margin_min)
    out.push_back(bound(K::modulus_margin, -1, a.sensitivity_peak.frequency, 1.0 / a.sensitivity_peak.gain,
                        *spec.modulus_margin_min, false, true));
  if (spec.delay_margin_min_s) {
    double v = INFINITY, w = 0.0;
    for (const auto& c : m.gain_crossings) {
      double pm = std::fmod(c.phase_margin_deg, 360.0);
      if (pm < 0) pm += 360.0;
      const double dm = pm * 3.14159265358979323846 / 180.0 / c.frequency;
      if (dm < v) {
        v = dm;
        w = c.frequency;
      }
    }
    out.push_back(bound(K::delay_margin, -1, w, v, *spec.delay_margin_min_s, false, true));
  }
  if (spec.disk_margin_min)
    out.push_back(bound(K::disk_margin, -1, a.disk_margin.frequency, a.disk_margin.alpha, *spec.disk_margin_min, false,
                        true));
  return out;
}

ConstraintValue robust_constraint(bool certified, double critical_frequency) {
  ConstraintValue c = bound(ConstraintKind::robust, -1, critical_frequency, certified ? 1.0 : 0.0, 1.0, false, true);
  c.active = false;
  return c;
}

ConstraintValue constraint_bound(ConstraintKind kind, int index, double frequency, double value, double limit,
                                 bool in_db, bool at_least) {
  return bound(kind, index, frequency, value, limit, in_db, at_least);
}

bool all_satisfied(const std::vector<ConstraintValue>& c) {
  for (const auto& x : c)
    if (!x.satisfied) return false;
  return true;
}

}  // namespace rgeso
