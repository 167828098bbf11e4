// Bindings of harmonav::nav, continued: the simulated robot as a Platform to step call by
// call (SimulatedPlatform), and the navigation loop driven from outside (SteppedPilot),
// for the Gymnasium environment (harmonav.gym).
#include <chrono>
#include <mutex>

#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/simulated_platform.hpp"
#include "harmonav/nav/stepped_pilot.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::nav;

namespace {

//! The simulated robot with the world it moves in, its calls serialised by a mutex (they
//! release the GIL).
class OwnedSimulatedPlatform {
 public:
  OwnedSimulatedPlatform(World world, std::shared_ptr<const vision::CameraModel> camera, const NavConfig& config)
      : world_(std::move(world)), camera_(std::move(camera)) {
    if (!camera_) throw ConfigError("camera", "missing");
    config.validate();
    world_.validate();
    platform_ = std::make_unique<SimulatedPlatform>(world_, camera_, config);
    clearance_ = platform_->min_clearance();
  }

  py::tuple capture() {
    cv::Mat header;
    auto out = new_image(camera_->height(), camera_->width(), 3, header);
    std::string error;
    Outcome outcome = Outcome::error;
    bool ok;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      ok = platform_->capture(header, error, outcome);
    }
    if (!ok) return py::make_tuple(py::none(), outcome, error);
    return py::make_tuple(out, outcome, error);
  }

  DriveResult drive(const robot::WheelSpeeds& wheels, double duration) {
    if (!(duration >= 0.0) || !std::isfinite(duration))
      throw ConfigError("duration", "must be finite and >= 0 [s], got " + detail::to_text(duration));
    if (!std::isfinite(wheels.left) || !std::isfinite(wheels.right))
      throw ConfigError("wheels", "must be finite, got (" + detail::to_text(wheels.left) + ", " +
                                      detail::to_text(wheels.right) + ") [m/s]");
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    StepRecord rec;
    rec.clearance = clearance_;
    const DriveResult d = platform_->drive(wheels, duration, rec);
    clearance_ = rec.clearance;
    return d;
  }

  void wait(double seconds) {
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
      throw ConfigError("seconds", "must be finite and >= 0, got " + detail::to_text(seconds));
    std::lock_guard<std::mutex> lock(mutex_);
    platform_->wait(seconds);
  }

  template <class F>
  auto read(F f) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return f(*platform_);
  }
  double clearance() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return clearance_;
  }
  const World& world() const noexcept { return world_; }

 private:
  World world_;
  std::shared_ptr<const vision::CameraModel> camera_;
  std::unique_ptr<SimulatedPlatform> platform_;
  mutable std::mutex mutex_;
  double clearance_{0.0};
};

}  // namespace

