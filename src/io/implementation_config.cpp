#include "io/implementation_config.h"

#include <cmath>

#include "algebra/errors.h"
#include "io/fields_json.h"

namespace rgeso::io {

implementation::ImplementationOptions parse_implementation_options(const json& implementation) {
  return read_section<implementation::ImplementationOptions>(implementation, "/implementation");
}

json implementation_options_json(const implementation::ImplementationOptions& o) { return write_fields(o); }

std::optional<double> parse_sampling_frequency(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::string field = "implementation.sampling_frequency_hz";
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    throw InvalidArgument(field, "expected a frequency in Hz or auto, got '" + text + "'");
  }
  if (used != text.size()) throw InvalidArgument(field, "expected a frequency in Hz or auto, got '" + text + "'");
  if (!(std::isfinite(x) && x > 0)) throw InvalidArgument(field, "must be positive, got " + format_value(x));
  return x;
}

}  // namespace rgeso::io
