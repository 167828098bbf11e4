// harmonav: the one way every file of the project is read as JSON.
//
// Controllers, pairs, worlds, cameras and robot files all go through parse()
// and the Object reader below, so that they share one set of rules:
//   - the text is at most kMaxJsonBytes long and nests at most kMaxJsonDepth
//     levels deep, checked while parsing, before anything recursive runs;
//   - a key given twice in one object is refused (no silent "last one wins");
//   - integers are range-checked before they are narrowed (no wrap at 2^32);
//   - keys a reader does not know are refused, naming the keys it knows
//     (free-form data lives under "metadata");
//   - every error is a ConfigError naming the file, the field and the value,
//     the value shown by preview() (short, whatever the size of the value).
// Core sources only: this header includes nlohmann/json.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "harmonav/error.hpp"

namespace harmonav::json {

using Value = nlohmann::json;

constexpr int kMaxJsonDepth = 64;                           //!< nesting levels (objects and arrays)
constexpr std::size_t kMaxJsonBytes = 64u * 1024u * 1024u;  //!< [bytes] of JSON text

//! Parses JSON text under the rules above. `source` names the file (or other
//! origin) in errors. Throws ConfigError.
Value parse(const std::string& text, const std::string& source = {});

//! Reads a file (at most kMaxJsonBytes) and parses it; errors name the file.
Value parse_file(const std::string& path);

//! `text` must be a JSON object (the rules above apply); errors name `field`.
Value parse_object(const std::string& text, const std::string& field);

//! `text` must be a JSON object (the rules above apply); returns it compacted.
//! For metadata strings handed in from outside (Python, the command line).
std::string canonical_object(const std::string& text, const std::string& field);

//! A short description of a value for messages: scalars as JSON (strings and
//! numbers cut at about 40 characters), containers as "an array of 3 values".
std::string preview(const Value& v);

//! Runs fn; a ConfigError it throws without a source gets `source`.
template <class Fn>
auto with_source(const std::string& source, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const ConfigError& e) {
    if (!e.source().empty() || source.empty()) throw;
    throw ConfigError(e.field(), e.message(), source);
  }
}

//! Runs fn; the field of a ConfigError it throws is qualified by `prefix`
//! ("gain" in "adaptation" becomes "adaptation.gain").
template <class Fn>
auto within(const std::string& prefix, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const ConfigError& e) {
    const std::string& f = e.field();
    if (prefix.empty() || f.rfind(prefix, 0) == 0) throw;  // nothing to add, or already qualified
    throw ConfigError(f.empty() ? prefix : (f[0] == '[' ? prefix + f : prefix + "." + f), e.message(), e.source());
  }
}

class Array;

//! A JSON object being read at `path` of file `source`; every check names both.
class Object {
 public:
  Object(const Value& v, std::string path, std::string source);

  const std::string& path() const noexcept { return path_; }
  const std::string& source() const noexcept { return source_; }
  const Value& raw() const noexcept { return v_; }
  //! The field name of `key` under this object ("inputs[0].gain").
  std::string field(const std::string& key) const;
  //! Present and not null.
  bool has(const std::string& key) const;
  //! The value of a required key.
  const Value& at(const std::string& key) const;
  //! Refuses keys not in `keys`, naming the ones allowed.
  void only(std::initializer_list<const char*> keys) const;
  //! "format" must be `format` and "version" an integer equal to `version`.
  void header(const std::string& format, int version) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  //! An integer in [lo, hi]; a float with an integral value is accepted (as JSON Schema does).
  long long integer(const std::string& key, long long lo, long long hi) const;
  long long integer(const std::string& key, long long fallback, long long lo, long long hi) const;
  int int_value(const std::string& key, int lo = std::numeric_limits<int>::min(),
                int hi = std::numeric_limits<int>::max()) const {
    return static_cast<int>(integer(key, lo, hi));
  }
  int int_value(const std::string& key, int fallback, int lo, int hi) const {
    return static_cast<int>(integer(key, fallback, lo, hi));
  }
  bool boolean(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  //! An array of numbers with min_size..max_size elements.
  std::vector<double> numbers(const std::string& key, std::size_t min_size = 0,
                              std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;
  Object object(const std::string& key) const;
  Array array(const std::string& key, std::size_t min_size = 0) const;
  //! The "metadata" object as compact text; "{}" when absent or null.
  std::string metadata(const std::string& key = "metadata") const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const Value& v_;
  std::string path_, source_;
};

//! A JSON array being read at `path` of file `source`.
class Array {
 public:
  Array(const Value& v, std::string path, std::string source, std::size_t min_size = 0);
  std::size_t size() const noexcept { return v_.size(); }
  const std::string& path() const noexcept { return path_; }
  const std::string& source() const noexcept { return source_; }
  const Value& operator[](std::size_t i) const { return v_[i]; }
  std::string field(std::size_t i) const;
  double number(std::size_t i) const;
  long long integer(std::size_t i, long long lo, long long hi) const;
  Object object(std::size_t i) const;
  Array array(std::size_t i, std::size_t min_size = 0) const;
  std::vector<double> numbers(std::size_t min_size = 0,
                              std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;

 private:
  const Value& v_;
  std::string path_, source_;
};

//! Checks on one value, naming `field` and `source`.
double as_number(const Value& v, const std::string& field, const std::string& source = {});
long long as_integer(const Value& v, long long lo, long long hi, const std::string& field,
                     const std::string& source = {});

}  // namespace harmonav::json
