// harmonav: errors shared by every namespace.
//
// Two faces for errors: set-up and file loading throw ConfigError, whose
// message names the offending field and value; real-time calls (a controller
// step, a frame through the pipeline) are noexcept and return a status.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace harmonav {

//! A bad setting, parameter or file. `field()` names what was wrong
//! (for instance "inputs[0].peaks[2]"); `what()` is "field: message".
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(const std::string& field, const std::string& message, const std::string& source = {})
      : std::invalid_argument((source.empty() ? std::string() : source + ": ") +
                              (field.empty() ? message : field + ": " + message)),
        field_(field),
        message_(message),
        source_(source) {}
  //! The offending field, for instance "inputs[0].peaks[2]".
  const std::string& field() const noexcept { return field_; }
  //! What is wrong with it.
  const std::string& message() const noexcept { return message_; }
  //! The file (or other source) it came from, if any.
  const std::string& source() const noexcept { return source_; }

 private:
  std::string field_, message_, source_;
};

namespace detail {

template <class T>
std::string to_text(const T& value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

//! Shortest text that reads back as the same double.
inline std::string to_text(double value) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

//! `value` with `decimals` digits after the point (a position in a message: millimetres, 3).
inline std::string fixed(double value, int decimals) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) return to_text(value);  // beyond 1e60 or so: the shortest form
  return std::string(buf, res.ptr);
}

//! The first `n` bytes of `s`, not cutting a UTF-8 character in two (messages stay valid text).
inline std::string cut_utf8(std::string_view s, std::size_t n) {
  if (s.size() <= n) return std::string(s);
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // a continuation byte
  return std::string(s.substr(0, n));
}

}  // namespace detail

//! Throws ConfigError(field, message) unless `condition` holds.
inline void require(bool condition, const std::string& field, const std::string& message) {
  if (!condition) throw ConfigError(field, message);
}

//! Throws unless `value` is finite (not NaN, not infinite).
inline void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw ConfigError(field, "must be finite, got " + detail::to_text(value));
}

//! Throws unless `value` is finite and strictly positive.
inline void require_positive(double value, const std::string& field) {
  require_finite(value, field);
  if (!(value > 0.0)) throw ConfigError(field, "must be > 0, got " + detail::to_text(value));
}

//! Throws unless `value` is finite and >= 0.
inline void require_non_negative(double value, const std::string& field) {
  require_finite(value, field);
  if (!(value >= 0.0)) throw ConfigError(field, "must be >= 0, got " + detail::to_text(value));
}

//! Throws unless lo <= value <= hi (and value is finite).
inline void require_in_range(double value, double lo, double hi, const std::string& field) {
  require_finite(value, field);
  if (!(value >= lo && value <= hi))
    throw ConfigError(
        field, "must lie in [" + detail::to_text(lo) + ", " + detail::to_text(hi) + "], got " + detail::to_text(value));
}

//! A size in bytes for messages: "512 B", "3.2 MiB", "5.4 GiB".
inline std::string byte_text(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 5) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

//! Resource limits, checked before anything is allocated: throws ConfigError(field,
//! "<what> would take <bytes>, more than the limit of <limit>") unless bytes <= limit.
inline void require_memory(double bytes, double limit, const std::string& field, const std::string& what) {
  if (!(bytes <= limit))
    throw ConfigError(field, what + " would take " + byte_text(bytes) + ", more than the limit of " + byte_text(limit));
}

//! Index-qualified field name: indexed("peaks", 2) == "peaks[2]".
inline std::string indexed(const std::string& field, long index) { return field + "[" + std::to_string(index) + "]"; }

}  // namespace harmonav
