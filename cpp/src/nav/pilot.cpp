// harmonav::nav: the navigation loop, on any Platform.
#include "harmonav/nav/pilot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

Eigen::Vector2d robot_to_world(const sim::Pose& p, const Eigen::Vector2d& f) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + f.x() * s + f.y() * c, p.y - f.x() * c + f.y() * s};
}

Eigen::Vector2d world_to_robot(const sim::Pose& p, const Eigen::Vector2d& w) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  const double dx = w.x() - p.x, dy = w.y() - p.y;
  return {dx * s - dy * c, dx * c + dy * s};
}

namespace {
constexpr double kPi = 3.14159265358979323846;

// Half the horizontal field of view on the floor [rad], from rays across the image.
double half_view_angle(const vision::CameraModel& cam) {
  double best = kPi / 2;
  bool any = false;
  for (double fr : {0.5, 0.7, 0.9}) {
    const double v = fr * (cam.height() - 1);
    Eigen::Vector2d a, b;
    if (cam.image_to_floor({0.0, v}, a) && cam.image_to_floor({cam.width() - 1.0, v}, b)) {
      best = std::min({any ? best : kPi / 2, std::atan2(std::abs(a.x()), a.y()), std::atan2(std::abs(b.x()), b.y())});
      any = true;
    }
  }
  return any ? best : 0.5;
}

double polyline_length(const std::vector<Eigen::Vector2d>& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

double distance_to_polyline(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& q) {
  double best = p.empty() ? std::numeric_limits<double>::infinity() : (q - p[0]).norm();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector2d d = p[i] - p[i - 1];
    const double len2 = d.squaredNorm();
    const double a = len2 > 0.0 ? std::clamp((q - p[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - p[i - 1] - a * d).norm());
  }
  return best;
}

std::vector<Eigen::Vector2d> truncate(const std::vector<Eigen::Vector2d>& p, double length) {
  std::vector<Eigen::Vector2d> out;
  if (p.empty()) return out;
  out.push_back(p[0]);
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    if (s + d >= length) {
      if (d > 0) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * ((length - s) / d));
      return out;
    }
    s += d;
    out.push_back(p[i]);
  }
  return out;
}

// The reference signals r_x(t), r_y(t): the path at speed v_ref, from now, sampled every 5 cm.
std::pair<sim::Reference, sim::Reference> references_along(const std::vector<Eigen::Vector2d>& path, double total,
                                                           double v_ref, sim::Interpolation interpolation) {
  const double ds = 0.05;
  const int samples = std::max(2, static_cast<int>(std::ceil(total / ds)) + 1);
  Eigen::VectorXd ts(samples), xs(samples), ys(samples);
  std::size_t seg = 1;
  double acc = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double s = total * i / (samples - 1);
    while (seg + 1 < path.size() && acc + (path[seg] - path[seg - 1]).norm() < s) {
      acc += (path[seg] - path[seg - 1]).norm();
      ++seg;
    }
    const double d = (path[seg] - path[seg - 1]).norm();
    const double a = d > 0 ? std::clamp((s - acc) / d, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = path[seg - 1] + a * (path[seg] - path[seg - 1]);
    ts[i] = s / v_ref;
    xs[i] = p.x();
    ys[i] = p.y();
  }
  return {sim::Reference::samples(ts, xs, interpolation), sim::Reference::samples(ts, ys, interpolation)};
}

}  // namespace

Pilot::Pilot(control::ControllerPair controllers, std::shared_ptr<const vision::CameraModel> camera, NavConfig config)
    : controllers_(std::move(controllers)), camera_(std::move(camera)), config_(config) {
  if (!camera_) throw ConfigError("camera", "missing");
  config_.validate();
  if (controllers_.x.order() != controllers_.y.order())
    throw ConfigError("controllers", "the x and y controllers have different orders");
  if (controllers_.x.order() < 1 || controllers_.x.order() > 7)
    throw ConfigError("controllers",
                      "the axis controllers' order must lie in [1, 7], got " + std::to_string(controllers_.x.order()));
  const NavParams& L = config_.loop;
  v_ref_ = L.speed;
  if (L.auto_speed) {
    double range = std::numeric_limits<double>::infinity();
    for (const control::AdaptiveFuzzyController* c : {&controllers_.x, &controllers_.y}) {
      const Eigen::VectorXd& gains = c->fuzzy().input_gains();
      for (std::size_t i = 0; i < c->inputs().size(); ++i)
        if (c->inputs()[i].signal == control::Signal::reference && c->inputs()[i].derivative == 1 &&
            static_cast<Eigen::Index>(i) < gains.size() && gains[static_cast<Eigen::Index>(i)] > 0.0)
          range = std::min(range, 1.0 / gains[static_cast<Eigen::Index>(i)]);
    }
    v_ref_ = std::clamp(range, std::min(L.min_auto_speed, L.speed), L.speed);
  }
}

