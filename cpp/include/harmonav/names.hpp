// harmonav: the names of enumerations, one table per enumeration.
//
//   enum class Colour { red, green };
//   constexpr NameTable<Colour, 2> colour_names{{{Colour::red, "red"}, {Colour::green, "green"}}};
//   std::string to_string(Colour c) { return colour_names.name(c); }
//   Colour colour_from_string(const std::string& s) { return colour_names.parse(s, "colour", "colour"); }
//
// parse() refuses an unknown name with a ConfigError naming the field, the name given (cut at
// about 40 characters, on a UTF-8 character boundary) and every accepted name.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "harmonav/error.hpp"

namespace harmonav {

template <class E, std::size_t N>
struct NameTable {
  static_assert(N > 0, "a name table needs at least one entry");
  std::array<std::pair<E, const char*>, N> entries;

  //! The name of e; "?" for a value outside the enumeration (a cast integer).
  std::string name(E e) const {
    for (const auto& [value, text] : entries)
      if (value == e) return text;
    return "?";
  }

  //! The value called `text`; throws ConfigError(field, "unknown <what> '<text>' (expected a, b or c)").
  E parse(std::string_view text, const std::string& field, const std::string& what) const {
    for (const auto& [value, name] : entries)
      if (text == name) return value;
    std::string expected;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) expected += i + 1 == N ? " or " : ", ";
      expected += entries[i].second;
    }
    // the name given, cut at 40 bytes on a character boundary ("..." marks the cut)
    const std::string shown = text.size() <= 40 ? std::string(text) : detail::cut_utf8(text, 40) + "...";
    throw ConfigError(field, "unknown " + what + " '" + shown + "' (expected " + expected + ")");
  }
};

}  // namespace harmonav
