// harmonav::nav: the navigation loop on the simulator.
#include "harmonav/nav/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/simulated_platform.hpp"

namespace harmonav::nav {

namespace {
constexpr NameTable<Feedback, 2> kFeedbackNames{
    {{{Feedback::odometry, "odometry"}, {Feedback::true_pose, "true_pose"}}}};
constexpr NameTable<Outcome, 6> kOutcomeNames{{{{Outcome::reached_goal, "reached_goal"},
                                                {Outcome::collision, "collision"},
                                                {Outcome::no_path, "no_path"},
                                                {Outcome::timeout, "timeout"},
                                                {Outcome::error, "error"},
                                                {Outcome::stopped, "stopped"}}}};
}  // namespace

std::string to_string(Feedback f) { return kFeedbackNames.name(f); }
std::string to_string(Outcome o) { return kOutcomeNames.name(o); }

Feedback feedback_from_string(const std::string& name) { return kFeedbackNames.parse(name, "feedback", "feedback"); }

void NavParams::validate() const {
  require_positive(dt, "dt");
  require(dt >= kMinNavDt, "dt",
          "must be >= " + detail::to_text(kMinNavDt) + " s (the shortest sampling time), got " + detail::to_text(dt));
  require(substeps >= 1 && substeps <= 1000, "substeps", "must lie in [1, 1000], got " + std::to_string(substeps));
  require_positive(speed, "speed");
  require_positive(odometry_interval, "odometry_interval");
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
  require(livelock_looks >= 0, "livelock_looks", "must be >= 0 (0: off), got " + std::to_string(livelock_looks));
  require_positive(livelock_distance, "livelock_distance");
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
  movers.validate();
  track.validate();
  render.validate();
  wheels.validate();
  servo.validate();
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
  pilot_->check(world_mission(world_));
  const double clearance = world_.clearance({world_.start.x, world_.start.y}, 0.0) - config_.loop.robot_radius;
  if (clearance < 0.0) {
    const int k = world_.nearest({world_.start.x, world_.start.y}, 0.0);
    throw ConfigError("start", "the robot's footprint (radius " + detail::to_text(config_.loop.robot_radius) +
                                   " m) overlaps obstacle " + std::to_string(k) + " at the start (by " +
                                   detail::to_text(-clearance) + " m)");
  }
}

NavResult Navigator::run() noexcept {
  try {
    SimulatedPlatform platform(world_, camera_, config_);
    return pilot_->run(platform, world_mission(world_));
  } catch (const std::exception& e) {
    NavResult res;
    res.outcome = Outcome::error;
    res.message = e.what();
    return res;
  }
}

}  // namespace harmonav::nav
