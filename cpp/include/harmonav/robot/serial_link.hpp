// harmonav::robot: the serial link to the robot base (sect. 4.1): requests and
// replies of the wire protocol (docs/protocol.md) over a POSIX serial port
// (termios) -- the board's USB CDC port, a USB-serial adapter on its EUSART, or
// the firmware-in-the-loop bench's pseudo-terminal.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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

//! The base reset since the link last heard from it (brown-out, watchdog, reset pin, power): its boot
//! identifier changed. Its encoder counts and clock restarted at 0, its servo power is off and its timeouts
//! are the defaults again. The link takes the new boot identifier as the current one, so the next request
//! goes through; what to make of the lost state is the caller's decision.
class BaseReset : public std::runtime_error {
 public:
  BaseReset(std::uint16_t previous, std::uint16_t current, const std::string& what)
      : std::runtime_error(what), previous_(previous), current_(current) {}
  std::uint16_t previous_boot() const noexcept { return previous_; }
  std::uint16_t current_boot() const noexcept { return current_; }

 private:
  std::uint16_t previous_, current_;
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
  double reply_timeout{0.1};  //!< [s] wait for each reply (docs/protocol.md), below the base's 1 s retry window
  int retries{2};             //!< requests sent again after a timeout before LinkTimeout
  void validate() const;      //!< throws ConfigError
};

//! Counters of the link, for logs and diagnostics.
struct LinkStats {
  std::uint64_t requests{0};       //!< requests answered
  std::uint64_t retries{0};        //!< requests sent again after a timeout
  std::uint64_t stale{0};          //!< valid frames that answered nothing outstanding (dropped)
  std::uint64_t resets{0};         //!< base resets detected (BaseReset thrown)
  protocol::ParserStats parser{};  //!< dropped and corrupted frames seen by the parser
};

//! One request at a time, each waiting for its reply (matched by sequence number); a
//! request that times out is sent again unchanged (same sequence number: the base answers
//! a retry from its last reply without executing it twice). The port is opened for this
//! link alone (TIOCEXCL and an exclusive flock: a second SerialLink, a harmonav.robot.Robot
//! or a terminal program cannot take it meanwhile). Bytes that arrive after a reply are
//! kept for the next request. Every VERSION, ENCODERS and STATUS reply is checked
//! against the base's boot identifier: a change throws BaseReset.
//! Safe to share between threads: requests are serialised by a mutex. The destructor
//! closes the port without commands: the base stops the wheels by itself once its
//! command timeout expires.
class SerialLink {
 public:
  //! Opens `path` in raw mode. Throws LinkError when it cannot be opened or set up.
  explicit SerialLink(const std::string& path, SerialLinkParams params = {});
  ~SerialLink();
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  //! Closes the port now (waits for a request in progress); later requests throw LinkError.
  void close();

  const std::string& path() const noexcept { return path_; }
  const SerialLinkParams& params() const noexcept { return params_; }
  //! A snapshot of the counters (safe while another thread waits for a reply).
  LinkStats stats() const;

  protocol::Version ping();
  //! Wheel commands as pulse offsets [us] from 1500 us, -500..500, positive = forward.
  void set_speed(int left_us, int right_us);
  protocol::Encoders encoders();
  void stop();
  void servo_power(bool on);
  void set_timeout(int timeout_ms);
  protocol::Status status();
  void reset_encoders();
  //! The base's inter-byte timeout [ms] (HMV_INTERBYTE_MIN_MS..HMV_INTERBYTE_MAX_MS).
  void set_interbyte(int interbyte_ms);
  //! The base's boot identifier, once a reply carried it.
  std::optional<std::uint16_t> boot_id() const;

  //! Sends a request and returns its reply (ACK, VERSION, ...). Throws BaseError for
  //! an ERROR reply, LinkTimeout after the retries, LinkError when the port fails.
  protocol::Frame request(protocol::Type type, const std::uint8_t* payload = nullptr, std::uint8_t length = 0);

 private:
  protocol::Frame transact(const protocol::Bytes& frame, std::uint8_t seq, std::uint8_t type);
  void write_all(const protocol::Bytes& frame);
  void expect_ack(const protocol::Frame& reply, protocol::Type request);
  void check_boot(std::uint16_t boot);
  std::uint8_t next_seq() noexcept { return seq_++; }
  void count(std::uint64_t LinkStats::*counter);
  void note_parser();

  std::string path_;
  SerialLinkParams params_;
  int fd_{-1};
  std::uint8_t seq_{1};
  protocol::Parser parser_;
  std::vector<std::uint8_t> backlog_;  //!< bytes read after the last reply, parsed at the next request
  std::optional<std::uint16_t> boot_;
  LinkStats stats_;
  mutable std::mutex mutex_;        //!< one request at a time; boot_
  mutable std::mutex stats_mutex_;  //!< stats_
};

}  // namespace harmonav::robot
