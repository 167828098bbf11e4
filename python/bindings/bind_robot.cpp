// Bindings of harmonav::robot.
#include "harmonav/error.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/serial_link.hpp"
#include "harmonav/robot/servo.hpp"
#include "harmonav/robot/wheels.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::robot;

namespace {

//! A SerialLink request run without the GIL, its reply converted to Python with it.
template <class R, class Convert>
auto released(R (SerialLink::*request)(), Convert convert) {
  return [request, convert](SerialLink& link) {
    R reply{};
    {
      py::gil_scoped_release release;
      reply = (link.*request)();
    }
    return convert(reply);
  };
}

// The link's errors as Python exceptions: LinkError (an OSError) > LinkTimeout; BaseError (a
// RuntimeError) with .code and .request; BaseReset (a RuntimeError) with .previous_boot and .current_boot.
void bind_serial_link(py::module_& m) {
  static py::handle link_error = py::exception<LinkError>(m, "LinkError", PyExc_OSError).release();
  static py::handle link_timeout = py::exception<LinkTimeout>(m, "LinkTimeout", link_error.ptr()).release();
  static py::handle base_error = py::exception<BaseError>(m, "BaseError", PyExc_RuntimeError).release();
  static py::handle base_reset = py::exception<BaseReset>(m, "BaseReset", PyExc_RuntimeError).release();
  link_error.attr("__doc__") =
      "The serial port failed: it vanished (unplugged, peer closed), is in use, or an I/O call failed";
  link_timeout.attr("__doc__") = "No valid reply came within the reply timeout, after every retry";
  base_error.attr("__doc__") =
      "The base answered with an ERROR frame; .code is one of protocol.ERR_*, .request the request type";
  base_reset.attr("__doc__") =
      "The base reset (its boot identifier changed): encoders, clock and settings restarted, servo power off;\n"
      ".previous_boot and .current_boot are the two identifiers";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const LinkTimeout& e) {
      PyErr_SetString(link_timeout.ptr(), e.what());
    } catch (const LinkError& e) {
      PyErr_SetString(link_error.ptr(), e.what());
    } catch (const BaseError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(base_error)(e.what());
      exc.attr("code") = e.code();
      exc.attr("request") = e.request();
      PyErr_SetObject(base_error.ptr(), exc.ptr());
    } catch (const BaseReset& e) {
      py::object exc = py::reinterpret_borrow<py::object>(base_reset)(e.what());
      exc.attr("previous_boot") = e.previous_boot();
      exc.attr("current_boot") = e.current_boot();
      PyErr_SetObject(base_reset.ptr(), exc.ptr());
    }
  });

  ParamsBinder<SerialLinkParams>(m, "SerialLinkParams", "The serial link's settings")
      .field("baud", &SerialLinkParams::baud, "line speed (ignored by USB CDC and ptys)")
      .field("reply_timeout", &SerialLinkParams::reply_timeout, "[s] wait for each reply")
      .field("retries", &SerialLinkParams::retries, "requests sent again after a timeout before LinkTimeout")
      .done();

  using Guard = py::call_guard<py::gil_scoped_release>;
  py::class_<SerialLink>(m, "SerialLink",
                         "The robot base on a serial port (robot::SerialLink): one request at a time, each waiting\n"
                         "for its reply; retries with the same sequence number; the port opened exclusively;\n"
                         "BaseReset when the base's boot identifier changes. Safe to share between threads\n"
                         "(requests are serialised); the GIL is released while waiting for the base.")
      .def(py::init<const std::string&, SerialLinkParams>(), py::arg("path"), py::arg("params") = SerialLinkParams{},
           Guard())
      .def_property_readonly("path", &SerialLink::path)
      .def_property_readonly("params", &SerialLink::params)
      .def_property_readonly("boot_id", &SerialLink::boot_id, "the base's boot identifier, once a reply carried it")
      .def_property_readonly(
          "stats",
          [](const SerialLink& l) {
            const LinkStats s = l.stats();
            py::dict d;
            d["requests"] = s.requests;
            d["retries"] = s.retries;
            d["stale"] = s.stale;
            d["resets"] = s.resets;
            return parser_stats_dict(s.parser, d);
          },
          "requests answered, retries, stale replies, resets seen, and the parser's counters")
      .def("ping", released(&SerialLink::ping, version_tuple), "(protocol, fw_major, fw_minor, transports, boot_id)")
      .def("set_speed", &SerialLink::set_speed, py::arg("left_us"), py::arg("right_us"), Guard(),
           "wheel commands as pulse offsets [us] from 1500 us, positive = forward")
      .def("encoders", released(&SerialLink::encoders, encoders_tuple), "(left, right, timestamp_us, boot_id)")
      .def("stop", &SerialLink::stop, Guard())
      .def("servo_power", &SerialLink::servo_power, py::arg("on"), Guard())
      .def("set_timeout", &SerialLink::set_timeout, py::arg("timeout_ms"), Guard())
      .def("set_interbyte", &SerialLink::set_interbyte, py::arg("interbyte_ms"), Guard())
      .def("status", released(&SerialLink::status, status_dict), "the STATUS reply's fields")
      .def("reset_encoders", &SerialLink::reset_encoders, Guard())
      .def("close", &SerialLink::close, Guard(),
           "closes the port now (without commands: the base stops by its command timeout); later requests raise "
           "LinkError")
      .def(
          "request",
          [](SerialLink& l, protocol::Type type, const py::bytes& payload) {
            const std::string p = payload;
            if (p.size() > HMV_MAX_PAYLOAD)
              throw ConfigError(
                  "payload", "at most " + std::to_string(HMV_MAX_PAYLOAD) + " bytes, got " + std::to_string(p.size()));
            py::gil_scoped_release release;
            return l.request(type, reinterpret_cast<const std::uint8_t*>(p.data()),
                             static_cast<std::uint8_t>(p.size()));
          },
          py::arg("type"), py::arg("payload") = py::bytes(), "sends one request and returns its reply frame")
      .def("__repr__", [](const SerialLink& l) {
        return repr_call("SerialLink", {{"path", py::repr(py::str(l.path())).cast<std::string>()}});
      });
}

}  // namespace

