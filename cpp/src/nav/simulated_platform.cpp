// harmonav::nav: the simulated robot.
#include "harmonav/nav/simulated_platform.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

SimulatedPlatform::SimulatedPlatform(const World& world, std::shared_ptr<const vision::CameraModel> camera,
                                     const NavConfig& config)
    : world_(world),
      renderer_(std::move(camera), config.render),
      encoders_(config.odometry.distance_per_pulse(), config.encoders),
      servo_(config.servo),
      wheel_base_(config.wheels.wheel_base),
      radius_(config.loop.robot_radius),
      substeps_(config.loop.substeps),
      pose_(world.start) {
  min_clearance_ = world_.clearance({pose_.x, pose_.y}, 0.0) - radius_;
}

bool SimulatedPlatform::capture(cv::Mat& frame, std::string& error, Outcome& outcome) {
  if (renderer_.render(world_, pose_, t_, frame)) return true;
  error = "the camera could not render the pose";
  outcome = Outcome::error;
  return false;
}

DriveResult SimulatedPlatform::drive(const robot::WheelSpeeds& command, double dt, StepRecord& rec) {
  DriveResult d;
  // what the wheels do: each speed is sent as a pulse offset, the servos turn at what it gives
  robot::WheelSpeeds ws = command;
  ws.left = servo_.speed_for(servo_.offset_for(command.left));
  ws.right = servo_.speed_for(servo_.offset_for(command.right));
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

Mission world_mission(const World& world) {
  Mission m;
  m.start = world.start;
  m.goal = world.goal;
  m.goal_tolerance = world.goal_tolerance;
  m.optimal_length = std::isfinite(world.reference_path_length) ? world.reference_path_length : 0.0;
  return m;
}

void SimulatedPlatform::annotate(NavResult& res) const {
  res.path_length = path_length_;
  res.min_clearance = min_clearance_;
  res.collided_with = collided_with_;
}

}  // namespace harmonav::nav
