#include "harmonav/robot/serial_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>

#include "harmonav/error.hpp"

namespace harmonav::robot {

using protocol::Frame;
using protocol::Type;
using Clock = std::chrono::steady_clock;

void SerialLinkParams::validate() const {
  require(baud > 0, "baud", "must be > 0, got " + std::to_string(baud));
  require_positive(reply_timeout, "reply_timeout");
  // a retry must reach the base within its retry window, or it is executed a second time
  require(reply_timeout < HMV_RETRY_WINDOW_MS * 1e-3, "reply_timeout",
          "must be below the base's retry window of " + std::to_string(HMV_RETRY_WINDOW_MS) + " ms [s], got " +
              std::to_string(reply_timeout));
  require(retries >= 0 && retries <= 100, "retries", "must be in 0..100, got " + std::to_string(retries));
}

namespace {

speed_t baud_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      throw ConfigError("baud", "unsupported line speed " + std::to_string(baud));
  }
}

bool vanished_errno(int err) { return err == EIO || err == ENXIO || err == ENODEV || err == EPIPE || err == EBADF; }

std::string range_text(long lo, long hi, const char* unit) {
  return "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + " [" + unit + "], got ";
}

}  // namespace

SerialLink::SerialLink(const std::string& path, SerialLinkParams params) : path_(path), params_(params) {
  params_.validate();
  const speed_t speed = baud_constant(params_.baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw LinkError("cannot open serial port " + path + ": " + std::strerror(errno));
  // This link alone: flock excludes every other harmonav driver (root included), TIOCEXCL other openers.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw LinkError("serial port " + path + " is in use by another process" +
                    (err == EWOULDBLOCK ? std::string() : std::string(": ") + std::strerror(err)));
  }
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw LinkError(path + " is not a serial port: " + std::strerror(err));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw LinkError("cannot configure serial port " + path + ": " + std::strerror(err));
  }
  ::tcflush(fd_, TCIOFLUSH);
  (void)::ioctl(fd_, TIOCEXCL);  // ptys and ttys; not every device node supports it
  // A fresh sequence number for each link: a request of an earlier process is not taken for a retry.
  seq_ = static_cast<std::uint8_t>(std::random_device{}() & 0xFFu);
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialLink::close() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void SerialLink::write_all(const protocol::Bytes& frame) {
  // One write() per frame: the base drops a frame whose bytes are more than 20 ms apart.
  std::size_t done = 0;
  const auto deadline = Clock::now() + std::chrono::duration<double>(params_.reply_timeout);
  while (done < frame.size) {
    const ssize_t n = ::write(fd_, frame.begin() + done, frame.size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    const int err = errno;
    if (n < 0 && (err == EAGAIN || err == EINTR)) {
      if (Clock::now() > deadline) throw LinkTimeout("cannot write to " + path_ + ": the port does not drain");
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 5);
      continue;
    }
    if (n < 0 && vanished_errno(err)) throw LinkError("serial port " + path_ + " vanished: " + std::strerror(err));
    throw LinkError("write to " + path_ + " failed: " + std::strerror(err));
  }
}