NavResult Pilot::run(Platform& platform, const Mission& mission) const noexcept {
  NavResult res;
  const auto wall0 = std::chrono::steady_clock::now();
  const NavParams& L = config_.loop;
  const double v_ref = v_ref_;
  const Eigen::Vector2d start_xy(mission.start.x, mission.start.y);
  const double optimal_length =
      mission.optimal_length > 0.0 ? mission.optimal_length : (mission.goal - start_xy).norm();
  res.reference_speed = v_ref;
  res.optimal_time = optimal_length / (L.score_speed > 0.0 ? L.score_speed : v_ref);
  try {
    if (L.feedback == Feedback::true_pose && !platform.true_pose())
      throw ConfigError("feedback", "true_pose needs a platform that knows the true pose (a simulation)");
    vision::Pipeline pipeline(config_.pipeline);
    vision::PlannerParams pp = config_.planner;
    pp.half_width = L.robot_radius;
    std::unique_ptr<vision::ImagePlanner> image_planner;
    if (L.planner == PlannerKind::image) image_planner = std::make_unique<vision::ImagePlanner>(camera_, pp);
    // The floor map of past frames: the floor_map planner's map, and the guard of both planners.
    Eigen::Vector4d area = mission.area;
    if (!(area[2] > area[0] && area[3] > area[1]))
      area = Eigen::Vector4d(std::min(mission.start.x, mission.goal.x()), std::min(mission.start.y, mission.goal.y()),
                             std::max(mission.start.x, mission.goal.x()) + 1e-3,
                             std::max(mission.start.y, mission.goal.y()) + 1e-3);
    FloorMap map(area, camera_, config_.map);
    control::AdaptiveFuzzyController cx = controllers_.x, cy = controllers_.y;
    cx.reset();
    cy.reset();
    const int n = cx.order();
    robot::Odometry odometry(config_.odometry, mission.start);
    sim::Pose previous_estimate = mission.start;
    const double half_fov = half_view_angle(*camera_);
    auto estimate = [&]() { return L.feedback == Feedback::odometry ? odometry.pose() : *platform.true_pose(); };
    // What the metrics measure: the true pose where known, else the estimate (the real robot's encoders).
    auto measured = [&]() { return platform.true_pose().value_or(odometry.pose()); };
    bool done = false;
    auto finish = [&](Outcome o, const std::string& msg) {
      res.outcome = o;
      res.message = msg;
      done = true;
    };
    const double goal_tol = mission.goal_tolerance;
    auto at_goal = [&]() {
      const sim::Pose p = measured();
      return (Eigen::Vector2d(p.x, p.y) - mission.goal).norm() <= goal_tol;
    };

    // Progress toward the goal, for the stall limit.
    double best_goal_distance = std::numeric_limits<double>::infinity();
    double best_since = platform.time();
    auto no_progress = [&]() {
      if (L.stall_time <= 0.0) return false;
      const sim::Pose p = measured();
      const double d = (Eigen::Vector2d(p.x, p.y) - mission.goal).norm();
      if (d < best_goal_distance - L.stall_progress) {  // the first call always: the best starts at infinity
        best_goal_distance = d;
        best_since = platform.time();
        return false;
      }
      return platform.time() - best_since >= L.stall_time;
    };

    // One sampling step with the wheel speeds held; false when the run ends.
    auto advance = [&](StepRecord& rec, const robot::WheelSpeeds& ws, double duration) {
      const sim::Pose before = measured();
      const DriveResult d = platform.drive(ws, duration, rec);
      if (!d.ok) {
        finish(d.outcome, d.message);
        return false;
      }
      odometry.update(d.dp_left, d.dp_right);  // eq. (25)
      rec.dp_left = d.dp_left;
      rec.dp_right = d.dp_right;
      if (!platform.true_pose()) {
        rec.pose = odometry.pose();
        const sim::Pose after = odometry.pose();
        res.path_length += std::hypot(after.x - before.x, after.y - before.y);
      }
      if (at_goal()) {
        finish(Outcome::reached_goal, "goal reached");
        return false;
      }
      if (platform.time() >= L.time_limit) {
        finish(Outcome::timeout, "time limit reached");
        return false;
      }
      if (no_progress()) {
        finish(Outcome::timeout,
               "no progress toward the goal for " + detail::to_text(L.stall_time) + " s (stall_time)");
        return false;
      }
      return true;
    };

    // Turn in place by `angle` (estimated), to look elsewhere.
    auto spin = [&](double angle, int look) {
      const double rate = 2.0 * L.spin_speed / config_.wheels.wheel_base;  // [rad/s]
      const long steps = std::max(1L, std::lround(std::abs(angle) / (rate * L.dt)));
      const double s = std::abs(angle) / (static_cast<double>(steps) * L.dt) * 0.5 * config_.wheels.wheel_base;
      for (long k = 0; k < steps && !done; ++k) {
        StepRecord rec;
        rec.t = platform.time();
        rec.look = look;
        rec.estimate = estimate();
        rec.tracking = false;
        robot::WheelSpeeds ws{angle > 0 ? -s : s, angle > 0 ? s : -s,
                              angle > 0 ? robot::WheelAction::spin_left : robot::WheelAction::spin_right};
        rec.v_left = ws.left;
        rec.v_right = ws.right;
        rec.action = ws.action;
        const bool go = advance(rec, ws, L.dt);
        res.steps.push_back(rec);
        if (!go) return;
      }
    };

    cv::Mat frame, binary;
    double no_path_since = -1.0;
    double scan_sign = 1.0;  // one direction for the whole of a no-path episode
    int turns_in_a_row = 0;  // turns to look without tracking in between
    int look = 0;
    double q[8] = {0}, rx[9] = {0}, ry[9] = {0};
    while (!done) {
      if (platform.time() >= L.time_limit) {
        finish(Outcome::timeout, "time limit reached");
        break;
      }
      // Look.
      std::string capture_error;
      Outcome capture_outcome = Outcome::error;
      if (!platform.capture(frame, capture_error, capture_outcome)) {
        finish(capture_outcome, capture_error);
        break;
      }
      // Frames of another size than the camera model's: scaled when the aspect ratio agrees
      // (the same camera at another resolution), refused otherwise.
      if (frame.cols != camera_->width() || frame.rows != camera_->height()) {
        const double a = static_cast<double>(frame.cols) * camera_->height();
        const double b = static_cast<double>(frame.rows) * camera_->width();
        if (frame.empty() || std::abs(a - b) > 0.01 * b) {
          finish(Outcome::error, "the frame is " + std::to_string(frame.cols) + " x " + std::to_string(frame.rows) +
                                     " but the camera model is " + std::to_string(camera_->width()) + " x " +
                                     std::to_string(camera_->height()) + ": give the camera file of this camera");
          break;
        }
        cv::Mat scaled;
        cv::resize(frame, scaled, cv::Size(camera_->width(), camera_->height()), 0, 0, cv::INTER_AREA);
        frame = scaled;
      }
      const vision::PipelineStatus ps = pipeline.run(frame, binary);
      if (ps != vision::PipelineStatus::ok) {
        finish(Outcome::error, "pipeline: " + vision::to_string(ps));
        break;
      }
      // FreeSide::floor: the floor the robot starts on decides, once (a later view filled by an
      // obstacle must not turn it into free floor).
      if (pipeline.params().free_side == vision::FreeSide::floor) {
        vision::PipelineParams fixed = pipeline.params();
        fixed.free_side = pipeline.last_free_side();
        pipeline = vision::Pipeline(fixed);
        res.free_side = fixed.free_side;
      } else if (look == 0) {
        res.free_side = pipeline.params().free_side;
      }
      platform.wait(L.look_time);
      const double t = platform.time();
      ++look;
      const sim::Pose est = estimate();
      LookRecord lr;
      lr.t = t;
      lr.pose = measured();
      lr.estimate = est;
      if (L.record_frames_every > 0 && (look - 1) % L.record_frames_every == 0) {
        lr.frame = frame.clone();
        lr.binary = binary.clone();
      }
      const Eigen::Vector2d goal_r = world_to_robot(est, mission.goal);
      const double goal_bearing = std::atan2(-goal_r.x(), goal_r.y());  // counterclockwise positive
      std::vector<Eigen::Vector2d> path;
      map.integrate(binary, est);
      if (L.planner == PlannerKind::image) {
        if (no_path_since < 0.0 && std::abs(goal_bearing) > half_fov && goal_r.norm() > goal_tol) {
          lr.action = "turn_to_look";
          lr.status = vision::PlanStatus::ok;
          res.looks_log.push_back(std::move(lr));
          spin(robot::wrap_angle(goal_bearing), look);
          continue;
        }
        vision::ImagePath ip;
        lr.status = image_planner->plan(binary, goal_r, ip);
        if (lr.status == vision::PlanStatus::ok) {
          for (const auto& f : ip.floor) path.push_back(robot_to_world(est, f));
          lr.pixels = ip.pixels;
        }
      } else {
        path = map.plan({est.x, est.y}, mission.goal, L.robot_radius + L.inflation_margin);
        lr.status = path.size() >= 2 ? vision::PlanStatus::ok : vision::PlanStatus::no_path;
        if (lr.status == vision::PlanStatus::ok) path = truncate(path, L.horizon);
      }
      if (lr.status != vision::PlanStatus::ok || path.size() < 2) {
        if (no_path_since < 0) {
          no_path_since = t;
          scan_sign = goal_bearing >= 0 ? 1.0 : -1.0;
        }
        if (t - no_path_since >= L.no_path_timeout) {
          lr.action = "stop";
          res.looks_log.push_back(std::move(lr));
          finish(Outcome::no_path, "no path for " + detail::to_text(t - no_path_since) + " s: safe stop");
          break;
        }
        lr.action = "scan";
        res.looks_log.push_back(std::move(lr));
        spin(scan_sign * L.scan_turn, look);
        continue;
      }
      const double total = polyline_length(path);
      lr.path = path;
      if (L.planner == PlannerKind::floor_map) {
        // Camera only: turn to see where the path goes before following it.
        const std::vector<Eigen::Vector2d> near = truncate(path, std::min(total, 0.8));
        const Eigen::Vector2d d = near.back() - Eigen::Vector2d(est.x, est.y);
        const double bearing = robot::wrap_angle(std::atan2(d.y(), d.x()) - est.phi);
        if (std::abs(bearing) > L.look_turn && d.norm() > 0.1 && turns_in_a_row < 2) {
          ++turns_in_a_row;
          lr.action = "turn_to_look";
          res.looks_log.push_back(std::move(lr));
          spin(bearing, look);
          continue;
        }
      }
      turns_in_a_row = 0;
      double track = L.track_fraction * total;
      const bool ends_at_goal = (path.back() - mission.goal).norm() <= goal_tol;
      if (ends_at_goal && total < 1.0) track = total;
      track = std::min(total, std::max(track, 0.1));
      lr.action = "track";
      lr.tracked_length = track;
      const auto [ref_x, ref_y] = references_along(path, total, v_ref, L.interpolation);
      res.looks_log.push_back(std::move(lr));
      const long steps = std::max(1L, std::lround(track / v_ref / L.dt));
      // The reference moves v_ref dt per step: a lag of one or two steps is not yet off the reference.
      const double max_error = std::max(L.max_tracking_error, 2.0 * v_ref * L.dt);
      bool stalled = false;  // the guard stopped the very first step
      for (long k = 0; k < steps && !done; ++k) {
        const double tau = static_cast<double>(k) * L.dt;
        const sim::Pose e = estimate();
        ref_x.evaluate(tau, n, rx);
        ref_y.evaluate(tau, n, ry);
        if (k == 0 &&
            L.first_step_rate) {  // the rates at the start: those of the first segment, not the hold before it
          double dx[9], dy[9];
          ref_x.evaluate(1e-9 * L.dt, n, dx);
          ref_y.evaluate(1e-9 * L.dt, n, dy);
          for (int d = 1; d <= n; ++d) {
            rx[d] = dx[d];
            ry[d] = dy[d];
          }
        }
        StepRecord rec;
        rec.t = platform.time();
        rec.look = look;
        rec.estimate = e;
        rec.r_x = rx[0];
        rec.r_y = ry[0];
        const sim::Pose truth = measured();
        res.iae_x += std::abs(rx[0] - truth.x) * L.dt;
        res.iae_y += std::abs(ry[0] - truth.y) * L.dt;
        // State of each axis: position, then its rate (finite difference), higher derivatives 0.
        q[0] = e.x;
        if (n > 1) q[1] = (e.x - previous_estimate.x) / L.dt;
        const control::ControlSignal sx = cx.step(q, rx, L.dt);
        q[0] = e.y;
        if (n > 1) q[1] = (e.y - previous_estimate.y) / L.dt;
        const control::ControlSignal sy = cy.step(q, ry, L.dt);
        previous_estimate = e;
        rec.u_x = sx.u;
        rec.u_y = sy.u;
        robot::WheelSpeeds ws;
        if (sx.ok && sy.ok) {
          const robot::SpeedHeading sh = robot::speed_heading(sx.u, sy.u);  // eq. (24)
          rec.speed = sh.speed;
          rec.heading_error = robot::wrap_angle(sh.heading - e.phi);
          ws = robot::wheel_speeds(sh.speed, rec.heading_error, config_.wheels);  // Algorithm 3
        }
        // Off the reference, or out of the planned path's corridor, by more than allowed: stop and look again.
        if ((L.max_tracking_error > 0.0 && std::hypot(rx[0] - e.x, ry[0] - e.y) > max_error) ||
            (L.corridor > 0.0 && distance_to_polyline(path, {e.x, e.y}) > L.corridor)) {
          ++res.tracking_aborts;
          break;
        }
        // A turn that would pass the heading within the step (TurnMode::settle): turn until the
        // heading is reached, then go straight at V for the rest of the step.
        const robot::BodyVelocity bv = robot::body_velocity(ws, config_.wheels.wheel_base);
        double turn_time = L.dt;
        if (L.turns == TurnMode::settle && ws.action != robot::WheelAction::straight &&
            ws.action != robot::WheelAction::stop && bv.omega != 0.0)
          turn_time = std::min(L.dt, std::abs(rec.heading_error / bv.omega));
        const double v_after = std::min(rec.speed, config_.wheels.max_wheel_speed);
        // The guard: this step would bring the footprint onto an obstacle seen before.
        if (L.guard) {
          const Eigen::Vector2d here(e.x, e.y);
          double c_next;
          if (turn_time < L.dt) {  // the turn, then the straight part in pieces of at most 5 cm
            sim::Pose p = sim::unicycle_step(e, bv.v, bv.omega, turn_time);
            c_next = map.clearance({p.x, p.y});
            const double rest = v_after * (L.dt - turn_time);
            const int pieces = std::max(1, static_cast<int>(std::ceil(rest / 0.05)));
            for (int m = 1; m <= pieces; ++m)
              c_next = std::min(c_next, map.clearance({p.x + rest * m / pieces * std::cos(p.phi),
                                                       p.y + rest * m / pieces * std::sin(p.phi)}));
          } else {
            c_next = map.clearance(here + bv.v * L.dt * Eigen::Vector2d(std::cos(e.phi), std::sin(e.phi)));
          }
          if (c_next < L.robot_radius + L.guard_margin && c_next < map.clearance(here)) {
            ++res.guard_stops;
            stalled = k == 0;
            break;
          }
        }
        rec.v_left = ws.left;
        rec.v_right = ws.right;
        rec.action = ws.action;
        bool go = advance(rec, ws, turn_time);
        if (go && turn_time < L.dt)
          go = advance(rec, robot::WheelSpeeds{v_after, v_after, robot::WheelAction::straight}, L.dt - turn_time);
        res.steps.push_back(rec);
        if (!go) break;
      }
      if (!stalled) no_path_since = -1.0;
      if (stalled && !done) {  // no way forward: as with no path, turn and look elsewhere
        if (no_path_since < 0) {
          no_path_since = platform.time();
          scan_sign = goal_bearing >= 0 ? 1.0 : -1.0;
        }
        spin(scan_sign * L.scan_turn, look);
      }
    }
  } catch (const std::exception& e) {
    res.outcome = Outcome::error;
    res.message = e.what();
  } catch (...) {
    res.outcome = Outcome::error;
    res.message = "unknown error";
  }
  platform.halt();
  platform.annotate(res);
  res.iae = res.iae_x + res.iae_y;
  res.time = res.steps.empty() ? 0.0 : res.steps.back().t + L.dt;
  res.looks = static_cast<int>(res.looks_log.size());
  res.success = res.outcome == Outcome::reached_goal;
  res.score = barn_score(res.success, res.time, res.optimal_time);
  res.compute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace harmonav::nav
