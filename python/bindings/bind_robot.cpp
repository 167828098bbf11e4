// Bindings of harmonav::robot.
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/serial_link.hpp"
#include "harmonav/robot/servo.hpp"
#include "harmonav/robot/wheels.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::robot;

void bind_robot(py::module_& m) {
  ParamsBinder<ServoCalibration>(m, "ServoCalibration",
                                 "Continuous-rotation RC servo wheels: wheel speed <-> pulse offset from neutral")
      .field("max_speed", &ServoCalibration::max_speed, "wheel rim speed at saturation_us [m/s]")
      .field("deadband_us", &ServoCalibration::deadband_us, "|offset| below which the wheel stands [us]")
      .field("saturation_us", &ServoCalibration::saturation_us, "|offset| from which the wheel turns at max_speed [us]")
      .done()
      .def("offset_for", &ServoCalibration::offset_for, py::arg("wheel_speed"), "pulse offset [us] for a speed [m/s]")
      .def("speed_for", &ServoCalibration::speed_for, py::arg("offset_us"), "wheel speed [m/s] for an offset [us]");
  ParamsBinder<SerialLinkParams>(m, "SerialLinkParams", "The serial link to the robot base")
      .field("baud", &SerialLinkParams::baud)
      .field("reply_timeout", &SerialLinkParams::reply_timeout, "[s]")
      .field("retries", &SerialLinkParams::retries)
      .done();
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
}

}  // namespace harmonav::python
