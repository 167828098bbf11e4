// harmonav: the JSON reading layer (harmonav/json.hpp).
#include "harmonav/json.hpp"

#include <cmath>
#include <fstream>

#include "harmonav/io.hpp"

namespace harmonav::json {
namespace {

using harmonav::detail::cut_utf8;

std::string join_keys(std::initializer_list<const char*> keys) {
  std::string out;
  for (const char* k : keys) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

std::string child(const std::string& path, const std::string& key) {
  // keys shown in field names are cut, so that a hostile key cannot flood a message
  const std::string k = key.size() > 60 ? cut_utf8(key, 57) + "..." : key;
  return path.empty() ? k : path + "." + k;
}

std::string range_text(long long lo, long long hi) {
  if (lo == std::numeric_limits<long long>::min() && hi == std::numeric_limits<long long>::max()) return "";
  if (hi == std::numeric_limits<long long>::max()) return " >= " + std::to_string(lo);
  return " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string count_text(std::size_t lo, std::size_t hi) {
  if (hi == std::numeric_limits<std::size_t>::max())
    return lo == 0 ? std::string() : "at least " + std::to_string(lo) + " ";
  if (lo == hi) return std::to_string(lo) + " ";
  return std::to_string(lo) + " to " + std::to_string(hi) + " ";
}

//! Builds the document from SAX events with the limits of json.hpp: the depth
//! is counted before a container is opened and a repeated key stops the parse,
//! so neither a deep nor a hostile document reaches recursive code.
class Builder {
 public:
  explicit Builder(Value& root) : root_(root) {}

  bool null() { return put(Value(nullptr)); }
  bool boolean(bool v) { return put(Value(v)); }
  bool number_integer(Value::number_integer_t v) { return put(Value(v)); }
  bool number_unsigned(Value::number_unsigned_t v) { return put(Value(v)); }
  bool number_float(Value::number_float_t v, const Value::string_t&) { return put(Value(v)); }
  bool string(Value::string_t& v) { return put(Value(std::move(v))); }
  bool binary(Value::binary_t&) { return fail("binary values are not JSON"); }

  bool start_object(std::size_t) { return open(Value::object()); }
  bool key(Value::string_t& k) {
    Value& obj = *stack_.back();
    if (obj.contains(k)) return fail("duplicate key " + preview(Value(k)) + " in " + where());
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Value::array()); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    // the library's message quotes the last token read: cut it, a token can be megabytes long
    error_ = e.what();
    if (error_.size() > 240) error_ = cut_utf8(error_, 237) + "...";
    return false;
  }

  const std::string& error() const noexcept { return error_; }

 private:
  bool fail(std::string message) {
    error_ = std::move(message);
    return false;
  }
  //! The field path of the innermost open container ("obstacles[3].motion"), found only when an error needs it.
  std::string where() const {
    std::string path;
    for (std::size_t d = 1; d < stack_.size(); ++d) {
      const Value& parent = *stack_[d - 1];
      if (parent.is_array()) {
        path += "[" + std::to_string(parent.size() - 1) + "]";
        continue;
      }
      for (auto it = parent.begin(); it != parent.end(); ++it)
        if (&*it == stack_[d]) {
          path = child(path, it.key());
          break;
        }
    }
    return path.empty() ? std::string("the top-level object") : path;
  }
  Value* insert(Value&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Value& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    Value& slot = parent[key_];
    slot = std::move(v);
    return &slot;
  }
  bool put(Value&& v) {
    insert(std::move(v));
    return true;
  }
  bool open(Value&& container) {
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth)
      return fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    stack_.push_back(insert(std::move(container)));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  Value& root_;
  std::vector<Value*> stack_;
  std::string key_;
  std::string error_;
};

}  // namespace

Value parse(const std::string& text, const std::string& source) {
  if (text.size() > kMaxJsonBytes)
    throw ConfigError("(file)",
                      "is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                          std::to_string(kMaxJsonBytes) + " bytes for a JSON file",
                      source);
  Value root;
  Builder b(root);
  bool ok;
  try {
    ok = Value::sax_parse(text, &b, Value::input_format_t::json, true, false);
  } catch (const std::exception& e) {  // an allocation failure or a library error
    throw ConfigError("(file)", std::string("malformed JSON: ") + e.what(), source);
  }
  if (!ok) {
    const std::string& why = b.error();
    if (why.rfind("[json.exception", 0) == 0) throw ConfigError("(file)", "malformed JSON: " + why, source);
    throw ConfigError("(file)", why, source);
  }
  return root;
}

Value parse_file(const std::string& path) { return parse(read_text_file(path, kMaxJsonBytes, "a JSON file"), path); }

Value parse_object(const std::string& text, const std::string& field) {
  Value v;
  try {
    v = parse(text);
  } catch (const ConfigError& e) {
    throw ConfigError(field, e.message());
  }
  if (!v.is_object()) throw ConfigError(field, "must be a JSON object, got " + preview(v));
  return v;
}

std::string canonical_object(const std::string& text, const std::string& field) {
  return parse_object(text, field).dump();
}

std::string preview(const Value& v) {
  constexpr std::size_t kMax = 40;
  switch (v.type()) {
    case Value::value_t::array:
      return v.empty() ? "an empty array" : "an array of " + std::to_string(v.size()) + " values";
    case Value::value_t::object:
      return v.empty() ? "an empty object" : "an object of " + std::to_string(v.size()) + " keys";
    case Value::value_t::string: {
      const auto& s = v.get_ref<const std::string&>();
      if (s.size() <= kMax) return Value(s).dump(-1, ' ', false, Value::error_handler_t::replace);
      return Value(cut_utf8(s, kMax)).dump(-1, ' ', false, Value::error_handler_t::replace) + "... (" +
             std::to_string(s.size()) + " bytes)";
    }
    default: {
      std::string s = v.dump();
      return s.size() <= kMax ? s : cut_utf8(s, kMax) + "...";
    }
  }
}

double as_number(const Value& v, const std::string& field, const std::string& source) {
  if (!v.is_number()) throw ConfigError(field, "must be a number, got " + preview(v), source);
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ConfigError(field, "must be finite, got " + preview(v), source);
  return x;
}

long long as_integer(const Value& v, long long lo, long long hi, const std::string& field, const std::string& source) {
  const std::string want = "must be an integer" + range_text(lo, hi) + ", got " + preview(v);
  if (v.is_number_unsigned()) {
    const auto u = v.get<Value::number_unsigned_t>();
    if (u > static_cast<unsigned long long>(std::numeric_limits<long long>::max()) || static_cast<long long>(u) > hi ||
        static_cast<long long>(u) < lo)
      throw ConfigError(field, want, source);
    return static_cast<long long>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<Value::number_integer_t>();
    if (i < lo || i > hi) throw ConfigError(field, want, source);
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    // the range test comes first, on doubles: no conversion of an out-of-range value
    if (!(std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(lo) && d <= static_cast<double>(hi) &&
          std::abs(d) < 9.0e18))
      throw ConfigError(field, want, source);
    return static_cast<long long>(d);
  }
  throw ConfigError(field, want, source);
}

// ------------------------------------------------------------------ Object

Object::Object(const Value& v, std::string path, std::string source)
    : v_(v), path_(std::move(path)), source_(std::move(source)) {
  if (!v_.is_object())
    throw ConfigError(path_.empty() ? "(top level)" : path_, "must be a JSON object, got " + preview(v_), source_);
}

std::string Object::field(const std::string& key) const { return child(path_, key); }

bool Object::has(const std::string& key) const {
  const auto it = v_.find(key);
  return it != v_.end() && !it->is_null();
}

const Value& Object::at(const std::string& key) const {
  const auto it = v_.find(key);
  if (it == v_.end()) fail(key, "missing");
  return *it;
}

void Object::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(key.empty() ? (path_.empty() ? "(top level)" : path_) : field(key), message, source_);
}