void bind_nav_platform(py::module_& m) {
  py::class_<DriveResult>(m, "DriveResult", "How one drive of a Platform went")
      .def_readonly("ok", &DriveResult::ok, "False: the run ends, for `outcome` and `message`")
      .def_readonly("outcome", &DriveResult::outcome)
      .def_readonly("message", &DriveResult::message)
      .def_readonly("dp_left", &DriveResult::dp_left, "encoder increments over the drive [pulses]")
      .def_readonly("dp_right", &DriveResult::dp_right, "[pulses]")
      .def("__repr__", [](const DriveResult& d) {
        return repr_call("DriveResult", {{"ok", d.ok ? "True" : "False"},
                                         {"outcome", "Outcome." + to_string(d.outcome)},
                                         {"message", pyrepr(d.message)},
                                         {"dp_left", pyrepr_double(d.dp_left)},
                                         {"dp_right", pyrepr_double(d.dp_right)}});
      });

  py::class_<OwnedSimulatedPlatform>(
      m, "SimulatedPlatform",
      "The simulated robot the Navigator drives, to step call by call: the world, the rendered\n"
      "camera, the unicycle of eq. 1 with the wheels held over each drive, collisions of the\n"
      "footprint, encoders. The same code as Navigator.run's platform.\n\n"
      "Safe to share between threads: the calls release the GIL and are serialised.")
      .def(py::init<World, std::shared_ptr<const vision::CameraModel>, const NavConfig&>(), py::arg("world"),
           py::arg("camera"), py::arg_v("config", NavConfig{}, "NavConfig()"),
           "The robot at the world's start, time 0.\n\n"
           "Args:\n"
           "    world: the world (copied).\n"
           "    camera: the camera model the frames are rendered with.\n"
           "    config: uses render, odometry, encoders, wheels.wheel_base, loop.robot_radius and\n"
           "        loop.substeps.\n\n"
           "Raises:\n"
           "    ConfigError: a bad configuration or world.")
      .def("capture", &OwnedSimulatedPlatform::capture,
           "Takes a frame where the robot stands now.\n\n"
           "Returns:\n"
           "    (frame, outcome, message): the BGR frame (H x W x 3 uint8), or None with the\n"
           "    outcome and message that end the run (a non-finite pose).")
      .def("drive", &OwnedSimulatedPlatform::drive, py::arg("wheels"), py::arg("duration"),
           "Holds `wheels`, the wheel speeds (robot.WheelSpeeds, [m/s]), for `duration` [s] (eq. 1, loop.substeps\n"
           "RK4 steps, the footprint checked after each).\n\n"
           "Returns:\n"
           "    DriveResult: ok False on a collision (outcome collision), the encoder increments.\n\n"
           "Raises:\n"
           "    ConfigError: a negative or non-finite duration, non-finite wheel speeds.")
      .def("wait", &OwnedSimulatedPlatform::wait, py::arg("seconds"), "Lets `seconds` pass standing still.")
      .def_property_readonly(
          "time", [](const OwnedSimulatedPlatform& p) { return p.read([](const Platform& s) { return s.time(); }); },
          "time since the start [s]")
      .def_property_readonly(
          "pose",
          [](const OwnedSimulatedPlatform& p) { return p.read([](const Platform& s) { return *s.true_pose(); }); },
          "the true pose")
      .def_property_readonly("clearance", &OwnedSimulatedPlatform::clearance,
                             "footprint clearance at the end of the last drive (at the start: there) [m]")
      .def_property_readonly(
          "min_clearance",
          [](const OwnedSimulatedPlatform& p) {
            return p.read([](const SimulatedPlatform& s) { return s.min_clearance(); });
          },
          "smallest footprint clearance so far [m]")
      .def_property_readonly(
          "path_length",
          [](const OwnedSimulatedPlatform& p) {
            return p.read([](const SimulatedPlatform& s) { return s.path_length(); });
          },
          "travelled [m]")
      .def_property_readonly(
          "collided_with",
          [](const OwnedSimulatedPlatform& p) {
            return p.read([](const SimulatedPlatform& s) { return s.collided_with(); });
          },
          "the obstacle hit (-1: none)")
      .def_property_readonly("world", &OwnedSimulatedPlatform::world, py::return_value_policy::copy);

  m.def(
      "world_mission",
      [](const World& w) {
        const Mission mi = world_mission(w);
        py::dict d;
        d["start"] = mi.start;
        d["goal"] = mi.goal;
        d["goal_tolerance"] = mi.goal_tolerance;
        d["optimal_length"] = mi.optimal_length;
        return d;
      },
      py::arg("world"), "The mission of a world (start, goal, goal_tolerance, optimal_length) as Navigator.run has it");

  py::class_<PlatformCall> call(m, "PlatformCall", "A call of the navigation loop on its platform");
  py::enum_<PlatformCall::Kind>(call, "Kind")
      .value("capture", PlatformCall::Kind::capture)
      .value("drive", PlatformCall::Kind::drive)
      .value("wait", PlatformCall::Kind::wait)
      .value("finished", PlatformCall::Kind::finished);
  call.def_readonly("kind", &PlatformCall::kind)
      .def_readonly("wheels", &PlatformCall::wheels, "drive: the wheel speeds [m/s]")
      .def_readonly("duration", &PlatformCall::duration, "drive, wait [s]")
      .def("__repr__", [](const PlatformCall& c) {
        return repr_call("PlatformCall", {{"kind", "Kind." + to_string(c.kind)},
                                          {"wheels", pyrepr(c.wheels)},
                                          {"duration", pyrepr_double(c.duration)}});
      });

  py::class_<CallAnswer>(m, "CallAnswer", "What came of a platform call, and the platform's state after it")
      .def(py::init([](bool ok, Outcome outcome, std::string message, std::optional<py::array> frame, double dp_left,
                       double dp_right, double clearance, double time, std::optional<sim::Pose> pose,
                       double path_length, double min_clearance, int collided_with) {
             CallAnswer a;
             a.ok = ok;
             a.outcome = outcome;
             a.message = std::move(message);
             if (frame) a.frame = image_view(*frame, "frame").clone();  // the run's thread keeps it
             a.dp_left = dp_left;
             a.dp_right = dp_right;
             a.clearance = clearance;
             a.time = time;
             a.pose = pose;
             a.path_length = path_length;
             a.min_clearance = min_clearance;
             a.collided_with = collided_with;
             return a;
           }),
           py::kw_only(), py::arg("ok") = true, py::arg("outcome") = Outcome::error, py::arg("message") = "",
           py::arg("frame") = py::none(), py::arg("dp_left") = 0.0, py::arg("dp_right") = 0.0,
           py::arg("clearance") = 0.0, py::arg("time") = 0.0, py::arg("pose") = py::none(),
           py::arg("path_length") = 0.0, py::arg("min_clearance") = 0.0, py::arg("collided_with") = -1,
           "ok, outcome, message: capture and drive (ok False ends the run); frame: capture (BGR uint8,\n"
           "copied); dp_left, dp_right [pulses], clearance [m]: drive; time [s], pose (true; None where\n"
           "unknown), path_length [m], min_clearance [m], collided_with: the platform after the call.")
      .def_readonly("ok", &CallAnswer::ok)
      .def_readonly("outcome", &CallAnswer::outcome)
      .def_readonly("message", &CallAnswer::message)
      .def_readonly("time", &CallAnswer::time)
      .def_readonly("pose", &CallAnswer::pose)
      .def("__repr__", [](const CallAnswer& a) {
        return repr_call("CallAnswer", {{"ok", a.ok ? "True" : "False"},
                                        {"time", pyrepr_double(a.time)},
                                        {"pose", a.pose ? pyrepr(*a.pose) : std::string("None")},
                                        {"frame", a.frame.empty() ? std::string("None") : "array(...)"}});
      });

  py::class_<SteppedPilot>(
      m, "SteppedPilot",
      "The navigation loop (the Pilot of Navigator.run, unchanged) on a thread of its own, each of\n"
      "its platform calls handed out by next_call() and answered by answer(): drive the loop from\n"
      "outside, one call at a time (the Gymnasium policy harmonav.gym.PilotPolicy).\n\n"
      "Not for sharing between threads: one owner calls next_call and answer in turn (misuse is\n"
      "refused with RuntimeError, never a data race). next_call waits with the GIL released and\n"
      "raises KeyboardInterrupt on Ctrl-C; close() (also on garbage collection) ends the run.")
      .def(py::init([](const control::ControllerPair& controllers, std::shared_ptr<const vision::CameraModel> camera,
                       const NavConfig& config, const World& world, const CallAnswer& initial) {
             auto pilot = std::make_shared<const Pilot>(controllers, std::move(camera), config);
             return std::make_unique<SteppedPilot>(std::move(pilot), world_mission(world), initial);
           }),
           py::arg("controllers"), py::arg("camera"), py::arg("config"), py::arg("world"), py::arg("initial"),
           "Starts a navigation of `world`'s mission (as Navigator.run).\n\n"
           "Args:\n"
           "    controllers: the x- and y-direction controllers (copied).\n"
           "    camera: the camera model the loop sees the floor with.\n"
           "    config: every stage's parameters, as for Navigator.\n"
           "    world: whose start, goal and tolerance make the mission (the platform holds the world).\n"
           "    initial: the platform's state before the first call (time, true pose, clearances).\n\n"
           "Raises:\n"
           "    ConfigError: a bad configuration or controllers unfit for the robot's axes.")
      .def(
          "next_call",
          [](SteppedPilot& s, double timeout) {
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
            while (true) {
              std::optional<PlatformCall> c;
              {
                py::gil_scoped_release release;
                c = s.next_call(std::chrono::milliseconds(10));  // signals checked every 10 ms
              }
              if (c) return *c;
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
              if (timeout >= 0 && std::chrono::steady_clock::now() >= until)
                throw py::value_error("timeout: no call of the loop within " + std::to_string(timeout) + " s");
            }
          },
          py::arg("timeout") = -1.0,
          "The call the loop waits on (Kind.finished once the run has ended); the same call until\n"
          "answered. Waits up to `timeout` [s] (< 0: without limit) with the GIL released.")
      .def(
          "answer",
          [](SteppedPilot& s, CallAnswer a) {
            try {
              s.answer(std::move(a));
            } catch (const std::logic_error& e) {
              if (dynamic_cast<const ConfigError*>(&e)) throw;
              throw std::runtime_error(e.what());
            }
          },
          py::arg("answer"),
          "Answers the call handed out by next_call with `answer`, the CallAnswer of the platform\n"
          "(RuntimeError when there is none).")
      .def("close", &SteppedPilot::close, py::call_guard<py::gil_scoped_release>(),
           "Ends the run (the call waiting fails with Outcome.stopped) and waits for its thread.")
      .def_property_readonly("finished", &SteppedPilot::finished)
      .def(
          "result",
          [](const SteppedPilot& s) {
            try {
              return s.result();
            } catch (const std::logic_error& e) {
              throw std::runtime_error(e.what());
            }
          },
          "The NavResult once finished (RuntimeError before).");
}

}  // namespace harmonav::python
