#include "io/json_reader.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace rgeso::io {

namespace {
std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string type_name(const json& j) { return j.type_name(); }
}  // namespace

namespace {

// One SAX pass over the text before any value is built (nlohmann's parser keeps its own
// stack off the call stack): the limits of kMaxNestingDepth, kMaxContainerSize and
// kMaxConfigValues, duplicate keys and numbers that overflow a double, each named by its
// JSON pointer; the pass stops at the first. Its cost is linear in the text (a set of the
// keys per open object, the path only when an error is named). The DOM is then built by
// nlohmann's plain parser, also linear: its callback parser searches the parent container
// for a discarded value after every closed object, quadratic in an array of objects
// (99 999 empty objects took 10 s).
class TextChecker {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(number_integer_t) { return value(); }
  bool number_unsigned(number_unsigned_t) { return value(); }
  bool number_float(number_float_t, const string_t&) { return value(); }
  bool string(string_t&) { return value(); }
  bool binary(binary_t&) { return value(); }
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool key(string_t& k) {
    Frame& f = stack_.back();
    f.key = k;
    if (++f.count > kMaxContainerSize)
      throw ConfigError(pointer(stack_.size()), "an object has more than " + std::to_string(kMaxContainerSize) +
                                                    " keys (the limit of a config)");
    if (!f.keys.insert(k).second) throw ConfigError(pointer(stack_.size()), "duplicate key");
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    // 406: a number the lexer read as +-inf.
    if (e.id == 406) throw ConfigError(next_pointer(), "number is out of the range of a double (overflow)");
    return false;  // syntax errors: the DOM pass after this one names them
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t count = 0;       // entries so far (array) or keys so far (object)
    std::string key;             // the object's current key
    std::set<std::string> keys;  // the object's keys so far
  };
  // The pointer of the current element of frames [0, levels).
  std::string pointer(std::size_t levels) const {
    std::string p;
    for (std::size_t i = 0; i < levels; ++i) {
      const Frame& f = stack_[i];
      p = f.array ? child_pointer(p, f.count - 1) : child_pointer(p, f.key);
    }
    return p;
  }
  // The pointer of the value being read (the current key's, or the array's next index).
  std::string next_pointer() const {
    if (stack_.empty()) return "";
    if (!stack_.back().array) return pointer(stack_.size());
    return child_pointer(pointer(stack_.size() - 1), stack_.back().count);
  }
  bool value() {
    if (++values_ > kMaxConfigValues)
      throw ConfigError(next_pointer(), "the config has more than " + std::to_string(kMaxConfigValues) +
                            " values in all (the limit of a config)");
    if (stack_.empty() || !stack_.back().array) return true;
    if (++stack_.back().count > kMaxContainerSize)
      throw ConfigError(pointer(stack_.size()), "an array has more than " + std::to_string(kMaxContainerSize) +
                                                        " entries (the limit of a config)");
    return true;
  }
  bool open(bool array) {
    value();
    if (stack_.size() >= kMaxNestingDepth)
      throw ConfigError(pointer(1), "arrays and objects nested deeper than " + std::to_string(kMaxNestingDepth) +
                                        " levels (the limit of a config)");
    stack_.push_back(Frame{array, 0, {}, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<Frame> stack_;
  std::size_t values_ = 0;  // values of every kind so far, containers included
};

}  // namespace

namespace {
// The length of the well-formed UTF-8 sequence (RFC 3629: no overlong form, no surrogate,
// nothing above U+10FFFF) at text[i] with a lead byte >= 0x80, or 0 when there is none.
std::size_t utf8_sequence(const std::string& text, std::size_t i) {
  const auto at = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
  const unsigned lead = at(0);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    n = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    n = 3;
    if (lead == 0xe0) lo = 0xa0;  // overlong below U+0800
    if (lead == 0xed) hi = 0x9f;  // surrogates U+D800..U+DFFF
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    n = 4;
    if (lead == 0xf0) lo = 0x90;  // overlong below U+10000
    if (lead == 0xf4) hi = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (at(1) < lo || at(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (at(k) < 0x80 || at(k) > 0xbf) return 0;
  return n;
}
}  // namespace

std::string escape_control(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    char buf[8];
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else if (c < 0x80) {
      out += text[i];
    } else if (const std::size_t n = utf8_sequence(text, i)) {
      out.append(text, i, n);
      i += n - 1;
    } else {
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

std::string display_pointer(const std::string& pointer) {
  if (pointer.empty()) return "/";
  std::string doubled;
  for (char c : pointer) doubled += c == '\\' ? std::string("\\\\") : std::string(1, c);
  return escape_control(doubled);
}

std::string child_pointer(const std::string& parent, const std::string& key) { return parent + "/" + escape_token(key); }
std::string child_pointer(const std::string& parent, std::size_t index) { return parent + "/" + std::to_string(index); }

json parse_json_strict(const std::string& text) {
  if (text.size() > kMaxConfigBytes)
    throw ConfigError("", "the config has " + std::to_string(text.size()) + " bytes, more than the limit of " +
                              std::to_string(kMaxConfigBytes) + " (8 MiB)");
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) throw ConfigError("", "the config is empty (expected a JSON object)");
  {
    TextChecker checker;
    (void)json::sax_parse(text, &checker, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false);
  }
  try {
    return json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    throw ConfigError("", std::string("malformed JSON: ") + e.what());
  }
}

double as_number(const json& j, const std::string& ptr) {
  if (!j.is_number()) throw ConfigError(ptr, "must be a number, got " + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw ConfigError(ptr, "must be finite");
  return v;
}

double as_positive(const json& j, const std::string& ptr) {
  const double v = as_number(j, ptr);
  if (!(v > 0.0)) throw ConfigError(ptr, "must be positive, got " + j.dump());
  return v;
}

long long as_integer(const json& j, const std::string& ptr) {
  if (!j.is_number_integer()) throw ConfigError(ptr, "must be an integer, got " + (j.is_number() ? j.dump() : type_name(j)));
  return j.get<long long>();
}

bool as_bool(const json& j, const std::string& ptr) {
  if (!j.is_boolean()) throw ConfigError(ptr, "must be true or false, got " + type_name(j));
  return j.get<bool>();
}

std::string as_string(const json& j, const std::string& ptr) {
  if (!j.is_string()) throw ConfigError(ptr, "must be a string, got " + type_name(j));
  return j.get<std::string>();
}

std::vector<double> as_number_list(const json& j, const std::string& ptr, bool allow_empty) {
  if (!j.is_array()) throw ConfigError(ptr, "must be an array of numbers, got " + type_name(j));
  if (j.empty() && !allow_empty) throw ConfigError(ptr, "must not be empty");
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(as_number(j[i], child_pointer(ptr, i)));
  return v;
}

ObjectReader::ObjectReader(const json& j, std::string pointer) : j_(j), ptr_(std::move(pointer)) {
  if (!j.is_object()) throw ConfigError(ptr_, "must be an object, got " + type_name(j));
}

bool ObjectReader::has(const std::string& key) const { return j_.contains(key); }

const json& ObjectReader::required(const std::string& key) {
  seen_.insert(key);
  auto it = j_.find(key);
  if (it == j_.end()) throw missing_key(pointer(key));
  return *it;
}

const json* ObjectReader::optional(const std::string& key) {
  seen_.insert(key);
  auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

void ObjectReader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!seen_.count(it.key())) throw ConfigError(pointer(it.key()), "unknown key");
}

}  // namespace rgeso::io