void Object::only(std::initializer_list<const char*> keys) const {
  for (auto it = v_.begin(); it != v_.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) fail(it.key(), "unknown key (expected one of: " + join_keys(keys) + ")");
  }
}

void Object::header(const std::string& format, int version) const {
  if (!v_.contains("format")) fail("format", "missing (expected \"" + format + "\")");
  const Value& f = v_.at("format");
  if (!f.is_string() || f.get_ref<const std::string&>() != format)
    fail("format", "expected \"" + format + "\", got " + preview(f));
  const long long got =
      integer("version", std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
  if (got != version)
    fail("version",
         "unsupported version " + std::to_string(got) + " (this build reads " + std::to_string(version) + ")");
}

double Object::number(const std::string& key) const { return as_number(at(key), field(key), source_); }
double Object::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

long long Object::integer(const std::string& key, long long lo, long long hi) const {
  return as_integer(at(key), lo, hi, field(key), source_);
}
long long Object::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
  return has(key) ? integer(key, lo, hi) : fallback;
}

bool Object::boolean(const std::string& key) const {
  const Value& v = at(key);
  if (!v.is_boolean()) fail(key, "must be true or false, got " + preview(v));
  return v.get<bool>();
}
bool Object::boolean(const std::string& key, bool fallback) const { return has(key) ? boolean(key) : fallback; }

