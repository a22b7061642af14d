// The `table` section's declaration as the config sees it (an opaque section of
// ConfigForm, read by io/table_config.h): table::TableOptions and the names of its
// enum. Kept apart from table_config.h, which needs the whole Config.
#pragma once

#include <vector>

#include "io/fields_json.h"
#include "table/options.h"

namespace rgeso::io {

template <>
const std::vector<table::Mode>& enum_values<table::Mode>();

}  // namespace rgeso::io
