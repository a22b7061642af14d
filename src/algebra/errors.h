// Error types shared by every area of the library.
//
// Field names (one scheme everywhere): the dotted path of the option in the options
// tree, root first, as the options' visit() lists declare it; list elements by their
// index: `tuning.starts`, `robust.variation_max`, `robust.plant_perturbation.fraction`,
// `anf.prefilter.high`, `spec.band_fraction.2`, `disturbances.0.min`. The same path with
// '/' for '.' is the option's JSON pointer in a config (io::field_location maps it, or
// to the command-line flag that set it).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace rgeso {

// A caller passed a value that breaks a documented rule (exit code 2 in the CLI).
// field(): the offending option's path (scheme above); rule(): the rule it breaks, with
// the offending value ("must be in [1, 1000], got 0"); what() is "field: rule".
class InvalidArgument : public std::invalid_argument {
 public:
  InvalidArgument(std::string field, std::string rule)
      : std::invalid_argument(field + ": " + rule), field_(std::move(field)), rule_(std::move(rule)) {}
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_;
  std::string rule_;
};

// A numerical method failed or could not certify its own answer (maps to exit 3).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number as it appears in messages (12 significant digits): every message that shows a
// value formats it here.
inline std::string format_value(double x) {
  std::ostringstream o;
  o.precision(12);
  o << x;
  return o.str();
}

// `parent.key` (or `key` for an empty parent): how field paths are joined.
inline std::string field_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
inline std::string field_path(const std::string& parent, std::size_t index) {
  return field_path(parent, std::to_string(index));
}

}  // namespace rgeso
