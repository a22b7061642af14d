// A small checker of a JSON instance against the subset of JSON Schema that
// io::config_schema() uses (type, properties, additionalProperties: false, required,
// enum, minimum/maximum and their exclusive forms, items, minItems, uniqueItems, oneOf).
// Written independently of the reader, so a schema and a reader that disagree show.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rgeso::test {

using json = nlohmann::json;

inline bool type_matches(const std::string& t, const json& v) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number();
  return false;
}

// Appends "pointer: problem" for every violation.
inline void check_schema(const json& schema, const json& v, const std::string& ptr, std::vector<std::string>& errors) {
  if (schema.contains("oneOf")) {
    int matches = 0;
    for (const json& s : schema["oneOf"]) {
      std::vector<std::string> e;
      check_schema(s, v, ptr, e);
      matches += e.empty();
    }
    if (matches != 1) errors.push_back(ptr + ": matches " + std::to_string(matches) + " of oneOf");
    return;
  }
  if (schema.contains("type")) {
    const json& t = schema["type"];
    bool ok = false;
    if (t.is_array()) {
      for (const json& x : t) ok = ok || type_matches(x.get<std::string>(), v);
    } else {
      ok = type_matches(t.get<std::string>(), v);
    }
    if (!ok) {
      errors.push_back(ptr + ": type is not " + t.dump());
      return;
    }
  }
  if (schema.contains("enum")) {
    bool found = false;
    for (const json& x : schema["enum"]) found = found || x == v;
    if (!found) errors.push_back(ptr + ": not in enum");
  }
  if (v.is_number()) {
    const double x = v.get<double>();
    if (schema.contains("minimum") && x < schema["minimum"].get<double>()) errors.push_back(ptr + ": below minimum");
    if (schema.contains("maximum") && x > schema["maximum"].get<double>()) errors.push_back(ptr + ": above maximum");
    if (schema.contains("exclusiveMinimum") && !(x > schema["exclusiveMinimum"].get<double>()))
      errors.push_back(ptr + ": not above exclusiveMinimum");
    if (schema.contains("exclusiveMaximum") && !(x < schema["exclusiveMaximum"].get<double>()))
      errors.push_back(ptr + ": not below exclusiveMaximum");
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>()) errors.push_back(ptr + ": too few items");
    if (schema.value("uniqueItems", false))
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (v[i] == v[j]) errors.push_back(ptr + "/" + std::to_string(i) + ": repeats an item");
    if (schema.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) check_schema(schema["items"], v[i], ptr + "/" + std::to_string(i), errors);
  }
  if (v.is_object()) {
    const json props = schema.value("properties", json::object());
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (props.contains(it.key())) check_schema(props[it.key()], it.value(), ptr + "/" + it.key(), errors);
      else if (schema.contains("additionalProperties") && !schema["additionalProperties"].get<bool>())
        errors.push_back(ptr + "/" + it.key() + ": not allowed");
    }
    for (const json& r : schema.value("required", json::array()))
      if (!v.contains(r.get<std::string>())) errors.push_back(ptr + "/" + r.get<std::string>() + ": required");
  }
}

inline std::vector<std::string> schema_errors(const json& schema, const json& v) {
  std::vector<std::string> e;
  check_schema(schema, v, "", e);
  return e;
}

}  // namespace rgeso::test
