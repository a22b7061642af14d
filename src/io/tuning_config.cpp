#include "io/tuning_config.h"

#include "io/fields_json.h"

namespace rgeso::io {

tuning::TuningOptions parse_tuning_options(const json& section, const std::string& pointer) {
  tuning::TuningOptions o;
  read_fields(section, pointer, o);
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    throw_config_error(e, {{"tuning", pointer}});  // the section may sit elsewhere than /tuning
  }
  return o;
}

}  // namespace rgeso::io
