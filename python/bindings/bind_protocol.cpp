// Bindings of harmonav::protocol: the firmware's own frame codec and parser.
#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/protocol/protocol.hpp"

namespace harmonav::python {

using namespace harmonav::protocol;

namespace {

py::bytes to_bytes(const Bytes& b) { return py::bytes(reinterpret_cast<const char*>(b.begin()), b.size); }

py::bytes payload_of(const Frame& f) { return py::bytes(reinterpret_cast<const char*>(f.payload), f.len); }

template <class T, class Fn>
T decode_or_throw(const Frame& f, Fn fn, const char* what) {
  T out{};
  if (fn(&f, &out) != HMV_ERR_NONE)
    throw ConfigError("frame", std::string("not a valid ") + what + " frame (type " + type_name(f.type) + ", " +
                                   std::to_string(f.len) + " payload bytes)");
  return out;
}

}  // namespace

py::dict parser_stats_dict(const protocol::ParserStats& s, py::dict d) {
  d["frames_ok"] = s.frames_ok;
  d["bytes_skipped"] = s.bytes_skipped;
  d["crc_errors"] = s.crc_errors;
  d["length_errors"] = s.length_errors;
  d["truncated"] = s.truncated;
  d["unknown_type"] = s.unknown_type;
  d["overflows"] = s.overflows;
  return d;
}

py::dict status_dict(const protocol::Status& s) {
  py::dict d;
  d["flags"] = s.flags;
  d["reset_cause"] = s.reset_cause;
  d["timeout_ms"] = s.timeout_ms;
  d["speed_left"] = s.speed_left;
  d["speed_right"] = s.speed_right;
  d["frames_ok"] = s.frames_ok;
  d["frames_bad"] = s.frames_bad;
  d["frames_unknown"] = s.frames_unknown;
  d["timeouts"] = s.timeouts;
  d["boot_id"] = s.boot_id;
  d["rx_overflows"] = s.rx_overflows;
  d["interbyte_ms"] = s.interbyte_ms;
  d["retries"] = s.retries;
  return d;
}

py::tuple version_tuple(const protocol::Version& v) {
  return py::make_tuple(v.protocol, v.fw_major, v.fw_minor, v.transports, v.boot_id);
}

py::tuple encoders_tuple(const protocol::Encoders& e) {
  return py::make_tuple(e.left, e.right, e.timestamp_us, e.boot_id);
}

void bind_protocol(py::module_& m) {
  py::enum_<Type>(m, "Type", "Message types of the wire protocol (docs/protocol.md)")
      .value("ping", Type::ping)
      .value("set_speed", Type::set_speed)
      .value("get_encoders", Type::get_encoders)
      .value("stop", Type::stop)
      .value("servo_power", Type::servo_power)
      .value("set_timeout", Type::set_timeout)
      .value("get_status", Type::get_status)
      .value("reset_encoders", Type::reset_encoders)
      .value("set_interbyte", Type::set_interbyte)
      .value("ack", Type::ack)
      .value("version", Type::version)
      .value("encoders", Type::encoders)
      .value("status", Type::status)
      .value("error", Type::error);

  py::class_<Frame>(m, "Frame", "A decoded frame: type, sequence number and payload")
      .def_readonly("type", &Frame::type)
      .def_readonly("seq", &Frame::seq)
      .def_property_readonly("payload", &payload_of)
      .def("__repr__", [](const Frame& f) {
        return repr_call("Frame", {{"type", type_name(f.type)},
                                   {"seq", std::to_string(f.seq)},
                                   {"payload", py::repr(payload_of(f)).cast<std::string>()}});
      });

  m.def(
      "encode",
      [](Type type, std::uint8_t seq, const py::bytes& payload) {
        const std::string p = payload;
        if (p.size() > HMV_MAX_PAYLOAD)
          throw ConfigError("payload",
                            "at most " + std::to_string(HMV_MAX_PAYLOAD) + " bytes, got " + std::to_string(p.size()));
        const Bytes b =
            encode(type, seq, reinterpret_cast<const std::uint8_t*>(p.data()), static_cast<std::uint8_t>(p.size()));
        return to_bytes(b);
      },
      py::arg("type"), py::arg("seq"), py::arg("payload") = py::bytes(), "one complete frame");
  m.def(
      "encode_set_speed",
      [](std::uint8_t seq, int left, int right) {
        require(left >= HMV_SPEED_MIN && left <= HMV_SPEED_MAX, "left", "must be in -500..500 [us]");
        require(right >= HMV_SPEED_MIN && right <= HMV_SPEED_MAX, "right", "must be in -500..500 [us]");
        return to_bytes(encode_set_speed(seq, static_cast<std::int16_t>(left), static_cast<std::int16_t>(right)));
      },
      py::arg("seq"), py::arg("left"), py::arg("right"));
  m.def(
      "encode_servo_power", [](std::uint8_t seq, bool on) { return to_bytes(encode_servo_power(seq, on)); },
      py::arg("seq"), py::arg("on"));
  m.def(
      "encode_set_timeout",
      [](std::uint8_t seq, int ms) {
        require(ms >= static_cast<int>(HMV_TIMEOUT_MIN_MS) && ms <= static_cast<int>(HMV_TIMEOUT_MAX_MS), "timeout_ms",
                "must be in 20..60000 [ms]");
        return to_bytes(encode_set_timeout(seq, static_cast<std::uint16_t>(ms)));
      },
      py::arg("seq"), py::arg("timeout_ms"));

  py::class_<Parser>(m, "Parser",
                     "The firmware's byte-at-a-time frame parser: drops and counts corrupted, truncated and\n"
                     "unknown frames and resynchronises on the next valid one")
      .def(py::init<>())
      .def(
          "feed",
          [](Parser& p, const py::bytes& data) {
            const std::string s = data;
            std::vector<Frame> out;
            Frame f{};
            for (unsigned char c : s) {
              p.push(c);
              while (p.next(f)) out.push_back(f);
            }
            return out;
          },
          py::arg("data"), "push bytes; returns the frames completed by them")
      .def(
          "flush",
          [](Parser& p) {
            std::vector<Frame> out;
            Frame f{};
            while (p.flush(f)) out.push_back(f);
            return out;
          },
          "after the inter-byte timeout of silence: drop an incomplete frame, return complete ones still buffered")
      .def_property_readonly("pending", &Parser::pending)
      .def_property_readonly("stats", [](const Parser& p) { return parser_stats_dict(p.stats()); })
      .def("reset", &Parser::reset);

  m.def(
      "decode_version",
      [](const Frame& f) { return version_tuple(decode_or_throw<Version>(f, hmv_decode_version, "VERSION")); },
      py::arg("frame"), "(protocol, fw_major, fw_minor, transports, boot_id)");
  m.def(
      "decode_encoders",
      [](const Frame& f) { return encoders_tuple(decode_or_throw<Encoders>(f, hmv_decode_encoders, "ENCODERS")); },
      py::arg("frame"), "(left, right, timestamp_us, boot_id)");
  m.def(
      "decode_status",
      [](const Frame& f) { return status_dict(decode_or_throw<Status>(f, hmv_decode_status, "STATUS")); },
      py::arg("frame"));
  m.def(
      "decode_ack",
      [](const Frame& f) {
        std::uint8_t t = 0;
        if (hmv_decode_ack(&f, &t) != HMV_ERR_NONE) throw ConfigError("frame", "not a valid ACK frame");
        return t;
      },
      py::arg("frame"), "the acknowledged request type");
  m.def(
      "decode_error",
      [](const Frame& f) {
        const auto e = decode_or_throw<hmv_error_t>(f, hmv_decode_error, "ERROR");
        return py::make_tuple(e.code, e.request_type);
      },
      py::arg("frame"), "(code, request_type)");
  m.def("type_name", &type_name, py::arg("type"));
  m.def("error_name", &error_name, py::arg("code"));

  m.attr("PROTOCOL_VERSION") = HMV_PROTOCOL_VERSION;
  m.attr("SPEED_MIN") = HMV_SPEED_MIN;
  m.attr("SPEED_MAX") = HMV_SPEED_MAX;
  m.attr("TIMEOUT_MIN_MS") = HMV_TIMEOUT_MIN_MS;
  m.attr("TIMEOUT_MAX_MS") = HMV_TIMEOUT_MAX_MS;
  m.attr("TIMEOUT_DEFAULT_MS") = HMV_TIMEOUT_DEFAULT_MS;
  m.attr("INTERBYTE_TIMEOUT_MS") = HMV_INTERBYTE_TIMEOUT_MS;
  m.attr("INTERBYTE_DEFAULT_MS") = HMV_INTERBYTE_DEFAULT_MS;
  m.attr("INTERBYTE_MIN_MS") = HMV_INTERBYTE_MIN_MS;
  m.attr("INTERBYTE_MAX_MS") = HMV_INTERBYTE_MAX_MS;
  m.attr("RETRY_WINDOW_MS") = HMV_RETRY_WINDOW_MS;
  m.attr("MAX_FRAME") = HMV_MAX_FRAME;
  m.attr("STATUS_SERVO_POWER") = HMV_STATUS_SERVO_POWER;
  m.attr("STATUS_TIMED_OUT") = HMV_STATUS_TIMED_OUT;
  m.attr("STATUS_ERROR_STOP") = HMV_STATUS_ERROR_STOP;
  m.attr("ERR_BAD_LENGTH") = HMV_ERR_BAD_LENGTH;
  m.attr("ERR_RANGE") = HMV_ERR_RANGE;
  m.attr("ERR_NOT_REQUEST") = HMV_ERR_NOT_REQUEST;
  m.attr("ERR_POWER_OFF") = HMV_ERR_POWER_OFF;
}

}  // namespace harmonav::python
