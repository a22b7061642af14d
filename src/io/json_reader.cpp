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

// The limits of kMaxNestingDepth and kMaxContainerSize, checked by a SAX pass over the
// text (nlohmann's parser keeps its own stack off the call stack): nothing is built, and
// the pass stops at the first container that breaks a limit. Syntax errors end the pass
// quietly; the strict DOM pass after it reports them.
class LimitsChecker {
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
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

 private:
  struct Frame {
    bool array = false;
    std::size_t count = 0;  // entries so far (array) or keys so far (object)
    std::string key;        // the object's current key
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
  bool element() {
    if (stack_.empty() || !stack_.back().array) return true;
    if (++stack_.back().count > kMaxContainerSize)
      throw ConfigError(pointer(stack_.size()), "an array has more than " + std::to_string(kMaxContainerSize) +
                                                        " entries (the limit of a config)");
    return true;
  }
  bool value() { return element(); }
  bool open(bool array) {
    element();
    if (stack_.size() >= kMaxNestingDepth)
      throw ConfigError(pointer(1), "arrays and objects nested deeper than " + std::to_string(kMaxNestingDepth) +
                                        " levels (the limit of a config)");
    stack_.push_back(Frame{array, 0, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<Frame> stack_;
};

}  // namespace

std::string escape_control(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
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
    LimitsChecker limits;
    (void)json::sax_parse(text, &limits, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false);
  }
  // Track the path during parsing to name duplicate keys and overflowing numbers.
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto path = [&]() {
    std::string p;
    for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
      const Frame& f = stack[i];
      p = f.array ? child_pointer(p, f.index) : child_pointer(p, f.key);
    }
    return p;
  };
  auto element_done = [&]() {
    if (!stack.empty() && stack.back().array) ++stack.back().index;
  };
  json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) -> bool {
    switch (ev) {
      case json::parse_event_t::object_start:
        stack.push_back(Frame{});
        break;
      case json::parse_event_t::array_start:
        stack.push_back(Frame{true, 0, {}, {}});
        break;
      case json::parse_event_t::key: {
        const std::string k = parsed.get<std::string>();
        Frame& f = stack.back();
        if (!f.keys.insert(k).second) {
          std::string p;
          for (std::size_t i = 0; i + 1 < stack.size(); ++i)
            p = stack[i].array ? child_pointer(p, stack[i].index) : child_pointer(p, stack[i].key);
          throw ConfigError(child_pointer(p, k), "duplicate key");
        }
        f.key = k;
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        element_done();
        break;
      case json::parse_event_t::value: {
        if (parsed.is_number_float() && !std::isfinite(parsed.get<double>())) {
          stack.push_back(Frame{});
          const std::string p = path();
          stack.pop_back();
          std::string where = p;
          if (!stack.empty())
            where = stack.back().array ? child_pointer(p, stack.back().index) : child_pointer(p, stack.back().key);
          throw ConfigError(where, "number is out of the range of a double (overflow)");
        }
        element_done();
        break;
      }
    }
    return true;
  };
  try {
    return json::parse(text, cb, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    throw ConfigError("", std::string("malformed JSON: ") + e.what());
  } catch (const json::out_of_range&) {
    // The lexer rejects a number that overflows a double before the callback sees it:
    // the key being read is the innermost frame's last key (or next array index).
    std::string p;
    for (const Frame& f : stack) p = f.array ? child_pointer(p, f.index) : child_pointer(p, f.key);
    throw ConfigError(p, "number is out of the range of a double (overflow)");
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
  if (it == j_.end()) throw ConfigError(pointer(key), "required key is missing");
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