void bind_robot(py::module_& m) {
  ParamsBinder<ServoCalibration>(m, "ServoCalibration",
                                 "Continuous-rotation RC servo wheels: wheel speed <-> pulse offset from neutral")
      .field("max_speed", &ServoCalibration::max_speed, "wheel rim speed at saturation_us [m/s]")
      .field("deadband_us", &ServoCalibration::deadband_us, "|offset| below which the wheel stands [us]")
      .field("saturation_us", &ServoCalibration::saturation_us, "|offset| from which the wheel turns at max_speed [us]")
      .done()
      .def("offset_for", &ServoCalibration::offset_for, py::arg("wheel_speed"), "pulse offset [us] for a speed [m/s]")
      .def("speed_for", &ServoCalibration::speed_for, py::arg("offset_us"), "wheel speed [m/s] for an offset [us]");
  py::enum_<BeyondNinety>(m, "BeyondNinety", "Algorithm 3 beyond 90 degrees of heading error")
      .value("spin_in_place", BeyondNinety::spin_in_place)
      .value("pivot", BeyondNinety::pivot)
      .value("stop", BeyondNinety::stop);
  py::enum_<WheelAction>(m, "WheelAction")
      .value("stop", WheelAction::stop)
      .value("straight", WheelAction::straight)
      .value("turn_left", WheelAction::turn_left)
      .value("turn_right", WheelAction::turn_right)
      .value("spin_left", WheelAction::spin_left)
      .value("spin_right", WheelAction::spin_right);
  ParamsBinder<WheelParams>(m, "WheelParams", "Wheel mapping of Algorithm 3")
      .field("wheel_base", &WheelParams::wheel_base, "[m]")
      .field("max_wheel_speed", &WheelParams::max_wheel_speed, "[m/s]")
      .field("straight_band", &WheelParams::straight_band, "[rad] (10 degrees)")
      .field("turn_limit", &WheelParams::turn_limit, "[rad] (90 degrees)")
      .field("beyond", &WheelParams::beyond)
      .field("spin_speed_ratio", &WheelParams::spin_speed_ratio)
      .done();
  py::class_<SpeedHeading>(m, "SpeedHeading", "eq. 24: V and phi")
      .def_readonly("speed", &SpeedHeading::speed)
      .def_readonly("heading", &SpeedHeading::heading)
      .def("__repr__", [](const SpeedHeading& s) {
        return repr_call("SpeedHeading", {{"speed", pyrepr_double(s.speed)}, {"heading", pyrepr_double(s.heading)}});
      });
  m.def("speed_heading", &speed_heading, py::arg("u_x"), py::arg("u_y"), "eq. 24: V = |u|, phi = atan2(u_y, u_x)");
  py::class_<WheelSpeeds>(m, "WheelSpeeds")
      .def(py::init([](double l, double r, WheelAction a) {
             return WheelSpeeds{l, r, a};
           }),
           py::kw_only(), py::arg("left") = 0.0, py::arg("right") = 0.0, py::arg("action") = WheelAction::stop)
      .def_readwrite("left", &WheelSpeeds::left)
      .def_readwrite("right", &WheelSpeeds::right)
      .def_readwrite("action", &WheelSpeeds::action)
      .def("__repr__", [](const WheelSpeeds& w) {
        return repr_call("WheelSpeeds", {{"left", pyrepr_double(w.left)},
                                         {"right", pyrepr_double(w.right)},
                                         {"action", "WheelAction." + to_string(w.action)}});
      });
  m.def("wheel_speeds", &wheel_speeds, py::arg("speed"), py::arg("heading_error"),
        py::arg_v("params", WheelParams{}, "WheelParams()"), "Algorithm 3: (V, dphi) -> V_L, V_R");
  py::class_<BodyVelocity>(m, "BodyVelocity")
      .def_readonly("v", &BodyVelocity::v)
      .def_readonly("omega", &BodyVelocity::omega)
      .def("__repr__", [](const BodyVelocity& b) {
        return repr_call("BodyVelocity", {{"v", pyrepr_double(b.v)}, {"omega", pyrepr_double(b.omega)}});
      });
  m.def("body_velocity", &body_velocity, py::arg("wheels"), py::arg("wheel_base"));
  m.def("wrap_angle", &wrap_angle, py::arg("angle"), "Angle wrapped to (-pi, pi]");

  py::enum_<OdometryFormula>(m, "OdometryFormula")
      .value("general", OdometryFormula::general)
      .value("published", OdometryFormula::published);
  ParamsBinder<OdometryParams>(m, "OdometryParams", "Encoder odometry of eq. 25")
      .field("formula", &OdometryParams::formula)
      .field("pulses_per_turn", &OdometryParams::pulses_per_turn)
      .field("wheel_radius", &OdometryParams::wheel_radius, "[m]")
      .field("wheel_base", &OdometryParams::wheel_base, "[m]")
      .field("published_angle_per_pulse", &OdometryParams::published_angle_per_pulse, "[rad]")
      .field("published_distance_per_pulse", &OdometryParams::published_distance_per_pulse)
      .done()
      .def_property_readonly("distance_per_pulse", &OdometryParams::distance_per_pulse);
  py::class_<Odometry>(m, "Odometry", "Dead reckoning from encoder increments (eq. 25)")
      .def(py::init<OdometryParams, sim::Pose>(), py::arg_v("params", OdometryParams{}, "OdometryParams()"),
           py::arg_v("start", sim::Pose{}, "Pose()"))
      .def("update", &Odometry::update, py::arg("dp_left"), py::arg("dp_right"))
      .def_property_readonly("pose", &Odometry::pose)
      .def("reset", &Odometry::reset, py::arg("pose"))
      .def_property_readonly("params", &Odometry::params);
  ParamsBinder<EncoderParams>(m, "EncoderParams", "Simulated wheel encoders")
      .field("quantise", &EncoderParams::quantise)
      .field("slip_std", &EncoderParams::slip_std)
      .field("seed", &EncoderParams::seed)
      .done();
  py::class_<Encoders>(m, "Encoders", "Simulated wheel encoders counting pulses")
      .def(py::init<double, EncoderParams>(), py::arg("distance_per_pulse"),
           py::arg_v("params", EncoderParams{}, "EncoderParams()"))
      .def(
          "advance",
          [](Encoders& e, double l, double r) {
            double dl = 0, dr = 0;
            e.advance(l, r, dl, dr);
            return py::make_tuple(dl, dr);
          },
          py::arg("left_travel"), py::arg("right_travel"), "Rim travel [m] -> pulse increments (left, right)")
      .def_property_readonly("left_count", &Encoders::left_count)
      .def_property_readonly("right_count", &Encoders::right_count);

  bind_serial_link(m);
}

}  // namespace harmonav::python
