#include "io/fields_json.h"

#include "io/result_fields.h"

#include "estimation/anf.h"
#include "implementation/options.h"
#include "simulation/options.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "tuning/options.h"

namespace rgeso::io {

std::string field_location(const std::string& field, const Origins& origins) {
  std::string best;
  for (const auto& [prefix, where] : origins)
    if ((field == prefix || field.rfind(prefix + ".", 0) == 0) && prefix.size() >= best.size()) best = prefix;
  std::string where = best.empty() ? "" : origins.at(best);
  if (!where.empty() && where[0] != '/') return where;  // a flag
  // A pointer origin relocates the subtree: the rest of the path follows it.
  for (std::size_t i = best.size(); i < field.size(); ++i) {
    if (i == 0 && field[0] != '.') where += '/';
    where += field[i] == '.' ? '/' : field[i];
  }
  return where;
}

void throw_config_error(const InvalidArgument& e, const Origins& origins) {
  throw ConfigError(field_location(e.field(), origins), e.rule());
}


double FieldReader::scaled_identity(const json& j, const std::string& ptr) {
  const std::size_t k = j.size();
  if (k == 0) throw ConfigError(ptr, "must be a number or a square matrix equal to it times I, got []");
  double c = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const std::string row = child_pointer(ptr, i);
    if (!j[i].is_array() || j[i].size() != k)
      throw ConfigError(row, "must be a row of " + std::to_string(k) + " numbers (a square matrix equal to c I), got " +
                                 (j[i].is_array() ? std::to_string(j[i].size()) + " numbers" : j[i].dump()));
    for (std::size_t m = 0; m < k; ++m) {
      const std::string at = child_pointer(row, m);
      const double x = as_number(j[i][m], at);
      if (i == 0 && m == 0) c = x;
      if (i != m && x != 0.0)
        throw ConfigError(at, "must be 0: the matrix must equal c I (a multiple of the identity), got " + j[i][m].dump());
      if (i == m && x != c)
        throw ConfigError(at, "must equal the first diagonal entry " + format_value(c) +
                                  ": the matrix must equal c I (a multiple of the identity), got " + j[i][m].dump());
    }
  }
  return c;
}

SchemaWriter::SchemaWriter(json& schema, std::vector<KeyRow>* rows, std::string prefix)
    : schema_(schema), rows_(rows), prefix_(std::move(prefix)) {
  schema_ = {{"type", "object"}, {"additionalProperties", false}, {"properties", json::object()}};
}

json SchemaWriter::number_schema(bool integer, const Rule& rule) {
  json s = {{"type", integer ? "integer" : "number"}};
  if (std::isfinite(rule.lo)) s[rule.lo_open ? "exclusiveMinimum" : "minimum"] = rule.lo;
  if (std::isfinite(rule.hi)) s[rule.hi_open ? "exclusiveMaximum" : "maximum"] = rule.hi;
  return s;
}

std::string SchemaWriter::rule_text(const Rule& rule) {
  if (std::isfinite(rule.lo) && std::isfinite(rule.hi))
    return " in " + std::string(rule.lo_open ? "(" : "[") + format_value(rule.lo) + ", " + format_value(rule.hi) +
           (rule.hi_open ? ")" : "]");
  if (std::isfinite(rule.lo)) return std::string(rule.lo_open ? " > " : " >= ") + format_value(rule.lo);
  if (std::isfinite(rule.hi)) return std::string(rule.hi_open ? " < " : " <= ") + format_value(rule.hi);
  return "";
}

void SchemaWriter::add(const char* key, json s, const char* doc, const char* unit, const Rule& rule,
                       const std::string& def, const std::string& type) {
  std::string d = doc;
  if (*unit && std::string(unit) != "1") d += " [" + std::string(unit) + "]";
  if (*rule.extra) d += " (" + std::string(rule.extra) + ")";
  s["description"] = d;
  schema_["properties"][key] = s;
  if (rule.is_required) schema_["required"].push_back(key);
  if (rows_)
    rows_->push_back({field_path(prefix_, key), type, rule.is_required ? "required" : def, unit,
                      *rule.extra ? std::string(doc) + " (" + rule.extra + ")" : std::string(doc)});
}

void SchemaWriter::per_disturbance(const char* key, const std::vector<double>& v, const char* doc, const char* unit,
                                   const Rule& rule) {
  json one = number_schema(false, rule);
  json s = {{"oneOf", json::array({one, json{{"type", "array"}, {"items", one}, {"minItems", 1}}})}};
  add(key, s, doc, unit, rule, v.empty() ? "none" : default_text(v),
      "number" + rule_text(rule) + ", or one per disturbance");
}

void SchemaWriter::add_object(const char* key, json s, const char* doc, const Rule& rule) {
  s["description"] = doc;
  schema_["properties"][key] = s;
  if (rule.is_required) schema_["required"].push_back(key);
}

namespace {

// A Markdown table: the header's columns, then one row of cells each (| escaped).
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string t = "|";
    for (const std::string& c : cells) {
      t += ' ';
      for (char ch : c) t += ch == '|' ? std::string("\\|") : std::string(1, ch);
      t += " |";
    }
    return t + "\n";
  };
  std::string t = line(header) + "|";
  for (std::size_t i = 0; i < header.size(); ++i) t += "---|";
  t += "\n";
  for (const auto& r : rows) t += line(r);
  return t;
}

std::string unit_cell(const std::string& unit) { return unit.empty() ? "-" : unit; }

}  // namespace

std::string markdown_key_table(const std::vector<KeyRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  cells.reserve(rows.size());
  for (const KeyRow& r : rows) cells.push_back({"`" + r.key + "`", r.type, r.default_value, unit_cell(r.unit), r.doc});
  return markdown_table({"key", "type", "default", "unit", "meaning"}, cells);
}

std::string markdown_result_table(const std::vector<ResultKeyRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  cells.reserve(rows.size());
  for (const ResultKeyRow& r : rows) cells.push_back({"`" + r.key + "`", r.type, unit_cell(r.unit), r.doc});
  return markdown_table({"key", "type", "unit", "meaning"}, cells);
}

}  // namespace rgeso::io
