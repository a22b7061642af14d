// The one converter of the module's results: nlohmann::json to Python objects
// (docs/python.md, "Arrays"). Objects become dicts, strings str, integers int, other
// numbers float, null None; a non-empty list of numbers becomes a 1-D numpy array
// (int64 when every element is an integer, else float64) and a non-empty list of
// numeric lists of one length a 2-D array; every other list (empty, or holding strings,
// objects, null or booleans) a Python list of converted elements.
#pragma once

#include <pybind11/pybind11.h>

#include "io/json_reader.h"

namespace rgeso::python {

pybind11::object json_to_python(const io::json& j);

}  // namespace rgeso::python
