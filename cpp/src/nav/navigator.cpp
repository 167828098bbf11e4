// harmonav::nav: the navigation loop on the simulator.
#include "harmonav/nav/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/nav/pilot.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

std::string to_string(Feedback f) { return f == Feedback::odometry ? "odometry" : "true_pose"; }
std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::reached_goal:
      return "reached_goal";
    case Outcome::collision:
      return "collision";
    case Outcome::no_path:
      return "no_path";
    case Outcome::timeout:
      return "timeout";
    case Outcome::error:
      return "error";
    case Outcome::stopped:
      return "stopped";
  }
  return "?";
}

Feedback feedback_from_string(const std::string& name) {
  if (name == "odometry") return Feedback::odometry;
  if (name == "true_pose") return Feedback::true_pose;
  throw ConfigError("feedback", "expected odometry or true_pose, got '" + name + "'");
}

void NavParams::validate() const {
  require_positive(dt, "dt");
  require(dt >= kMinNavDt, "dt",
          "must be >= " + detail::to_text(kMinNavDt) + " s (the shortest sampling time), got " + detail::to_text(dt));
  require(substeps >= 1 && substeps <= 1000, "substeps", "must lie in [1, 1000], got " + std::to_string(substeps));
  require_positive(speed, "speed");
  require_positive(time_limit, "time_limit");
  // the step log holds one row per sampling step: its size is known before the run starts
  require_memory(std::ceil(time_limit / dt) * sizeof(StepRecord), kMaxStepLogBytes, "time_limit",
                 "the step log of " + detail::to_text(std::ceil(time_limit / dt)) + " steps (time_limit / dt)");
  if (!(stall_time >= 0.0) || !std::isfinite(stall_time))
    throw ConfigError("stall_time", "must be >= 0 (0: off), got " + detail::to_text(stall_time));
  require_positive(stall_progress, "stall_progress");
  require_positive(robot_radius, "robot_radius");
  require_non_negative(score_speed, "score_speed");
  require_positive(min_auto_speed, "min_auto_speed");
}

void NavConfig::validate() const {
  loop.validate();
  look.validate();
  pipeline.validate();
  map.validate();
  PlanParams p = plan;
  p.image.half_width = loop.robot_radius;
  p.validate();
  guard.validate();
  track.validate();
  render.validate();
  wheels.validate();
  odometry.validate();
  encoders.validate();
}

double barn_score(bool success, double time, double optimal_time) noexcept {
  if (!success || !(optimal_time > 0.0) || !std::isfinite(time)) return 0.0;
  return optimal_time / std::clamp(time, 2.0 * optimal_time, 8.0 * optimal_time);
}

Navigator::Navigator(World world, control::ControllerPair controllers,
                     std::shared_ptr<const vision::CameraModel> camera, NavConfig config)
    : world_(std::move(world)), camera_(std::move(camera)), config_(config) {
  if (!camera_) throw ConfigError("camera", "missing");
  config_.validate();
  world_.validate();
  pilot_ = std::make_shared<const Pilot>(std::move(controllers), camera_, config_);
  pilot_->check(mission());
  const double clearance = world_.clearance({world_.start.x, world_.start.y}, 0.0) - config_.loop.robot_radius;
  if (clearance < 0.0) {
    const int k = world_.nearest({world_.start.x, world_.start.y}, 0.0);
    throw ConfigError("start", "the robot's footprint (radius " + detail::to_text(config_.loop.robot_radius) +
                                   " m) overlaps obstacle " + std::to_string(k) + " at the start (by " +
                                   detail::to_text(-clearance) + " m)");
  }
}

namespace {

//! The simulated robot: a world, the rendered camera, the unicycle of eq. 1 with
//! its wheels held over each step, and encoders counting whole pulses.
class SimulatedPlatform final : public Platform {
 public:
  SimulatedPlatform(const World& world, std::shared_ptr<const vision::CameraModel> camera, const NavConfig& config)
      : world_(world),
        renderer_(std::move(camera), config.render),
        encoders_(config.odometry.distance_per_pulse(), config.encoders),
        wheel_base_(config.wheels.wheel_base),
        radius_(config.loop.robot_radius),
        substeps_(config.loop.substeps),
        pose_(world.start) {
    min_clearance_ = world_.clearance({pose_.x, pose_.y}, 0.0) - radius_;
  }

  bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) override {
    if (renderer_.render(world_, pose_, t_, frame)) return true;
    error = "the camera could not render the pose";
    outcome = Outcome::error;
    return false;
  }

  DriveResult drive(const robot::WheelSpeeds& ws, double dt, StepRecord& rec) override {
    DriveResult d;
    const robot::BodyVelocity bv = robot::body_velocity(ws, wheel_base_);
    const double h = dt / substeps_;
    for (int s = 0; s < substeps_; ++s) {
      const sim::Pose next = sim::unicycle_step(pose_, bv.v, bv.omega, h);  // eq. (1)
      path_length_ += std::hypot(next.x - pose_.x, next.y - pose_.y);
      pose_ = next;
      const double ts = t_ + (s + 1) * h;
      const double c = world_.clearance({pose_.x, pose_.y}, ts) - radius_;
      min_clearance_ = std::min(min_clearance_, c);
      rec.clearance = c;
      if (c < 0.0) {
        collided_with_ = world_.nearest({pose_.x, pose_.y}, ts);
        t_ = ts;
        rec.pose = pose_;
        d.ok = false;
        d.outcome = Outcome::collision;
        d.message = "collision with obstacle " + std::to_string(collided_with_);
        return d;
      }
    }
    t_ += dt;
    encoders_.advance(ws.left * dt, ws.right * dt, d.dp_left, d.dp_right);
    rec.pose = pose_;
    return d;
  }

  double time() const override { return t_; }
  void wait(double seconds) override { t_ += seconds; }
  std::optional<sim::Pose> true_pose() const override { return pose_; }
  void annotate(NavResult& res) const override {
    res.path_length = path_length_;
    res.min_clearance = min_clearance_;
    res.collided_with = collided_with_;
  }

 private:
  const World& world_;
  Renderer renderer_;
  robot::Encoders encoders_;
  double wheel_base_, radius_;
  int substeps_;
  sim::Pose pose_;
  double t_{0.0};
  double path_length_{0.0};
  double min_clearance_{0.0};
  int collided_with_{-1};
};

}  // namespace

Mission Navigator::mission() const {
  Mission mission;
  mission.start = world_.start;
  mission.goal = world_.goal;
  mission.goal_tolerance = world_.goal_tolerance;
  mission.optimal_length = std::isfinite(world_.reference_path_length) ? world_.reference_path_length : 0.0;
  return mission;
}

NavResult Navigator::run() noexcept {
  try {
    SimulatedPlatform platform(world_, camera_, config_);
    return pilot_->run(platform, mission());
  } catch (const std::exception& e) {
    NavResult res;
    res.outcome = Outcome::error;
    res.message = e.what();
    return res;
  }
}

}  // namespace harmonav::nav
