#include "harmonav/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "harmonav/error.hpp"

namespace harmonav {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("", std::string("cannot open for reading: ") + std::strerror(errno), path);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError("", "read error", path);
  return ss.str();
}

std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  auto too_long = [&](unsigned long long size) {
    return ConfigError("(file)",
                       "is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes) +
                           " bytes for " + kind,
                       path);
  };
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ConfigError("", std::string("cannot open for reading: ") + std::strerror(errno), path);
  const auto size = in.tellg();
  if (size > 0 && static_cast<unsigned long long>(size) > max_bytes)
    throw too_long(static_cast<unsigned long long>(size));
  in.seekg(0);
  std::string text;
  char buffer[1 << 16];
  while (in) {  // a pipe or a file growing meanwhile: stop at the limit, not at the end
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_long(text.size());
  }
  if (in.bad()) throw ConfigError("", "read error", path);
  return text;
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ConfigError("", std::string("cannot create ") + tmp + ": " + std::strerror(errno), path);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw ConfigError("", std::string("write failed: ") + std::strerror(err), path);
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw ConfigError("", std::string("flush failed: ") + std::strerror(err), path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw ConfigError("", std::string("rename failed: ") + std::strerror(err), path);
  }
}

}  // namespace harmonav