Frame SerialLink::transact(const protocol::Bytes& frame, std::uint8_t seq, std::uint8_t type) {
  const std::uint8_t expected = hmv_reply_type(type);
  Frame f{};
  // A frame answering this request, or not; throws for an ERROR reply.
  auto answers = [&](const Frame& r) {
    if (r.seq != seq) {
      count(&LinkStats::stale);
      return false;
    }
    if (r.type == HMV_MSG_ERROR) {
      hmv_error_t e{};
      hmv_decode_error(&r, &e);
      throw BaseError(e.code, e.request_type,
                      "the robot base refused " + protocol::type_name(type) + ": " + protocol::error_name(e.code));
    }
    if (r.type != expected) {
      count(&LinkStats::stale);
      return false;
    }
    return true;
  };
  const auto timeout = std::chrono::duration<double>(params_.reply_timeout);
  for (int attempt = 0; attempt <= params_.retries; ++attempt) {
    if (attempt > 0) count(&LinkStats::retries);
    write_all(frame);
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      if (!backlog_.empty()) {  // bytes that came after the previous reply first
        std::vector<std::uint8_t> bytes;
        bytes.swap(backlog_);
        for (std::size_t i = 0; i < bytes.size(); ++i) {
          parser_.push(bytes[i]);
          while (parser_.next(f))
            if (answers(f)) {
              note_parser();
              backlog_.assign(bytes.begin() + static_cast<std::ptrdiff_t>(i + 1), bytes.end());
              return f;
            }
        }
        continue;
      }
      const auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0.0) break;
      const int wait_ms = static_cast<int>(std::ceil(std::min(left, HMV_INTERBYTE_TIMEOUT_MS * 1e-3) * 1e3));
      pollfd p{fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, wait_ms);
      if (ready < 0) {
        if (errno == EINTR) continue;
        throw LinkError("poll on " + path_ + " failed: " + std::strerror(errno));
      }
      if (ready == 0) {  // silence: a partial frame will not be completed
        while (parser_.flush(f))
          if (answers(f)) {
            note_parser();
            return f;
          }
        continue;
      }
      if (p.revents & POLLNVAL) throw LinkError("serial port " + path_ + " was closed");
      std::uint8_t buf[256];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n == 0 || (p.revents & (POLLHUP | POLLERR) && n < 0)) {
        throw LinkError("serial port " + path_ + " vanished" +
                        (n < 0 ? std::string(": ") + std::strerror(errno) : std::string(" (end of file)")));
      }
      if (n < 0) {
        const int err = errno;
        if (err == EAGAIN || err == EINTR) continue;
        if (vanished_errno(err)) throw LinkError("serial port " + path_ + " vanished: " + std::strerror(err));
        throw LinkError("read from " + path_ + " failed: " + std::strerror(err));
      }
      for (ssize_t i = 0; i < n; ++i) {
        parser_.push(buf[i]);
        while (parser_.next(f))
          if (answers(f)) {
            note_parser();
            // the rest is kept for the next request (a late reply, a frame of the parser's buffer)
            backlog_.insert(backlog_.begin(), buf + i + 1, buf + n);
            return f;
          }
      }
    }
  }
  note_parser();
  throw LinkTimeout("no reply to " + protocol::type_name(type) + " from " + path_ + " within " +
                    std::to_string(static_cast<int>(params_.reply_timeout * 1e3)) + " ms, " +
                    std::to_string(params_.retries + 1) + " tries");
}

Frame SerialLink::request(Type type, const std::uint8_t* payload, std::uint8_t length) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) throw LinkError("the link to " + path_ + " is closed");
  const std::uint8_t seq = next_seq();
  const protocol::Bytes bytes = protocol::encode(type, seq, payload, length);
  if (bytes.size == 0)
    throw ConfigError("payload", "cannot encode a " + protocol::type_name(static_cast<std::uint8_t>(type)) +
                                     " request with " + std::to_string(length) + " payload bytes");
  const Frame reply = transact(bytes, seq, static_cast<std::uint8_t>(type));
  count(&LinkStats::requests);
  return reply;
}

void SerialLink::expect_ack(const Frame& reply, Type request) {
  std::uint8_t acked = 0;
  if (hmv_decode_ack(&reply, &acked) != HMV_ERR_NONE || acked != static_cast<std::uint8_t>(request))
    throw LinkError("the robot base acknowledged the wrong request: expected " +
                    protocol::type_name(static_cast<std::uint8_t>(request)) + ", got " + protocol::type_name(acked));
}

void SerialLink::check_boot(std::uint16_t boot) {
  std::optional<std::uint16_t> before;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    before = boot_;
    boot_ = boot;
    if (before && *before != boot) count(&LinkStats::resets);
  }
  if (before && *before != boot)
    throw BaseReset(*before, boot,
                    "the robot base on " + path_ + " reset (boot " + std::to_string(*before) + " -> " +
                        std::to_string(boot) + "): its encoders, clock and settings restarted, servo power is off");
}

