// harmonav::nav: the simulated robot.
#include "harmonav/nav/simulated_platform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/nav/frames.hpp"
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
  for (std::size_t i = 0; i < world_.obstacles.size(); ++i) {
    const Obstacle& o = world_.obstacles[i];
    (o.motion.kind != MotionKind::none && o.motion.speed > 0.0 ? moving_ : still_).push_back(i);
  }
  min_clearance_ = world_.clearance({pose_.x, pose_.y}, 0.0) - radius_;
}

bool SimulatedPlatform::was_in_view(std::size_t i) const {
  if (!captured_ || i >= world_.obstacles.size()) return false;
  const RobotFrame robot(capture_pose_);
  const auto& cam = renderer_.camera();
  const Obstacle& o = world_.obstacles[i];
  const Eigen::Vector2d c = robot.to_robot(o.position_at(capture_t_));
  const double r = o.bounding_radius();
  for (int k = 0; k < 9; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 8;
    const Eigen::Vector2d p = k == 8 ? c : Eigen::Vector2d(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    Eigen::Vector2d px;
    if (cam.floor_to_image(p, px) && px.x() >= 0 && px.y() >= 0 && px.x() < cam.width() && px.y() < cam.height())
      return true;
  }
  return false;
}

double SimulatedPlatform::world_clearance(const Eigen::Vector2d& here, double ts) {
  const auto& obs = world_.obstacles;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : moving_) best = std::min(best, obs[i].distance(here, ts));
  // A distance moves by at most as much as the point does: within kNearReach of near_at_, an
  // obstacle farther there than the nearest by 2 kNearReach is never the nearest.
  if (!near_valid_ || (here - near_at_).norm() > kNearReach) {
    still_d_.resize(still_.size());
    double d_min = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < still_.size(); ++k)
      d_min = std::min(d_min, still_d_[k] = obs[still_[k]].distance(here, 0.0));
    near_.clear();
    for (std::size_t k = 0; k < still_.size(); ++k)
      if (still_d_[k] <= d_min + 2.0 * kNearReach + 1e-9) near_.push_back(still_[k]);
    near_at_ = here;
    near_valid_ = true;
  }
  for (std::size_t i : near_) best = std::min(best, obs[i].distance(here, ts));
  return best;
}

bool SimulatedPlatform::capture(cv::Mat& frame, std::string& error, Outcome& outcome) {
  if (collided_with_ >= 0) {  // hit while standing (wait): the run ends here
    error = collision_message();
    outcome = Outcome::collision;
    return false;
  }
  captured_ = true;  // what it has in view is worked out only if it collides (was_in_view)
  capture_pose_ = pose_;
  capture_t_ = t_;
  if (renderer_.render(world_, pose_, t_, frame)) return true;
  error = "the camera could not render the pose";
  outcome = Outcome::error;
  return false;
}

DriveResult SimulatedPlatform::drive(const robot::WheelSpeeds& command, double dt, StepRecord& rec) {
  if (collided_with_ >= 0) {  // hit while standing (wait): the run ends here
    rec.pose = pose_;
    rec.clearance = clearance_;
    return collided();
  }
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
    const bool hit = contact(ts, bv.v);
    rec.clearance = clearance_;
    if (hit) {
      rec.pose = pose_;
      return collided();
    }
  }
  t_ += dt;
  encoders_.advance(ws.left * dt, ws.right * dt, d.dp_left, d.dp_right);
  rec.pose = pose_;
  return d;
}

bool SimulatedPlatform::contact(double ts, double speed) {
  const Eigen::Vector2d here(pose_.x, pose_.y);
  clearance_ = world_clearance(here, ts) - radius_;
  min_clearance_ = std::min(min_clearance_, clearance_);
  if (clearance_ >= 0.0) return false;
  collided_with_ = world_.nearest(here, ts);
  const Obstacle& o = world_.obstacles[static_cast<std::size_t>(collided_with_)];
  // The contact: from the footprint's centre toward the obstacle, by the distance gradient.
  const double e = 1e-4;
  const Eigen::Vector2d grad(
      (o.distance(here + Eigen::Vector2d(e, 0), ts) - o.distance(here - Eigen::Vector2d(e, 0), ts)),
      (o.distance(here + Eigen::Vector2d(0, e), ts) - o.distance(here - Eigen::Vector2d(0, e), ts)));
  const Eigen::Vector2d toward = grad.norm() > 0 ? Eigen::Vector2d(-grad.normalized()) : Eigen::Vector2d(1, 0);
  collision_point_ = here + toward * radius_;
  collision_moving_ = o.motion.kind != MotionKind::none && o.motion.speed > 0.0;
  collision_in_view_ = was_in_view(static_cast<std::size_t>(collided_with_));
  collision_robot_speed_ = speed * Eigen::Vector2d(std::cos(pose_.phi), std::sin(pose_.phi)).dot(toward);
  t_ = ts;
  return true;
}

DriveResult SimulatedPlatform::collided() const {
  DriveResult d;
  d.ok = false;
  d.outcome = Outcome::collision;
  d.message = collision_message();
  return d;
}

std::string SimulatedPlatform::collision_message() const {
  return "collision with obstacle " + std::to_string(collided_with_) +
         (collision_standing_ ? " (it ran into the robot standing still)" : "");
}

void SimulatedPlatform::wait(double seconds) {
  if (collided_with_ >= 0 || !(seconds > 0.0)) return;
  // Standing still, the world moves on: checked as often as a drive checks (kWaitStep at most).
  const int n = std::max(1, static_cast<int>(std::ceil(seconds / kWaitStep - 1e-9)));
  const double t0 = t_;
  for (int i = 1; i <= n; ++i)
    if (contact(t0 + seconds * i / n, 0.0)) {
      collision_standing_ = true;
      return;
    }
  t_ = t0 + seconds;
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
  if (collided_with_ >= 0) {
    if (res.outcome != Outcome::collision) {  // hit while standing, and the loop ended before it drove or looked
      res.outcome = Outcome::collision;
      res.message = collision_message();
    }
    res.collision_point = collision_point_;
    res.collision_moving = collision_moving_;
    res.collision_in_view = collision_in_view_;
    res.collision_robot_speed = collision_robot_speed_;
  }
}

}  // namespace harmonav::nav
