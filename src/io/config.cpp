#include "io/config.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "algebra/errors.h"
#include "io/anf_config.h"
#include "io/bsf_config.h"
#include "io/dob_config.h"
#include "io/implementation_config.h"
#include "io/table_config.h"
#include "io/fields_json.h"
#include "io/tuning_config.h"
#include "simulation/simulate.h"

namespace rgeso::io {

namespace {

Polynomial read_poly(const std::vector<double>& c, const std::string& ptr) {
  if (c[0] == 0.0) throw ConfigError(child_pointer(ptr, std::size_t{0}), "leading coefficient must be non-zero");
  return Polynomial::from_descending(c);
}

using R = SupportedRanges;

// "must be in [lo, hi] unit (the supported range of what, docs/config.md), got x".
void check_range(double x, double lo, double hi, const std::string& ptr, const char* what, const char* unit = "") {
  if (x >= lo && x <= hi) return;
  throw ConfigError(ptr, std::string("must be in [") + format_value(lo) + ", " + format_value(hi) + "]" + unit +
                             " (the supported range of " + what + ", docs/config.md), got " + format_value(x));
}

void check_magnitude(double x, double hi, const std::string& ptr, const char* what) {
  if (std::abs(x) <= hi) return;
  throw ConfigError(ptr, "must have a magnitude of at most " + format_value(hi) + " (the supported range of " + what +
                             ", docs/config.md), got " + format_value(x));
}

void check_list(const std::vector<double>& v, const std::string& ptr, double lo, double hi, const char* what,
                const char* unit) {
  for (std::size_t i = 0; i < v.size(); ++i) check_range(v[i], lo, hi, child_pointer(ptr, i), what, unit);
}

// The supported ranges, on the config as written, before anything is computed from it.
void check_supported_ranges(const ConfigForm& f) {
  const int order = static_cast<int>(f.plant.den.size()) - 1;
  if (order > R::plant_order_max)
    throw ConfigError("/plant/den", "has " + std::to_string(f.plant.den.size()) + " coefficients: plant order " +
                                        std::to_string(order) + " exceeds the supported maximum of " +
                                        std::to_string(R::plant_order_max) + " (docs/config.md)");
  for (const auto& [v, key] : {std::pair{&f.plant.num, "/plant/num"}, {&f.plant.den, "/plant/den"}})
    for (std::size_t i = 0; i < v->size(); ++i)
      check_magnitude((*v)[i], R::coefficient_max, child_pointer(key, i), "plant coefficients");
  if (f.b0 != 0.0) {
    check_magnitude(f.b0, R::coefficient_max, "/b0", "b0");
    if (std::abs(f.b0) < 1.0 / R::coefficient_max)
      throw ConfigError("/b0", "must have a magnitude of at least " + format_value(1.0 / R::coefficient_max) +
                                   " (the supported range of b0, docs/config.md), got " + format_value(f.b0));
  }
  if (f.controller.gains)
    for (std::size_t i = 0; i < f.controller.gains->size(); ++i)
      check_magnitude((*f.controller.gains)[i], R::gain_max, child_pointer("/controller/gains", i), "controller gains");
  if (f.controller.gains && !f.controller.gains->empty()) {
    // The poles of (19)'s law, s^n + k_n s^(n-1) + ... + k_1: as fast at most as the
    // fastest supported frequency (a bandwidth of (47) is bound the same way).
    std::vector<double> c = *f.controller.gains;  // ascending: k_1, ..., k_n, 1
    c.push_back(1.0);
    std::vector<cplx> poles;
    try {
      poles = Polynomial(c).roots();
    } catch (const NumericalError&) {
      throw ConfigError("/controller/gains", "the poles of s^n + k_n s^(n-1) + ... + k_1 cannot be computed: the gains are "
                                             "outside the supported range (controller poles of magnitude at most " +
                                                 format_value(R::frequency_max) + " rad/s, docs/config.md)");
    }
    for (const cplx& r : poles)
      if (!(std::abs(r) <= R::frequency_max))
        throw ConfigError("/controller/gains", "put a pole of s^n + k_n s^(n-1) + ... + k_1 at s = " + format_value(r.real()) +
                                                   (r.imag() < 0 ? " - " : " + ") + format_value(std::abs(r.imag())) +
                                                   "j, of magnitude " + format_value(std::abs(r)) +
                                                   " rad/s: the supported magnitudes of the controller's poles are at most " +
                                                   format_value(R::frequency_max) + " rad/s (docs/config.md)");
  }
  const std::vector<double>& num = f.plant.num;
  const std::vector<double>& den = f.plant.den;
  if (f.b0 != 0.0 && !num.empty() && !den.empty() && num[0] != 0.0 && den[0] != 0.0 &&
      den.size() == num.size() + static_cast<std::size_t>(f.relative_order)) {
    // The plant's gain at high frequency, what b0 models (y^(n) = b0 u + ...).
    const double ratio = num[0] / den[0] / f.b0;
    if (!(std::abs(ratio) >= 1.0 / R::b0_mismatch_max && std::abs(ratio) <= R::b0_mismatch_max))
      throw ConfigError("/b0", "is " + format_value(f.b0) + " against the plant's high-frequency gain num[0] / den[0] = " +
                                   format_value(num[0] / den[0]) + " (ratio " + format_value(ratio) +
                                   "): the supported ratio has a magnitude in [" + format_value(1.0 / R::b0_mismatch_max) +
                                   ", " + format_value(R::b0_mismatch_max) + "] (docs/config.md)");
  }
  if (f.controller.bandwidth)
    check_range(*f.controller.bandwidth, R::frequency_min, R::frequency_max, "/controller/bandwidth", "frequencies", " rad/s");
  if (f.controller.damping)
    check_range(*f.controller.damping, 0.0, R::damping_max, "/controller/damping", "the damping");
  if (f.disturbances.size() > static_cast<std::size_t>(R::disturbances_max))
    throw ConfigError("/disturbances", "has " + std::to_string(f.disturbances.size()) +
                                           " entries, more than the supported maximum of " +
                                           std::to_string(R::disturbances_max) + " (docs/config.md)");
  for (std::size_t i = 0; i < f.disturbances.size(); ++i) {
    const Disturbance& d = f.disturbances[i];
    const std::string p = child_pointer("/disturbances", i);
    check_range(d.frequency, R::frequency_min, R::frequency_max, p + "/frequency", "frequencies", " rad/s");
    if (d.min != 0.0) check_range(d.min, R::frequency_min, R::frequency_max, p + "/min", "frequencies", " rad/s");
    if (d.max != 0.0) check_range(d.max, R::frequency_min, R::frequency_max, p + "/max", "frequencies", " rad/s");
  }
  if (f.spec) {
    check_range(f.spec->omega_min, R::frequency_min, R::frequency_max, "/spec/omega_min", "frequencies", " rad/s");
    check_range(f.spec->zeta_min, R::zeta_min, R::zeta_max, "/spec/zeta_min", "zeta", " rad/s");
    check_range(f.spec->zeta_max, R::zeta_min, R::zeta_max, "/spec/zeta_max", "zeta", " rad/s");
  }
  if (f.design) {
    check_range(f.design->omega_o, R::frequency_min, R::frequency_max, "/design/omega_o", "frequencies", " rad/s");
    check_list(f.design->zeta_n, "/design/zeta_n", R::zeta_min, R::zeta_max, "zeta", " rad/s");
    check_list(f.design->zeta_d, "/design/zeta_d", R::zeta_min, R::zeta_max, "zeta", " rad/s");
  }
}

// The roots of the plant: poles and zeros within the frequencies the numerics support
// (s = 0 aside: integrators and differentiators are fine), and no pole on the imaginary
// axis away from s = 0 (s^2 + w^2 in den makes the loop's frequency response infinite at
// w: the margins would need a Nyquist indentation there).
void check_plant_roots(const Polynomial& num, const Polynomial& den) {
  for (const auto& [p, ptr, what] : {std::tuple{&num, "/plant/num", "zero"}, {&den, "/plant/den", "pole"}}) {
    // Roots at s = 0 are the trailing zero coefficients: divided out exactly first.
    const std::vector<double>& c = p->coefficients();
    std::size_t zeros = 0;
    while (zeros + 1 < c.size() && c[zeros] == 0.0) ++zeros;
    const Polynomial rest(std::vector<double>(c.begin() + static_cast<std::ptrdiff_t>(zeros), c.end()));
    for (const cplx& r : rest.roots()) {
      const double a = std::abs(r);
      if (a >= R::root_min && a <= R::root_max) continue;
      throw ConfigError(ptr, std::string("has a ") + what + " at s = " + format_value(r.real()) + (r.imag() < 0 ? " - " : " + ") +
                                 format_value(std::abs(r.imag())) + "j, of magnitude " + format_value(a) +
                                 " rad/s: the supported magnitudes of the plant's poles and zeros are 0 and [" +
                                 format_value(R::root_min) + ", " + format_value(R::root_max) + "] rad/s (docs/config.md)");
    }
  }
  for (const cplx& r : den.roots()) {
    const double w = std::abs(r.imag());
    if (!(w > 0.0) || std::abs(r.real()) > 1e-9 * std::abs(r)) continue;
    double scale = 0.0, wk = 1.0;
    for (double c : den.coefficients()) {
      scale += std::abs(c) * wk;
      wk *= w;
    }
    if (std::abs(den.at_jw(w)) > 1e-10 * scale) continue;  // only near the axis, not on it
    throw ConfigError("/plant/den", "has roots on the imaginary axis at s = +-j" + format_value(w) +
                                        " rad/s (an undamped mode): the loop's frequency response is infinite there, so "
                                        "margins and peaks are not defined; rgeso-tune supports plants whose poles off "
                                        "s = 0 have a non-zero real part (give the mode some damping)");
  }
}

// plant, b0, relative_order, measured_derivatives.
void build_plant(const ConfigForm& f, LoopStructure& loop) {
  loop.plant_num = read_poly(f.plant.num, "/plant/num");
  loop.plant_den = read_poly(f.plant.den, "/plant/den");
  if (loop.plant_num.degree() > loop.plant_den.degree())
    throw ConfigError("/plant", "improper plant: degree of num (" + std::to_string(loop.plant_num.degree()) +
                                    ") exceeds degree of den (" + std::to_string(loop.plant_den.degree()) + ")");
  loop.b0 = f.b0;
  if (loop.b0 == 0.0) throw ConfigError("/b0", "must be non-zero");
  loop.n = f.relative_order;
  const int n = loop.n, q = f.measured_derivatives;
  if (q < 1 || q > n)
    throw ConfigError("/measured_derivatives", "must satisfy 1 <= q <= relative_order (" + std::to_string(n) + "), got " +
                                                   std::to_string(q));
  loop.q = q;
}

// controller: gains, or bandwidth (+ damping) by (47).
void build_controller(const ControllerForm& k, LoopStructure& loop) {
  const int n = loop.n;
  loop.reference = k.reference;
  loop.feedback = k.state_feedback;
  if (k.gains && (k.bandwidth || k.damping))
    throw ConfigError("/controller", "give either gains or bandwidth (+ damping), not both");
  if (k.gains) {
    loop.k = *k.gains;
    if (static_cast<int>(loop.k.size()) != n)
      throw ConfigError("/controller/gains", "needs relative_order = " + std::to_string(n) + " gains (k_1..k_n), got " +
                                                 std::to_string(loop.k.size()));
  } else if (k.bandwidth) {
    if (!k.damping && n == 2) throw ConfigError("/controller/damping", "required with bandwidth when relative_order = 2");
    if (k.damping && n != 2)
      throw ConfigError("/controller/damping", "only used when relative_order = 2 (other orders place every pole at -bandwidth)");
    loop.k = controller_gains_from_bandwidth(n, *k.bandwidth, k.damping.value_or(1.0));
  } else {
    throw ConfigError("/controller", "needs gains or bandwidth");
  }
}

void build_observer(const ObserverForm& o, LoopStructure& loop) {
  const int n = loop.n, q = loop.q;
  loop.observer = o.type;
  if (o.plant_states < n - q || o.plant_states > n)
    throw ConfigError("/observer/plant_states", "must satisfy n - q <= n_o <= n (" + std::to_string(n - q) +
                                                    " <= n_o <= " + std::to_string(n) + "), got " +
                                                    std::to_string(o.plant_states));
  loop.n_o = o.plant_states;
  loop.m = o.disturbance_states;
}

}  // namespace

std::vector<Disturbance> disturbance_ranges(std::vector<Disturbance> given) {
  for (std::size_t i = 0; i < given.size(); ++i) {
    Disturbance& x = given[i];
    const std::string p = child_pointer("/disturbances", i);
    if (x.min == 0.0) x.min = x.frequency;
    if (x.max == 0.0) x.max = x.frequency;
    if (x.min > x.frequency) throw ConfigError(p + "/min", "must satisfy min <= frequency <= max (min > frequency)");
    if (x.max < x.frequency) throw ConfigError(p + "/max", "must satisfy min <= frequency <= max (max < frequency)");
  }
  return given;
}

namespace {

std::vector<Disturbance> build_disturbances(const ConfigForm& f) {
  std::vector<Disturbance> out = disturbance_ranges(f.disturbances);
  if (f.observer.type == ObserverType::rgeso && out.empty())
    throw ConfigError("/disturbances", "an rgeso observer needs at least one disturbance");
  return out;
}

// Per-disturbance lists: a number applies to every disturbance, a list needs N values.
Spec build_spec(const Spec& given, const std::set<std::string>& scalars, std::size_t n) {
  Spec spec = given;
  for (auto& [v, key] : {std::pair{&spec.attenuation_db, "attenuation_db"}, {&spec.band_db, "band_db"},
                         {&spec.band_fraction, "band_fraction"}}) {
    if (v->empty()) continue;
    const std::string p = child_pointer("/spec", key);
    if (n == 0) throw ConfigError(p, "needs disturbances to apply to");
    if (scalars.count(p)) *v = std::vector<double>(n, v->front());
    if (v->size() != n)
      throw ConfigError(p, "needs one value per disturbance (" + std::to_string(n) + "), got " + std::to_string(v->size()));
  }
  if (!spec.band_db.empty() && spec.band_fraction.empty())
    throw ConfigError("/spec/band_fraction", "required when band_db is given");
  if (spec.band_db.empty() && !spec.band_fraction.empty())
    throw ConfigError("/spec/band_db", "required when band_fraction is given");
  if (!(spec.zeta_max > spec.zeta_min)) throw ConfigError("/spec/zeta_max", "must be greater than zeta_min");
  return spec;
}

// rgeso: zeta_n, zeta_d with one value per disturbance; geso: omega_o only.
DesignInput build_design(const DesignInput& d, ObserverType type, std::size_t n) {
  for (const auto& [v, key] : {std::pair{&d.zeta_n, "zeta_n"}, {&d.zeta_d, "zeta_d"}}) {
    const std::string p = child_pointer("/design", key);
    if (type == ObserverType::geso) {
      if (!v->empty()) throw ConfigError(p, "a geso design gives omega_o only");
    } else if (v->empty()) {
      throw missing_key(p);
    } else if (v->size() != n) {
      throw ConfigError(p, "needs one value per disturbance (" + std::to_string(n) + "), got " + std::to_string(v->size()));
    }
  }
  return d;
}

// spec.robust_variation is a fraction (declared in Spec::visit) or the string "ranges":
// the string is taken out of the tree before the declared fields are read.
bool take_robust_ranges(json& root) {
  if (!root.is_object() || !root.contains("spec") || !root["spec"].is_object()) return false;
  json& spec = root["spec"];
  if (!spec.contains("robust_variation") || !spec["robust_variation"].is_string()) return false;
  const std::string v = spec["robust_variation"].get<std::string>();
  if (v != "ranges")
    throw ConfigError("/spec/robust_variation", "must be a fraction in (0, 1) or the string \"ranges\", got \"" + v + "\"");
  spec.erase("robust_variation");
  return true;
}

// Goals the config's loop cannot be checked against: the robust goal needs resonances
// to vary (robust-check certifies the rgeso family), and the modulus and disk limits
// above 1 and 2 need an L that is not strictly proper (|1 + L| -> 1, |S - 1/2| -> 1/2).
void check_goals(const Spec& spec, const LoopStructure& loop) {
  if (spec.has_robust_goal() && loop.observer != ObserverType::rgeso)
    throw ConfigError("/spec/robust_variation",
                      "needs an rgeso observer: robust-check certifies the family of resonance frequencies, a geso has none");
}

// The config's design against closed_loop_pole_max (its closed-loop poles) and
// controller_root_max (the poles and zeros of its controller C_F). Named at
// relative_order when the model's relative order exceeds the plant's relative degree
// (the cause of such roots), else at design.omega_o.
void check_closed_loop_speed(const Config& c) {
  if (!c.design) return;
  const ClosedLoop loop = c.closed_loop_of_design();
  const double poles = largest_root_lower_bound(loop.characteristic_polynomial());
  const double ctrl = std::max(largest_root_lower_bound(loop.controller_numerator()),
                               largest_root_lower_bound(loop.controller_denominator()));
  if (poles <= R::closed_loop_pole_max && ctrl <= R::controller_root_max) return;
  const bool fast_pole = poles > R::closed_loop_pole_max;
  const std::string what = fast_pole ? "the closed loop of the design has a pole of magnitude at least " +
                                           format_value(poles) + " rad/s (a lower bound from its characteristic polynomial)"
                                     : "the controller of the design has a pole or zero of magnitude at least " +
                                           format_value(ctrl) + " rad/s (a lower bound from its polynomials)";
  const std::string rule = what + ", beyond the supported " +
                           format_value(fast_pole ? R::closed_loop_pole_max : R::controller_root_max) +
                           " rad/s (docs/config.md)";
  const int r = c.loop.plant_den.degree() - c.loop.plant_num.degree();
  if (c.loop.n > r)
    throw ConfigError("/relative_order", "is " + std::to_string(c.loop.n) + ", above the plant's relative degree " +
                                             std::to_string(r) + ": " + rule);
  throw ConfigError("/design/omega_o", "is " + format_value(c.design->omega_o) + ": " + rule);
}

}  // namespace

double largest_root_lower_bound(const Polynomial& p) {
  const int n = p.degree();
  double best = 0.0, log_binom = 0.0;  // log C(n, k)
  for (int k = 1; k <= n; ++k) {
    log_binom += std::log(static_cast<double>(n - k + 1)) - std::log(static_cast<double>(k));
    const double c = p[n - k], lead = p.leading();
    if (!std::isfinite(c) || !std::isfinite(lead)) return INFINITY;
    if (c == 0.0) continue;
    best = std::max(best, std::exp((std::log(std::abs(c)) - std::log(std::abs(lead)) - log_binom) / k));
  }
  return best;
}

Config parse_config(const std::string& text) {
  json root = parse_json_strict(text);
  const bool robust_ranges = take_robust_ranges(root);
  Config c;
  std::set<std::string> scalars;
  FieldReader reader(root, "", &scalars);
  c.form.visit(reader);
  reader.finish();
  if (robust_ranges) c.form.spec->robust_ranges = true;
  const ConfigForm& f = c.form;
  check_supported_ranges(f);
  c.name = f.name;
  build_plant(f, c.loop);
  check_plant_roots(c.loop.plant_num, c.loop.plant_den);
  build_controller(f.controller, c.loop);
  build_observer(f.observer, c.loop);
  c.disturbances = build_disturbances(f);
  const std::size_t N = c.disturbances.size();
  if (f.spec) c.spec = build_spec(*f.spec, scalars, N);
  if (f.design) c.design = build_design(*f.design, f.observer.type, N);
  if (c.spec) check_goals(*c.spec, c.loop);
  // Every section present is parsed here, once, whichever command runs: a config is
  // valid or not as a whole (docs/config.md), never valid for one command only because
  // that command ignores a broken section.
  c.robust = parse_robust_options(f.robust);
  if (!f.anf.is_null()) {
    c.anf_as_written = read_anf_section(f.anf, c.disturbances);
    c.anf = resolve_anf_options(*c.anf_as_written);
  }
  c.tuning = parse_tuning_options(f.tuning);
  c.implementation = read_section<implementation::ImplementationOptions>(f.implementation, "/implementation");
  c.tradeoff = parse_tradeoff_options(f.tradeoff);
  if (!f.simulation.is_null()) c.simulation = read_section<simulation::SimulationOptions>(f.simulation, "/simulation");

  // Rules the library enforces on the assembled structure.
  try {
    c.loop.validate();
    if (c.spec) c.spec->validate(N);
    if (c.design) (void)c.closed_loop_of_design();
    // The schedules against the disturbances' ranges (every command, not simulate's only).
    if (c.simulation) simulation::check_schedules(*c.simulation, c.disturbances);
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  check_closed_loop_speed(c);
  if (!f.bsf.is_null()) {  // the bsf section's options and plant rules
    if (c.disturbances.empty()) throw ConfigError("/disturbances", "the bsf design needs at least one disturbance");
    c.bsf = bsf_setup(c.name, c.loop.plant_num, c.loop.plant_den, c.disturbances,
                      read_bsf_options(f.bsf, c.disturbances));
  }
  if (!f.dob.is_null())  // the dob section's options and the derived plant
    c.dob = compare_dob_setup(f.dob, c.loop.plant_num, c.loop.plant_den, c.loop.q, c.disturbances);
  // The table section's keys and the config keys its pointers name (io/table_config.h),
  // on the config as given, once the rest is known to be sound.
  if (!f.table.is_null()) {
    if (robust_ranges) root["spec"]["robust_variation"] = "ranges";
    c.table = std::make_shared<const TablePlan>(plan_table(root));
  }
  return c;
}

const BsfSetup& Config::bsf_section() const {
  if (!bsf) throw ConfigError("/bsf", "this command needs a bsf section (docs/bsf.md)");
  return *bsf;
}

const CompareDobSetup& Config::dob_section() const {
  if (!dob) throw ConfigError("/dob", "compare --methods dob needs a dob section (docs/compare.md)");
  return *dob;
}

const simulation::SimulationOptions& Config::simulation_section() const {
  if (!simulation) throw ConfigError("/simulation", "simulate needs a simulation section with at least duration_s");
  return *simulation;
}

const TablePlan& Config::table_plan() const {
  if (!table) throw ConfigError("/table", "the table command needs a table section");
  return *table;
}

estimation::CampaignOptions Config::anf_options() const { return anf ? *anf : parse_anf_options(json(), disturbances); }

std::optional<estimation::CampaignOptions> Config::anf_at_sample_time(double T) const {
  if (!anf_as_written) return std::nullopt;
  estimation::CampaignOptions o = *anf_as_written;
  o.anf.sample_time = T;
  return resolve_anf_options(o);
}

json config_json(const Config& c) {
  ConfigForm f = c.form;
  f.disturbances = c.disturbances;
  f.spec = c.spec;
  if (!f.robust.is_null()) f.robust = write_fields(c.robust);
  if (!f.tuning.is_null()) f.tuning = write_fields(c.tuning);
  if (c.anf) f.anf = write_fields(*c.anf);
  if (c.bsf) f.bsf = write_fields(c.bsf->options);
  if (!f.implementation.is_null()) f.implementation = write_fields(c.implementation);
  if (!f.tradeoff.is_null()) f.tradeoff = write_fields(c.tradeoff);
  if (c.dob) f.dob = write_fields(c.dob->options);
  if (c.simulation) f.simulation = write_fields(*c.simulation);
  json out = write_fields(f);
  if (c.spec && c.spec->robust_ranges) out["spec"]["robust_variation"] = "ranges";
  return out;
}

json config_schema() {
  json s = schema_of<ConfigForm>();
  // spec.robust_variation: the declared fraction or the string "ranges".
  json& spec = s["properties"]["spec"];
  if (spec.contains("properties") && spec["properties"].contains("robust_variation")) {
    json& rv = spec["properties"]["robust_variation"];
    const json desc = rv.value("description", json(""));
    json fraction = rv;
    fraction.erase("description");
    rv = json{{"description", desc}, {"oneOf", json::array({fraction, json{{"type", "string"}, {"enum", json::array({"ranges"})}}})}};
  }
  // dob: the section of compare --methods dob, with its controller and without the dob
  // command's simulation (compare_dob_setup).
  json& d = s["properties"]["dob"];
  if (d.contains("properties")) {
    d["properties"].erase("simulation");
    d["required"] = json::array({"tau", "controller"});
  }
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "rgeso-tune config";
  return s;
}

std::vector<double> Config::resonance_frequencies() const {
  return design_frequencies(disturbances, spec ? spec->design_frequencies : DesignFrequencies::nominal);
}

ClosedLoop Config::closed_loop(const DesignInput& d) const { return closed_loop(d, resonance_frequencies()); }

ClosedLoop Config::closed_loop(const DesignInput& d, const std::vector<double>& resonance_omegas) const {
  ObserverDesign od;
  od.omega_o = d.omega_o;
  if (loop.observer == ObserverType::rgeso)
    for (std::size_t i = 0; i < resonance_omegas.size(); ++i) od.resonances.push_back({resonance_omegas[i], d.zeta_n.at(i), d.zeta_d.at(i)});
  return ClosedLoop(loop, od);
}

ClosedLoop Config::closed_loop_of_design() const {
  if (!design) throw ConfigError("/design", "this command needs a design (omega_o, and zeta_n, zeta_d for rgeso)");
  return closed_loop(*design);
}

}  // namespace rgeso::io
