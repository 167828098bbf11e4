// harmonav::nav: the track stage.
#include "harmonav/nav/track.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "harmonav/nav/plan.hpp"

namespace harmonav::nav {

namespace {
constexpr NameTable<TurnMode, 2> kTurnModeNames{{{{TurnMode::settle, "settle"}, {TurnMode::held, "held"}}}};
}  // namespace

std::string to_string(TurnMode m) { return kTurnModeNames.name(m); }

TurnMode turn_mode_from_string(const std::string& name) { return kTurnModeNames.parse(name, "turns", "turn mode"); }

void TrackParams::validate() const {
  require_in_range(fraction, 1e-3, 1.0, "fraction");
  require_non_negative(max_tracking_error, "max_tracking_error");
  require_non_negative(corridor, "corridor");
  require_non_negative(look_before_narrow, "look_before_narrow");
}

std::pair<sim::Reference, sim::Reference> path_references(const std::vector<Eigen::Vector2d>& path, double total,
                                                          double v_ref, sim::Interpolation interpolation,
                                                          const std::vector<double>& speed) {
  const double ds = 0.05;
  const int samples = std::max(2, static_cast<int>(std::ceil(total / ds)) + 1);
  const bool profile = speed.size() == path.size();
  Eigen::VectorXd ts(samples), xs(samples), ys(samples);
  std::size_t seg = 1;
  double acc = 0.0, t = 0.0, prev_s = 0.0, prev_f = 1.0;
  for (int i = 0; i < samples; ++i) {
    const double s = total * i / (samples - 1);
    while (seg + 1 < path.size() && acc + (path[seg] - path[seg - 1]).norm() < s) {
      acc += (path[seg] - path[seg - 1]).norm();
      ++seg;
    }
    const double d = (path[seg] - path[seg - 1]).norm();
    const double a = d > 0 ? std::clamp((s - acc) / d, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = path[seg - 1] + a * (path[seg] - path[seg - 1]);
    if (profile) {  // the time to cover the last piece at the mean of its two speeds
      const double f = std::max(0.05, speed[seg - 1] + a * (speed[seg] - speed[seg - 1]));
      if (i > 0) t += (s - prev_s) / (v_ref * 0.5 * (f + prev_f));
      prev_s = s;
      prev_f = f;
      ts[i] = t;
    } else {
      ts[i] = s / v_ref;
    }
    xs[i] = p.x();
    ys[i] = p.y();
  }
  return {sim::Reference::samples(ts, xs, interpolation), sim::Reference::samples(ts, ys, interpolation)};
}

Tracker::Tracker(const control::ControllerPair& controllers, TrackParams params, robot::WheelParams wheels, double dt)
    : cx_(controllers.x),
      cy_(controllers.y),
      params_(params),
      wheels_(wheels),
      dt_(dt),
      ref_x_(sim::Reference::constant(0.0)),
      ref_y_(sim::Reference::constant(0.0)) {
  params_.validate();
  wheels_.validate();
  require_positive(dt_, "dt");
  if (cx_.order() != cy_.order()) throw ConfigError("controllers", "the x and y controllers have different orders");
  if (cx_.order() < 1 || cx_.order() > 7)
    throw ConfigError("controllers",
                      "the axis controllers' order must lie in [1, 7], got " + std::to_string(cx_.order()));
}

void Tracker::reset(const sim::Pose& start) {
  cx_.reset();
  cy_.reset();
  previous_ = start;
}

long Tracker::follow(const std::vector<Eigen::Vector2d>& path, double v_ref, const Eigen::Vector2d& goal,
                     double goal_tolerance, const std::vector<double>& speed) {
  path_ = path;
  v_ref_ = v_ref;
  const double total = polyline_length(path);
  double track = params_.fraction * total;
  const bool ends_at_goal = (path.back() - goal).norm() <= goal_tolerance;
  if (ends_at_goal && total < 1.0) track = total;
  tracked_ = std::min(total, std::max(track, 0.1));
  // A narrow passage ahead: stop short of it and look from near first.
  const double before = params_.look_before_narrow;
  if (before > 0.0 && speed.size() == path.size()) {
    double s = 0.0;
    for (std::size_t i = 1; i < path.size() && s < tracked_ + before; ++i) {
      s += (path[i] - path[i - 1]).norm();
      if (speed[i] < 1.0 - 1e-9) {
        if (s > 2.0 * before) tracked_ = std::min(tracked_, s - before);
        break;
      }
    }
  }
  std::tie(ref_x_, ref_y_) = path_references(path, total, v_ref, params_.interpolation, speed);
  // The time the tracked part takes: at v_ref, or by the speed profile.
  double duration = tracked_ / v_ref;
  if (speed.size() == path.size()) {
    duration = 0.0;
    double s = 0.0;
    for (std::size_t i = 1; i < path.size() && s < tracked_; ++i) {
      const double d = std::min((path[i] - path[i - 1]).norm(), tracked_ - s);
      duration += d / (v_ref * std::max(0.05, 0.5 * (speed[i] + speed[i - 1])));
      s += d;
    }
  }
  // Without the path's rate at the first step the first step is a hold (r_m' = 0): the robot barely
  // moves in it, so a look tracks at least one step more, or a short path at a slow sampling would
  // never get anywhere.
  return std::max(params_.first_step_rate ? 1L : 2L, std::lround(duration / dt_));
}

StepCommand Tracker::step(long k, const sim::Pose& e) noexcept {
  StepCommand cmd;
  const int n = cx_.order();
  double q[8] = {0}, rx[9] = {0}, ry[9] = {0};
  const double tau = static_cast<double>(k) * dt_;
  ref_x_.evaluate(tau, n, rx);
  ref_y_.evaluate(tau, n, ry);
  if (k == 0 &&
      params_.first_step_rate) {  // the rates at the start: those of the first segment, not the hold before it
    double dx[9], dy[9];
    ref_x_.evaluate(1e-9 * dt_, n, dx);
    ref_y_.evaluate(1e-9 * dt_, n, dy);
    for (int d = 1; d <= n; ++d) {
      rx[d] = dx[d];
      ry[d] = dy[d];
    }
  }
  cmd.r_x = rx[0];
  cmd.r_y = ry[0];
  // State of each axis: position, then its rate (finite difference), higher derivatives 0.
  q[0] = e.x;
  if (n > 1) q[1] = (e.x - previous_.x) / dt_;
  const control::ControlSignal sx = cx_.step(q, rx, dt_);
  q[0] = e.y;
  if (n > 1) q[1] = (e.y - previous_.y) / dt_;
  const control::ControlSignal sy = cy_.step(q, ry, dt_);
  previous_ = e;
  cmd.u_x = sx.u;
  cmd.u_y = sy.u;
  if (sx.ok && sy.ok) command(cmd, e.phi);
  // Off the reference, or out of the planned path's corridor, by more than allowed: stop and look again.
  // The reference moves v_ref dt per step: a lag of one or two steps is not yet off the reference.
  const double max_error = std::max(params_.max_tracking_error, 2.0 * v_ref_ * dt_);
  if ((params_.max_tracking_error > 0.0 && std::hypot(rx[0] - e.x, ry[0] - e.y) > max_error) ||
      (params_.corridor > 0.0 && distance_to_polyline(path_, {e.x, e.y}) > params_.corridor)) {
    cmd.off_track = true;
    return cmd;
  }
  settle(cmd);
  return cmd;
}

void Tracker::command(StepCommand& cmd, double phi) const noexcept {
  const robot::SpeedHeading sh = robot::speed_heading(cmd.u_x, cmd.u_y);  // eq. (24)
  cmd.speed = sh.speed;
  cmd.heading_error = robot::wrap_angle(sh.heading - phi);
  cmd.wheels = robot::wheel_speeds(sh.speed, cmd.heading_error, wheels_);  // Algorithm 3
}

void Tracker::settle(StepCommand& cmd) const noexcept {
  // A turn that would pass the heading within the step (TurnMode::settle): turn until the
  // heading is reached, then go straight at V for the rest of the step.
  cmd.body = robot::body_velocity(cmd.wheels, wheels_.wheel_base);
  cmd.turn_time = dt_;
  if (params_.turns == TurnMode::settle && cmd.wheels.action != robot::WheelAction::straight &&
      cmd.wheels.action != robot::WheelAction::stop && cmd.body.omega != 0.0)
    cmd.turn_time = std::min(dt_, std::abs(cmd.heading_error / cmd.body.omega));
  cmd.v_after = std::min(cmd.speed, wheels_.max_wheel_speed);
}

StepCommand Tracker::fallback_step(long k, const sim::Pose& e) const noexcept {
  StepCommand cmd;
  double rx[9] = {0}, ry[9] = {0}, nx[9] = {0}, ny[9] = {0};
  const double tau = static_cast<double>(k) * dt_;
  ref_x_.evaluate(tau, 0, rx);
  ref_y_.evaluate(tau, 0, ry);
  ref_x_.evaluate(tau + dt_, 0, nx);
  ref_y_.evaluate(tau + dt_, 0, ny);
  cmd.r_x = rx[0];
  cmd.r_y = ry[0];
  cmd.u_x = (nx[0] - e.x) / dt_;
  cmd.u_y = (ny[0] - e.y) / dt_;
  if (!std::isfinite(cmd.u_x) || !std::isfinite(cmd.u_y)) return cmd;  // stopped
  command(cmd, e.phi);
  settle(cmd);
  return cmd;
}

}  // namespace harmonav::nav
