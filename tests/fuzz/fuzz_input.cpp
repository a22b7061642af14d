#include "fuzz_input.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "algebra/errors.h"
#include "io/bsf_config.h"
#include "io/commands.h"
#include "io/config.h"
#include "io/dob_config.h"
#include "io/tuning_config.h"
#include "io/robust_config.h"
#include "robust/robust_check.h"

namespace rgeso::fuzz {

const char* to_string(Stage s) {
  switch (s) {
    case Stage::config: return "config";
    case Stage::margins: return "margins";
    case Stage::robust: return "robust";
    case Stage::bsf: return "bsf";
    case Stage::dob: return "dob";
    case Stage::exporting: return "export";
    case Stage::tune: return "tune";
  }
  return "?";
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::not_run: return "not_run";
    case Outcome::answer: return "answer";
    case Outcome::bad_input: return "bad_input";
    case Outcome::numerical_failure: return "numerical_failure";
  }
  return "?";
}

namespace {

const std::string kPath = "fuzz.json";  // the config path the reports name

// The body's outcome: an answer when it returns, else the library's documented
// exceptions for bad input and numerical failure. Anything else propagates.
Outcome attempt(const std::function<void()>& body) {
  try {
    body();
    return Outcome::answer;
  } catch (const io::ConfigError&) {
    return Outcome::bad_input;
  } catch (const InvalidArgument&) {
    return Outcome::bad_input;
  } catch (const NumericalError&) {
    return Outcome::numerical_failure;
  }
}

// The robust check's options on a budget that keeps one input well under a second.
robust::RobustOptions tight_budget(robust::RobustOptions o) {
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

using Caps = std::vector<std::pair<const char*, double>>;

// The tuning section's caps: 0.2 s, a few evaluations and iterations of each phase.
const Caps kTuningCaps = {
    {"max_seconds", 0.2},             // the whole run, robust check of the result included
    {"global_evaluations", 100},      // global phase
    {"global_runs", 1},               // one NLopt run
    {"polish_starts", 2},             // SLSQP polish
    {"polish_evaluations", 10},       // per polish
    {"global_points_per_decade", 8},  // H-inf frequency set
    {"starts", 1},                    // Ipopt solves
    {"max_iterations", 10},           // per Ipopt solve
    {"persist_solves", 0},            // no second pass
    {"role_starts", 1},               // structured starts
    {"role_evaluations", 200},        // their merit evaluations
    {"role_rank", 2},                 // assignments ranked by a short solve
    {"role_rank_iterations", 2},      // that solve's iterations
    {"role_moves", 0},                // no role permutations
    {"goal_steps", 1},                // margin goals' continuation
    {"exchange_rounds", 3},           // exchange method, per start
    {"robust_rounds", 1},             // robust goal's certificates
};

// The robust section's caps (the check of a tuned design and the robust goal's
// certificate), as tight_budget above.
const Caps kRobustCaps = {
    {"points_per_decade", 10},
    {"max_box_splits", 20},
    {"max_tests", 400},
    {"max_box_depth", 6},
    {"random_members", 4},
    {"max_seconds", 0.3},
};

// `section` (a parsed config's section: null or an object) with each key at most its
// cap (absent keys set to it; integers stay integers).
void cap_keys(io::json& section, const Caps& caps) {
  if (section.is_null()) section = io::json::object();
  for (const auto& [key, cap] : caps) {
    io::json& v = section[key];
    if (v.is_number() && v.get<double>() <= cap) continue;
    const bool integral = cap == static_cast<double>(static_cast<long long>(cap));
    v = integral ? io::json(static_cast<long long>(cap)) : io::json(cap);
  }
}

// `cfg` with its tuning and robust sections (as written) on the budgets above.
io::Config tune_budget(io::Config cfg) {
  io::json tuning = cfg.form.tuning, robust = cfg.form.robust;
  cap_keys(tuning, kTuningCaps);
  cap_keys(robust, kRobustCaps);
  if (robust["max_seconds"] == 0) robust["max_seconds"] = 0.3;  // 0 is no budget
  robust["certified_variation"] = false;
  cfg.tuning = io::parse_tuning_options(tuning);
  cfg.robust = io::parse_robust_options(robust);
  return cfg;
}

// The dob simulation at most kDobSteps steps long (the command allows 2e7, seconds of work).
constexpr double kDobSteps = 2e5;
io::DobConfig dob_budget(io::DobConfig c) {
  if (c.options.simulation) {
    dob::TimeResponseOptions& s = *c.options.simulation;
    s.duration = std::min(s.duration, kDobSteps * s.step);
  }
  return c;
}

// The stages of a config parse_config accepted.
void config_stages(const io::Config& cfg, Outcomes& out) {
  auto at = [&](Stage s) -> Outcome& { return out[static_cast<int>(s)]; };
  if (cfg.design) {
    at(Stage::margins) = attempt([&] { (void)io::margins_output(cfg, kPath); });
    if (cfg.loop.observer == ObserverType::rgeso && !cfg.disturbances.empty())
      at(Stage::robust) = attempt([&] {
        (void)robust::check_family(cfg.closed_loop_of_design(), cfg.disturbances, tight_budget(cfg.robust.options));
      });
  }
  if (cfg.bsf) at(Stage::bsf) = attempt([&] { (void)io::bsf_output(*cfg.bsf, kPath); });
  if (cfg.design && !cfg.form.implementation.is_null()) {
    // The export command's options without flags (apps/rgeso-tune/cmd_export.cpp); without
    // a rate it searches one (--fs auto), which is not run.
    implementation::ImplementationOptions o;
    at(Stage::exporting) = attempt([&] {
      o = cfg.implementation;
      o.validate();
    });
    if (at(Stage::exporting) == Outcome::answer)
      at(Stage::exporting) =
          o.sampling_frequency_hz ? attempt([&] { (void)io::export_output(cfg, kPath, o); }) : Outcome::not_run;
  }
  if (cfg.spec) at(Stage::tune) = attempt([&] { (void)io::tune_output(tune_budget(cfg), kPath, ""); });
}

// The stages of the other config forms: a dob config, a bsf-only config.
void other_forms(const std::string& text, Outcomes& out) {
  io::json root;
  try {
    root = io::parse_json_strict(text);
  } catch (const io::ConfigError&) {
    return;  // parse_config said so already
  }
  if (io::is_dob_config(root))
    out[static_cast<int>(Stage::dob)] =
        attempt([&] { (void)io::dob_output(dob_budget(io::parse_dob_config(root)), kPath); });
  else if (root.is_object() && root.contains("bsf") && !root.contains("b0"))
    out[static_cast<int>(Stage::bsf)] = attempt([&] { (void)io::bsf_output(io::parse_bsf_config(text), kPath); });
}

}  // namespace

Outcomes run_input(const std::string& text) {
  Outcomes out;
  out.fill(Outcome::not_run);
  std::optional<io::Config> cfg;
  out[static_cast<int>(Stage::config)] = attempt([&] { cfg = io::parse_config(text); });
  if (cfg) config_stages(*cfg, out);
  other_forms(text, out);
  return out;
}

}  // namespace rgeso::fuzz
