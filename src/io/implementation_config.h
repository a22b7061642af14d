// The --fs flag of tune and export ("auto" or a number in Hz). The config's
// "implementation" section is read and written through the visit() list of
// implementation::ImplementationOptions (io/fields_json.h: read_section, write_fields).
#pragma once

#include <optional>
#include <string>

#include "implementation/options.h"
#include "io/json_reader.h"

namespace rgeso::io {

// --fs: "auto" -> nullopt (search), else a finite number > 0; throws
// InvalidArgument("implementation.sampling_frequency_hz", rule).
std::optional<double> parse_sampling_frequency(const std::string& text);

}  // namespace rgeso::io
