// harmonav::protocol: the wire protocol between the navigation host and the
// robot base, for C++ (sect. 4.1; docs/protocol.md).
//
// A thin layer over firmware/protocol/hmv_protocol.h, the one source of truth
// shared with the firmware: the frames are encoded and parsed by the same C
// code that runs on the PIC18F4550.
#pragma once

#include <hmv_protocol.h>

#include <array>
#include <cstdint>
#include <string>

namespace harmonav::protocol {

using Frame = hmv_frame_t;
using Version = hmv_version_t;
using Encoders = hmv_encoders_t;
using Status = hmv_status_t;
using ParserStats = hmv_parser_stats_t;

enum class Type : std::uint8_t {
  ping = HMV_MSG_PING,
  set_speed = HMV_MSG_SET_SPEED,
  get_encoders = HMV_MSG_GET_ENCODERS,
  stop = HMV_MSG_STOP,
  servo_power = HMV_MSG_SERVO_POWER,
  set_timeout = HMV_MSG_SET_TIMEOUT,
  get_status = HMV_MSG_GET_STATUS,
  reset_encoders = HMV_MSG_RESET_ENCODERS,
  set_interbyte = HMV_MSG_SET_INTERBYTE,
  ack = HMV_MSG_ACK,
  version = HMV_MSG_VERSION,
  encoders = HMV_MSG_ENCODERS,
  status = HMV_MSG_STATUS,
  error = HMV_MSG_ERROR,
};

//! "PING", "SET_SPEED", ... ("0x42" for an unknown type).
std::string type_name(std::uint8_t type);
//! "BAD_LENGTH", "RANGE", ... for an HMV_ERR_* code.
std::string error_name(std::uint8_t code);

//! One encoded frame (at most HMV_MAX_FRAME bytes).
struct Bytes {
  std::array<std::uint8_t, HMV_MAX_FRAME> data{};
  std::uint8_t size{0};
  const std::uint8_t* begin() const noexcept { return data.data(); }
  const std::uint8_t* end() const noexcept { return data.data() + size; }
};

//! A request frame of the given type with its payload (encoded by hmv_encode).
Bytes encode(Type type, std::uint8_t seq, const std::uint8_t* payload = nullptr, std::uint8_t length = 0) noexcept;
Bytes encode_set_speed(std::uint8_t seq, std::int16_t left, std::int16_t right) noexcept;
Bytes encode_servo_power(std::uint8_t seq, bool on) noexcept;
Bytes encode_set_timeout(std::uint8_t seq, std::uint16_t timeout_ms) noexcept;

//! The byte-at-a-time parser of the firmware: resynchronises on the next valid
//! frame after noise, drops and counts corrupted, truncated and unknown frames.
class Parser {
 public:
  Parser() noexcept { hmv_parser_init(&p_); }
  //! Appends one byte; returns false when the oldest buffered byte was lost.
  bool push(std::uint8_t byte) noexcept { return hmv_parser_push(&p_, byte) != 0; }
  //! The next complete valid frame, if any.
  bool next(Frame& out) noexcept { return hmv_parser_next(&p_, &out) != 0; }
  //! After the inter-byte timeout of silence: drops an incomplete frame.
  bool flush(Frame& out) noexcept { return hmv_parser_flush(&p_, &out) != 0; }
  int pending() const noexcept { return hmv_parser_pending(&p_); }
  const ParserStats& stats() const noexcept { return p_.stats; }
  void reset() noexcept { hmv_parser_init(&p_); }

 private:
  hmv_parser_t p_{};
};

}  // namespace harmonav::protocol
