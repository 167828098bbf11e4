// harmonav::robot: the serial link to the robot base (sect. 4.1): requests and
// replies of the wire protocol (docs/protocol.md) over a POSIX serial port
// (termios) -- the board's USB CDC port, a USB-serial adapter on its EUSART, or
// the firmware-in-the-loop bench's pseudo-terminal.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "harmonav/protocol/protocol.hpp"

namespace harmonav::robot {

//! The port failed: it vanished (unplugged, peer closed), or an I/O call failed.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! No valid reply came within the timeout, after every retry.
class LinkTimeout : public LinkError {
 public:
  using LinkError::LinkError;
};

//! The base answered a request with an ERROR frame.
class BaseError : public std::runtime_error {
 public:
  BaseError(std::uint8_t code, std::uint8_t request, const std::string& what)
      : std::runtime_error(what), code_(code), request_(request) {}
  std::uint8_t code() const noexcept { return code_; }        //!< HMV_ERR_*
  std::uint8_t request() const noexcept { return request_; }  //!< type of the failed request
 private:
  std::uint8_t code_, request_;
};

struct SerialLinkParams {
  int baud{115200};           //!< line speed (ignored by USB CDC and ptys)
  double reply_timeout{0.1};  //!< [s] wait for each reply (docs/protocol.md: 50 ms USB, 100 ms adapter)
  int retries{2};             //!< requests sent again after a timeout before LinkTimeout
  void validate() const;      //!< throws ConfigError
};

//! Counters of the link, for logs and diagnostics.
struct LinkStats {
  std::uint64_t requests{0};       //!< requests answered
  std::uint64_t retries{0};        //!< requests sent again after a timeout
  std::uint64_t stale{0};          //!< valid frames that answered nothing outstanding (dropped)
  protocol::ParserStats parser{};  //!< dropped and corrupted frames seen by the parser
};

//! One request at a time, each waiting for its reply (matched by sequence
//! number). Not thread-safe. The destructor closes the port without commands:
//! the base stops the wheels by itself once its command timeout expires.
class SerialLink {
 public:
  //! Opens `path` in raw mode. Throws LinkError when it cannot be opened or set up.
  explicit SerialLink(const std::string& path, SerialLinkParams params = {});
  ~SerialLink();
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  const std::string& path() const noexcept { return path_; }
  const SerialLinkParams& params() const noexcept { return params_; }
  const LinkStats& stats() const noexcept { return stats_; }

  protocol::Version ping();
  //! Wheel commands as pulse offsets [us] from 1500 us, -500..500, positive = forward.
  void set_speed(int left_us, int right_us);
  protocol::Encoders encoders();
  void stop();
  void servo_power(bool on);
  void set_timeout(int timeout_ms);
  protocol::Status status();
  void reset_encoders();

  //! Sends a request and returns its reply (ACK, VERSION, ...). Throws BaseError for
  //! an ERROR reply, LinkTimeout after the retries, LinkError when the port fails.
  protocol::Frame request(protocol::Type type, const std::uint8_t* payload = nullptr, std::uint8_t length = 0);

 private:
  protocol::Frame transact(const protocol::Bytes& frame, std::uint8_t seq, std::uint8_t type);
  void write_all(const protocol::Bytes& frame);
  void expect_ack(const protocol::Frame& reply, protocol::Type request);
  std::uint8_t next_seq() noexcept { return seq_++; }

  std::string path_;
  SerialLinkParams params_;
  int fd_{-1};
  std::uint8_t seq_{1};
  protocol::Parser parser_;
  LinkStats stats_;
};

}  // namespace harmonav::robot