LinkStats SerialLink::stats() const {
  const std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

void SerialLink::count(std::uint64_t LinkStats::*counter) {
  const std::lock_guard<std::mutex> lock(stats_mutex_);
  ++(stats_.*counter);
}

void SerialLink::note_parser() {
  const std::lock_guard<std::mutex> lock(stats_mutex_);
  stats_.parser = parser_.stats();
}

std::optional<std::uint16_t> SerialLink::boot_id() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return boot_;
}

protocol::Version SerialLink::ping() {
  const Frame r = request(Type::ping);
  protocol::Version v{};
  if (hmv_decode_version(&r, &v) != HMV_ERR_NONE) throw LinkError("malformed VERSION reply from " + path_);
  if (v.protocol != HMV_PROTOCOL_VERSION)
    throw LinkError("the robot base on " + path_ + " speaks protocol " + std::to_string(v.protocol) + ", this host " +
                    std::to_string(HMV_PROTOCOL_VERSION) + ": flash the matching firmware");
  check_boot(v.boot_id);
  return v;
}

void SerialLink::set_speed(int left_us, int right_us) {
  require(left_us >= HMV_SPEED_MIN && left_us <= HMV_SPEED_MAX, "left_us",
          range_text(HMV_SPEED_MIN, HMV_SPEED_MAX, "us") + std::to_string(left_us));
  require(right_us >= HMV_SPEED_MIN && right_us <= HMV_SPEED_MAX, "right_us",
          range_text(HMV_SPEED_MIN, HMV_SPEED_MAX, "us") + std::to_string(right_us));
  std::uint8_t payload[4];
  hmv_put_u16(payload, static_cast<std::uint16_t>(static_cast<std::int16_t>(left_us)));
  hmv_put_u16(payload + 2, static_cast<std::uint16_t>(static_cast<std::int16_t>(right_us)));
  expect_ack(request(Type::set_speed, payload, 4), Type::set_speed);
}

protocol::Encoders SerialLink::encoders() {
  const Frame r = request(Type::get_encoders);
  protocol::Encoders e{};
  if (hmv_decode_encoders(&r, &e) != HMV_ERR_NONE) throw LinkError("malformed ENCODERS reply from " + path_);
  check_boot(e.boot_id);
  return e;
}

void SerialLink::stop() { expect_ack(request(Type::stop), Type::stop); }

void SerialLink::servo_power(bool on) {
  const std::uint8_t payload = on ? 1 : 0;
  expect_ack(request(Type::servo_power, &payload, 1), Type::servo_power);
}

void SerialLink::set_timeout(int timeout_ms) {
  require(timeout_ms >= static_cast<int>(HMV_TIMEOUT_MIN_MS) && timeout_ms <= static_cast<int>(HMV_TIMEOUT_MAX_MS),
          "timeout_ms", range_text(HMV_TIMEOUT_MIN_MS, HMV_TIMEOUT_MAX_MS, "ms") + std::to_string(timeout_ms));
  std::uint8_t payload[2];
  hmv_put_u16(payload, static_cast<std::uint16_t>(timeout_ms));
  expect_ack(request(Type::set_timeout, payload, 2), Type::set_timeout);
}

protocol::Status SerialLink::status() {
  const Frame r = request(Type::get_status);
  protocol::Status s{};
  if (hmv_decode_status(&r, &s) != HMV_ERR_NONE) throw LinkError("malformed STATUS reply from " + path_);
  check_boot(s.boot_id);
  return s;
}

void SerialLink::reset_encoders() { expect_ack(request(Type::reset_encoders), Type::reset_encoders); }

void SerialLink::set_interbyte(int interbyte_ms) {
  require(
      interbyte_ms >= static_cast<int>(HMV_INTERBYTE_MIN_MS) && interbyte_ms <= static_cast<int>(HMV_INTERBYTE_MAX_MS),
      "interbyte_ms", range_text(HMV_INTERBYTE_MIN_MS, HMV_INTERBYTE_MAX_MS, "ms") + std::to_string(interbyte_ms));
  std::uint8_t payload[2];
  hmv_put_u16(payload, static_cast<std::uint16_t>(interbyte_ms));
  expect_ack(request(Type::set_interbyte, payload, 2), Type::set_interbyte);
}

}  // namespace harmonav::robot
