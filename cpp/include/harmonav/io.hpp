// harmonav: file helpers shared by every namespace.
#pragma once

#include <cstddef>
#include <string>

namespace harmonav {

//! Reads a whole file; throws ConfigError(path, ...) when it cannot be read.
std::string read_text_file(const std::string& path);

//! Reads a whole file of at most `max_bytes`, refusing a longer one before reading it
//! (and one that grows past the limit while read): ConfigError naming the file, its size,
//! the limit and `kind` ("a JSON file", "a .fis file").
std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& kind);

//! Writes `text` to `path` atomically: a temporary file in the same folder is
//! written, flushed to disk and renamed over `path`, so that a reader sees the
//! old file or the new one, never a half-written one. Throws ConfigError.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace harmonav
