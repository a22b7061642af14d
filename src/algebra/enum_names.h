// An enum's names as one table of {value, name} pairs, read both ways: the name of a value
// (to_string) and the value of a name, with the rule error that lists every name. One
// table per enum, so a new value is one entry.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "algebra/errors.h"

namespace rgeso {

template <class E>
using EnumName = std::pair<E, const char*>;

// The name of v; the first entry's name when v is not in the table.
template <class E, std::size_t K>
const char* enum_name(const EnumName<E> (&names)[K], E v) {
  for (const auto& [value, name] : names)
    if (value == v) return name;
  return names[0].second;
}

// The value called `name`; otherwise throws InvalidArgument(field, "must be one of a, b, c,
// got 'name'") with the table's names in its order.
template <class E, std::size_t K>
E enum_value(const EnumName<E> (&names)[K], const std::string& name, const std::string& field) {
  std::string all;
  for (const auto& [value, text] : names) {
    if (text == name) return value;
    all += (all.empty() ? "" : ", ") + std::string(text);
  }
  throw InvalidArgument(field, "must be one of " + all + ", got '" + name + "'");
}

}  // namespace rgeso