std::string Object::text(const std::string& key) const {
  const Value& v = at(key);
  if (!v.is_string()) fail(key, "must be a string, got " + preview(v));
  return v.get<std::string>();
}
std::string Object::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<double> Object::numbers(const std::string& key, std::size_t min_size, std::size_t max_size) const {
  return Array(at(key), field(key), source_).numbers(min_size, max_size);
}

Object Object::object(const std::string& key) const { return Object(at(key), field(key), source_); }
Array Object::array(const std::string& key, std::size_t min_size) const {
  return Array(at(key), field(key), source_, min_size);
}

std::string Object::metadata(const std::string& key) const {
  if (!has(key)) return "{}";
  const Value& m = at(key);
  if (!m.is_object()) fail(key, "must be a JSON object, got " + preview(m));
  return m.dump();  // depth-limited by parse(): the dump's recursion is bounded
}

// ------------------------------------------------------------------ Array

Array::Array(const Value& v, std::string path, std::string source, std::size_t min_size)
    : v_(v), path_(std::move(path)), source_(std::move(source)) {
  if (!v_.is_array())
    throw ConfigError(path_,
                      "must be an array" +
                          std::string(min_size ? " of at least " + std::to_string(min_size) + " values" : "") +
                          ", got " + preview(v_),
                      source_);
  if (v_.size() < min_size)
    throw ConfigError(path_, "needs at least " + std::to_string(min_size) + " values, got " + preview(v_), source_);
}

std::string Array::field(std::size_t i) const { return indexed(path_, static_cast<long>(i)); }
double Array::number(std::size_t i) const { return as_number(v_[i], field(i), source_); }
long long Array::integer(std::size_t i, long long lo, long long hi) const {
  return as_integer(v_[i], lo, hi, field(i), source_);
}
Object Array::object(std::size_t i) const { return Object(v_[i], field(i), source_); }
Array Array::array(std::size_t i, std::size_t min_size) const { return Array(v_[i], field(i), source_, min_size); }

std::vector<double> Array::numbers(std::size_t min_size, std::size_t max_size) const {
  if (v_.size() < min_size || v_.size() > max_size)
    throw ConfigError(path_, "expected an array of " + count_text(min_size, max_size) + "numbers, got " + preview(v_),
                      source_);
  std::vector<double> out;
  out.reserve(v_.size());
  for (std::size_t i = 0; i < v_.size(); ++i) out.push_back(number(i));
  return out;
}

}  // namespace harmonav::json
