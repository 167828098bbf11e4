#include "harmonav/protocol/protocol.hpp"

#include <cstdio>

namespace harmonav::protocol {

std::string type_name(std::uint8_t type) {
  switch (type) {
    case HMV_MSG_PING:
      return "PING";
    case HMV_MSG_SET_SPEED:
      return "SET_SPEED";
    case HMV_MSG_GET_ENCODERS:
      return "GET_ENCODERS";
    case HMV_MSG_STOP:
      return "STOP";
    case HMV_MSG_SERVO_POWER:
      return "SERVO_POWER";
    case HMV_MSG_SET_TIMEOUT:
      return "SET_TIMEOUT";
    case HMV_MSG_GET_STATUS:
      return "GET_STATUS";
    case HMV_MSG_RESET_ENCODERS:
      return "RESET_ENCODERS";
    case HMV_MSG_SET_INTERBYTE:
      return "SET_INTERBYTE";
    case HMV_MSG_ACK:
      return "ACK";
    case HMV_MSG_VERSION:
      return "VERSION";
    case HMV_MSG_ENCODERS:
      return "ENCODERS";
    case HMV_MSG_STATUS:
      return "STATUS";
    case HMV_MSG_ERROR:
      return "ERROR";
    default: {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02X", type);
      return buf;
    }
  }
}

std::string error_name(std::uint8_t code) {
  switch (code) {
    case HMV_ERR_NONE:
      return "NONE";
    case HMV_ERR_BAD_LENGTH:
      return "BAD_LENGTH";
    case HMV_ERR_RANGE:
      return "RANGE";
    case HMV_ERR_NOT_REQUEST:
      return "NOT_REQUEST";
    case HMV_ERR_POWER_OFF:
      return "POWER_OFF";
    default:
      return "error " + std::to_string(code);
  }
}

Bytes encode(Type type, std::uint8_t seq, const std::uint8_t* payload, std::uint8_t length) noexcept {
  Bytes b;
  b.size = hmv_encode(b.data.data(), static_cast<std::uint8_t>(b.data.size()), static_cast<std::uint8_t>(type), seq,
                      payload, length);
  return b;
}

Bytes encode_set_speed(std::uint8_t seq, std::int16_t left, std::int16_t right) noexcept {
  Bytes b;
  b.size = hmv_encode_set_speed(b.data.data(), static_cast<std::uint8_t>(b.data.size()), seq, left, right);
  return b;
}

Bytes encode_servo_power(std::uint8_t seq, bool on) noexcept {
  Bytes b;
  b.size = hmv_encode_servo_power(b.data.data(), static_cast<std::uint8_t>(b.data.size()), seq, on ? 1 : 0);
  return b;
}

Bytes encode_set_timeout(std::uint8_t seq, std::uint16_t timeout_ms) noexcept {
  Bytes b;
  b.size = hmv_encode_set_timeout(b.data.data(), static_cast<std::uint8_t>(b.data.size()), seq, timeout_ms);
  return b;
}

}  // namespace harmonav::protocol
