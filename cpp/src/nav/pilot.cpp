// harmonav::nav: the navigation loop, on any Platform.
#include "harmonav/nav/pilot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/sim/unicycle.hpp"
#include "observed_platform.hpp"

namespace harmonav::nav {

Pilot::Pilot(control::ControllerPair controllers, std::shared_ptr<const vision::CameraModel> camera, NavConfig config)
    : controllers_(std::move(controllers)), camera_(std::move(camera)), config_(config) {
  if (!camera_) throw ConfigError("camera", "missing");
  config_.validate();
  Tracker check(controllers_, config_.track, config_.wheels, config_.loop.dt);  // the controllers fit the axes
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

//! The map's area: the mission's, or the start and goal's bounding box.
Eigen::Vector4d map_area(const Mission& m) {
  Eigen::Vector4d area = m.area;
  if (!(area[2] > area[0] && area[3] > area[1]))
    area = Eigen::Vector4d(std::min(m.start.x, m.goal.x()), std::min(m.start.y, m.goal.y()),
                           std::max(m.start.x, m.goal.x()) + 1e-3, std::max(m.start.y, m.goal.y()) + 1e-3);
  return area;
}

void Pilot::check(const Mission& mission) const { FloorMap::check_area(map_area(mission), config_.map); }

namespace {

constexpr double kPi = 3.14159265358979323846;

//! One wheel's travel in pulses for the odometry: the counted pulses, or (interpolating) the travel
//! of the commanded speed kept within the counted pulse interval [n, n + 1) (the encoder counts
//! floor(travel / distance per pulse)).
class WheelTravel {
 public:
  WheelTravel(double distance_per_pulse, bool interpolate)
      : per_pulse_(distance_per_pulse > 0.0 ? distance_per_pulse : 1.0), interpolate_(interpolate) {}
  //! The increment [pulses] after `pulses` more were counted while `commanded` [m] was asked for.
  double advance(double pulses, double commanded) noexcept {
    count_ += pulses;
    if (!interpolate_ || !std::isfinite(commanded) || std::abs(pulses - std::round(pulses)) > 1e-6) {
      const double inc = count_ - estimate_;  // exact (fractional) pulses, or no interpolation
      estimate_ = count_;
      return inc;
    }
    const double next = std::clamp(estimate_ + commanded / per_pulse_, count_, count_ + 1.0 - 1e-6);
    const double inc = next - estimate_;
    estimate_ = next;
    return inc;
  }

 private:
  double per_pulse_;
  bool interpolate_;
  double count_{0.0}, estimate_{0.0};
};

//! One navigation: the stages and the state they share over the run.
class Run {
 public:
  Run(const NavConfig& config, const control::ControllerPair& controllers,
      const std::shared_ptr<const vision::CameraModel>& camera, double v_ref, Platform& platform,
      const Mission& mission, NavResult& res)
      : C_(config),
        L_(config.loop),
        v_ref_(v_ref),
        platform_(platform),
        mission_(mission),
        res_(res),
        look_(camera, config.pipeline, config.look),
        map_(map_area(mission), camera, config.map),
        planner_(make_path_planner(config.plan, camera, config.loop.robot_radius)),
        guard_(config.guard, config.loop.robot_radius),
        movers_(config.movers),
        tracker_(controllers, config.track, config.wheels, config.loop.dt),
        odometry_(config.odometry, mission.start),
        wheel_left_(config.odometry.distance_per_pulse(), config.encoders.quantise && config.loop.pulse_interpolation),
        wheel_right_(config.odometry.distance_per_pulse(), config.encoders.quantise && config.loop.pulse_interpolation),
        camera_(camera) {
    if (L_.feedback == Feedback::true_pose && !platform_.true_pose())
      throw ConfigError("feedback", "true_pose needs a platform that knows the true pose (a simulation)");
    tracker_.reset(mission.start);
  }

  //! The map as it stands (NavResult::map).
  MapSnapshot snapshot() const {
    MapSnapshot s;
    s.origin = map_.origin();
    s.resolution = map_.resolution();
    s.log_odds = map_.log_odds().clone();
    s.seen = map_.seen().clone();
    s.traversed = map_.traversed().clone();
    return s;
  }

  void execute() {
    View view;
    const double around = look_around_step();
    while (!done_) {
      if (cancel::requested()) return finish(Outcome::stopped, "interrupted");  // Ctrl-C (harmonav/cancel.hpp)
      if (platform_.time() >= L_.time_limit) {
        finish(Outcome::timeout, "time limit reached");
        break;
      }
      // Look.
      Outcome outcome = Outcome::error;
      std::string message;
      // The floor in front is clear at the first look and in the looks around the start; after them
      // the appearance model learns only floor the map holds seen free (LookParams::learn_seen_floor).
      const RobotFrame seen_from(estimate());
      int last_r = -1, last_c = -1;  // neighbouring pixels mostly fall in one cell: its answer once
      bool last = false;
      const auto trusted = [&](const std::vector<Eigen::Vector2d>& points, std::vector<std::uint8_t>& accepted) {
        for (std::size_t i = 0; i < points.size(); ++i) {
          int r = 0, c = 0;
          if (!map_.cell_of(seen_from.to_world(points[i]), r, c)) {
            accepted[i] = 0;
            continue;
          }
          if (r != last_r || c != last_c) {
            last_r = r;
            last_c = c;
            last = seen_free(r, c);
          }
          accepted[i] = last ? 1 : 0;
        }
      };
      if (!look_.look(platform_, view, outcome, message, look_count_ == 0 || around_left_ > 0, trusted)) {
        finish(outcome, message);
        break;
      }
      res_.free_side = look_.free_side();
      const double t = platform_.time();
      ++look_count_;
      const sim::Pose est = estimate();
      const Eigen::Vector2d here(est.x, est.y);
      LookRecord lr;
      lr.t = t;
      lr.pose = measured();
      lr.estimate = est;
      if (look_.records(look_count_)) {
        lr.frame = view.frame.clone();
        lr.binary = view.binary.clone();
      }
      // Map update: what the camera sees, and the floor the robot stands on (at the start also the
      // floor around it that the camera cannot see from there, turning or not: the start is clear).
      if (interrupted()) break;
      if (C_.movers.enabled) {  // the map before this look, to hold the view against
        map_.log_odds().copyTo(before_);
        before_origin_ = map_.origin();
      }
      // On a patterned floor the appearance model's image carries specks at the tiles' corners: a foot
      // there needs a longer run (FloorMapParams::patterned_foot_pixels).
      map_.integrate(view.binary, est, look_.patterned());
      {  // the feet seen from near (their depth is fine there) for the guard to measure to
        near_feet_.clear();
        for (const Eigen::Vector2d& f : map_.view_feet())
          if ((f - here).norm() <= kRememberRange) near_feet_.push_back(f);
        guard_.remember(near_feet_);
      }
      map_.mark_footprint(est, look_count_ == 1 ? start_radius() : L_.robot_radius);
      // What moved since the last look: the map against this view.
      const Eigen::Vector3d eye(est.x, est.y, est.phi);
      movers_.update(
          t, map_.view_feet(), moved_in(map_.view_feet(), before_, before_origin_, map_.resolution(), C_.movers),
          [&](const Eigen::Vector2d& p) { return sees_floor_at(view.binary, est, p); },
          [&](const Eigen::Vector2d& p, double r) { return still_obstacle_near(p, r); }, &eye);
      // The robot stands on floor: at the start the floor just in front of it must read as floor,
      // or the pipeline's free side does not fit this floor and nothing it shows can be trusted.
      if (look_count_ == 1 && LookStage::floor_ahead(view.binary) < 0.5) {
        lr.action = "stop";
        res_.looks_log.push_back(std::move(lr));
        finish(Outcome::no_path, "the floor in front of the robot reads as obstacle at the start (free side " +
                                     vision::to_string(res_.free_side) + "): no floor to drive on, safe stop");
        break;
      }
      // At the start, look around: the floor beside and behind the robot is needed to move at all.
      if (look_count_ == 1 && C_.plan.look_around) {
        around_left_ = static_cast<int>(std::ceil(2.0 * kPi / around - 1e-6)) - 1;
        around_sign_ = goal_bearing(est) >= 0 ? 1.0 : -1.0;
      }
      if (around_left_ > 0) {
        --around_left_;
        lr.action = "look_around";
        res_.looks_log.push_back(std::move(lr));
        spin(around_sign_ * 2.0 * kPi / std::ceil(2.0 * kPi / around - 1e-6));
        continue;
      }
      // A look the guard asked for: toward floor it would not drive onto unseen.
      if (look_at_) {
        const Eigen::Vector2d target = *look_at_;
        look_at_.reset();
        const Eigen::Vector2d d = target - here;
        const double bearing = robot::wrap_angle(std::atan2(d.y(), d.x()) - est.phi);
        if (std::abs(bearing) > 0.25) {
          lr.action = "turn_to_look";
          res_.looks_log.push_back(std::move(lr));
          spin(bearing);
          continue;
        }
      }
      // Plan.
      PlanRequest request;
      request.binary = &view.binary;
      request.estimate = est;
      request.goal = mission_.goal;
      request.goal_tolerance = mission_.goal_tolerance;
      request.searching = no_path_since_ >= 0.0;
      if (interrupted()) break;
      Plan plan = planner_->plan(request, map_);
      if (plan.status == vision::PlanStatus::no_path && L_.lift_livelock_marks && !livelock_blocks_.empty()) {
        // The marks of earlier livelocks are where the robot could not get on from where it stood,
        // not what it saw: where they wall the goal off they go, and the plan is made on what was
        // seen (the third livelock still ends the run).
        for (const Eigen::Vector2d& b : livelock_blocks_) map_.unblock(b);
        livelock_blocks_.clear();
        plan = planner_->plan(request, map_);
      }
      if (interrupted()) break;
      lr.status = plan.status;
      if (plan.turn_first) {
        lr.action = "turn_to_look";
        lr.path = std::move(plan.path);
        res_.looks_log.push_back(std::move(lr));
        spin(plan.turn);
        continue;
      }
      if (plan.status == vision::PlanStatus::failed || plan.status == vision::PlanStatus::bad_image ||
          plan.status == vision::PlanStatus::bad_goal) {
        finish(Outcome::error, "planner: " + vision::to_string(plan.status) + ": " + plan.message);
        break;
      }
      if (plan.status != vision::PlanStatus::ok) {
        if (no_path_since_ < 0) {
          no_path_since_ = t;
          scan_sign_ = goal_bearing(est) >= 0 ? 1.0 : -1.0;
        }
        if (t - no_path_since_ >= C_.plan.no_path_timeout) {
          lr.action = "stop";
          res_.looks_log.push_back(std::move(lr));
          finish(Outcome::no_path, (plan.why.empty() ? std::string("no path") : plan.why) + " for " +
                                       detail::fixed(t - no_path_since_, 1) + " s: safe stop");
          break;
        }
        lr.action = "scan";
        res_.looks_log.push_back(std::move(lr));
        spin(scan_sign_ * C_.plan.scan_turn);
        continue;
      }
      // Moving obstacles seen lately: look again sooner, and give way where the path meets one.
      const bool dynamic = movers_.active(t);
      if (dynamic && movers_.any_may_move()) {
        const Yield y = yield_to_movers(plan.path, est, t);
        if (y != Yield::follow) {
          lr.action = y == Yield::stand ? "give_way" : "step_aside";
          lr.path = std::move(plan.path);
          res_.looks_log.push_back(std::move(lr));
          give_way(y, est);
          continue;
        }
      }
      planner_->followed();
      // Track, every step guarded.
      long steps = tracker_.follow(plan.path, v_ref_, mission_.goal, mission_.goal_tolerance, plan.speed);
      if (dynamic || (C_.movers.enabled && (movers_.any_may_move() || appeared_near(here))))
        steps = std::min(steps, std::max(2L, std::lround(C_.movers.look_interval / L_.dt)));
      if (C_.movers.enabled && C_.movers.max_look_gap > 0.0)
        steps = std::min(steps, std::max(2L, std::lround(C_.movers.max_look_gap / L_.dt)));
      guard_margin_ = plan.needed_margin - 0.01;  // a narrow passage: the guard lets the robot through
      lr.action = "track";
      lr.tracked_length = tracker_.tracked_length();
      const Eigen::Vector2d aim = truncate(plan.path, lr.tracked_length).back();
      lr.path = std::move(plan.path);
      res_.looks_log.push_back(std::move(lr));
      const TrackEnd end = track(steps);
      if (done_) break;
      if (end.refused && end.verdict.unknown) {
        // Unseen floor ahead: look at it (once from here; if it stays unseen, the way is blocked there).
        const Eigen::Vector2d where = end.verdict.where;
        bool again = false;
        for (const auto& [pos, target] : looked_at_)
          if ((pos - here).norm() < 0.1 && (target - where).norm() < 0.15) again = true;
        if (again) {
          map_.block(where);
        } else {
          looked_at_.push_back({here, where});
          look_at_ = where;
        }
      }
      if (end.refused && end.verdict.mover) {  // a mover in the way: give way, look again (no stall, no livelock)
        if (end.first_step) give_way(yield_to_movers({here, here}, est, platform_.time()), est);
        continue;
      }
      // Giving way is bounded by progress: the count restarts once the robot has got nearer the goal.
      const sim::Pose now = estimate();
      const double to_goal = (Eigen::Vector2d(now.x, now.y) - mission_.goal).norm();
      if (to_goal < give_way_from_ - kGiveWayProgress) {
        give_way_ = 0.0;
        give_way_from_ = to_goal;
      }
      // Refused before moving, look after look (the look's first step stands, the next is refused):
      // as much a stall as a refused first step.
      stood_refusals_ = end.refused && end.stood && !end.verdict.unknown ? stood_refusals_ + 1 : 0;
      const bool stalled = end.refused && !end.verdict.unknown && (end.first_step || stood_refusals_ >= kStoodRefusals);
      if (!stalled) no_path_since_ = -1.0;
      if (stalled) {  // no way forward: as with no path, turn and look elsewhere
        if (no_path_since_ < 0) {
          no_path_since_ = platform_.time();
          scan_sign_ = goal_bearing(est) >= 0 ? 1.0 : -1.0;
        }
        // Within the guard's margin of an obstacle, every step toward the path may come nearer:
        // back away from it first and look again from there; else turn and look elsewhere.
        const bool close = map_.clearance(here) < L_.robot_radius + C_.guard.margin;
        if (!(close && C_.guard.back_off > 0.0 && back_off(est, C_.guard.back_off) > 0.0) && !done_)
          spin(scan_sign_ * C_.plan.scan_turn);
      }
      if (!done_) check_livelock(est, end, aim);
    }
  }

 private:
  sim::Pose estimate() const { return L_.feedback == Feedback::odometry ? odometry_.pose() : *platform_.true_pose(); }
  // What the metrics measure: the true pose where known, else the estimate (the real robot's encoders).
  sim::Pose measured() const { return platform_.true_pose().value_or(odometry_.pose()); }
  double goal_bearing(const sim::Pose& est) const {
    const Eigen::Vector2d g = world_to_robot(est, mission_.goal);
    return std::atan2(-g.x(), g.y());  // counterclockwise positive
  }

  // Ctrl-C between the stages of a look (each stage is short; a look on a large map is not).
  bool interrupted() {
    if (!cancel::requested()) return false;
    finish(Outcome::stopped, "interrupted");
    return true;
  }

  void finish(Outcome o, const std::string& msg) {
    res_.outcome = o;
    res_.message = msg;
    done_ = true;
  }

  bool at_goal() const {
    const sim::Pose p = measured();
    return (Eigen::Vector2d(p.x, p.y) - mission_.goal).norm() <= mission_.goal_tolerance;
  }

  // Progress toward the goal, for the stall limit.
  bool no_progress() {
    if (L_.stall_time <= 0.0) return false;
    const sim::Pose p = measured();
    const double d = (Eigen::Vector2d(p.x, p.y) - mission_.goal).norm();
    if (d < best_goal_distance_ - L_.stall_progress) {  // the first call always: the best starts at infinity
      best_goal_distance_ = d;
      best_since_ = platform_.time();
      return false;
    }
    return platform_.time() - best_since_ >= L_.stall_time;
  }

  // One sampling step with the wheel speeds held; false when the run ends.
  bool advance(StepRecord& rec, const robot::WheelSpeeds& ws, double duration) {
    if (cancel::requested()) return finish(Outcome::stopped, "interrupted"), false;  // Ctrl-C (harmonav/cancel.hpp)
    const int pieces = std::max(1, static_cast<int>(std::ceil(duration / L_.odometry_interval - 1e-9)));
    for (int i = 0; i < pieces; ++i)
      if (!advance_piece(rec, ws, duration / pieces)) return false;
    return true;
  }

  bool advance_piece(StepRecord& rec, const robot::WheelSpeeds& ws, double duration) {
    const sim::Pose before = measured();
    const DriveResult d = platform_.drive(ws, duration, rec);
    if (ws.action == robot::WheelAction::spin_left || ws.action == robot::WheelAction::spin_right)
      res_.turn_time += duration;
    if (!d.ok) {
      finish(d.outcome, d.message);
      return false;
    }
    odometry_.update(wheel_left_.advance(d.dp_left, ws.left * duration),
                     wheel_right_.advance(d.dp_right, ws.right * duration));  // eq. (25)
    rec.dp_left += d.dp_left;
    rec.dp_right += d.dp_right;
    if (!platform_.true_pose()) {
      rec.pose = odometry_.pose();
      const sim::Pose after = odometry_.pose();
      res_.path_length += std::hypot(after.x - before.x, after.y - before.y);
    }
    if (at_goal()) {
      finish(Outcome::reached_goal, "goal reached");
      return false;
    }
    if (platform_.time() >= L_.time_limit) {
      finish(Outcome::timeout, "time limit reached");
      return false;
    }
    if (no_progress()) {
      finish(Outcome::timeout, "no progress toward the goal for " + detail::to_text(L_.stall_time) + " s (stall_time)");
      return false;
    }
    return true;
  }

  // Turn in place by `angle` (estimated), to look elsewhere.
  void spin(double angle) {
    const double rate = 2.0 * C_.look.spin_speed / C_.wheels.wheel_base;  // [rad/s]
    const long steps = std::max(1L, std::lround(std::abs(angle) / (rate * L_.dt)));
    const double s = std::abs(angle) / (static_cast<double>(steps) * L_.dt) * 0.5 * C_.wheels.wheel_base;
    for (long k = 0; k < steps && !done_; ++k) {
      StepRecord rec;
      rec.t = platform_.time();
      rec.look = look_count_;
      rec.estimate = estimate();
      rec.tracking = false;
      robot::WheelSpeeds ws{angle > 0 ? -s : s, angle > 0 ? s : -s,
                            angle > 0 ? robot::WheelAction::spin_left : robot::WheelAction::spin_right};
      rec.v_left = ws.left;
      rec.v_right = ws.right;
      rec.action = ws.action;
      const bool go = advance(rec, ws, L_.dt);
      res_.steps.push_back(rec);
      if (!go) return;
    }
  }

  //! How the tracking of a look ended.
  struct TrackEnd {
    bool refused{false};     //!< the guard refused a step
    bool first_step{false};  //!< ... the very first
    //! ... before the robot had moved: the first, or one after steps that left it where it stood (the
    //! first step of a look stands, r_m' = 0)
    bool stood{false};
    long steps{0};  //!< steps driven
    GuardVerdict verdict;
  };

  // Tracks the path being followed for `steps` steps.
  TrackEnd track(long steps) {
    TrackEnd end;
    const sim::Pose from = estimate();
    for (long k = 0; k < steps && !done_; ++k) {
      const sim::Pose e = estimate();
      StepRecord rec;
      rec.t = platform_.time();
      rec.look = look_count_;
      rec.estimate = e;
      const sim::Pose truth = measured();
      const StepCommand cmd = tracker_.step(k, e);
      rec.r_x = cmd.r_x;
      rec.r_y = cmd.r_y;
      res_.iae_x += std::abs(cmd.r_x - truth.x) * L_.dt;                                   // eq. (11), x axis
      res_.iae_y += std::abs(cmd.r_y - truth.y) * L_.dt;                                   // eq. (11), y axis
      res_.iae_distance += std::hypot(cmd.r_x - truth.x, cmd.r_y - truth.y) * L_.dt;       // to the reference point
      res_.iae_path += distance_to_polyline(tracker_.path(), {truth.x, truth.y}) * L_.dt;  // to the planned path
      rec.u_x = cmd.u_x;
      rec.u_y = cmd.u_y;
      rec.speed = cmd.speed;
      rec.heading_error = cmd.heading_error;
      if (cmd.off_track) {
        ++res_.tracking_aborts;
        break;
      }
      // The guard: this step would bring the footprint onto an obstacle seen before, or onto unseen floor.
      // Refused, the step that follows the path without the controllers is driven if it is allowed.
      const GuardVerdict v = guard_.check(map_, e, cmd, L_.dt, guard_margin_, &movers_, platform_.time());
      StepCommand drive = cmd;
      if (!v.allowed) {
        bool replaced = false;
        if (C_.guard.fallback) {
          drive = tracker_.fallback_step(k, e);
          replaced = guard_.check(map_, e, drive, L_.dt, guard_margin_, &movers_, platform_.time()).allowed;
        }
        if (!replaced) {
          ++res_.guard_stops;
          end.refused = true;
          end.first_step = k == 0;
          end.stood = k == 0 || (std::hypot(e.x - from.x, e.y - from.y) < kStoodStill &&
                                 std::abs(robot::wrap_angle(e.phi - from.phi)) < kStoodStillTurn);
          end.verdict = v;
          break;
        }
        ++res_.guard_fallbacks;
      }
      rec.v_left = drive.wheels.left;
      rec.v_right = drive.wheels.right;
      rec.action = drive.wheels.action;
      bool go = advance(rec, drive.wheels, drive.turn_time);
      if (go && drive.turn_time < L_.dt)
        go = advance(rec, robot::WheelSpeeds{drive.v_after, drive.v_after, robot::WheelAction::straight},
                     L_.dt - drive.turn_time);
      res_.steps.push_back(rec);
      ++end.steps;
      if (!go) break;
    }
    return end;
  }

  // Whether this look's image shows floor at the world point p (seen from the estimate).
  bool sees_floor_at(const cv::Mat& binary, const sim::Pose& est, const Eigen::Vector2d& p) const {
    Eigen::Vector2d px;
    if (!camera_->floor_to_image(RobotFrame(est).to_robot(p), px)) return false;
    const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= binary.cols || v >= binary.rows) return false;
    return binary.at<std::uint8_t>(v, u) != 0;
  }

  enum class Yield { follow, stand, forward, back };

  // What to do about the movers before tracking: follow the path, stand, or step straight forward or
  // back, by the least predicted clearance to them over the horizon. Following is safe when the
  // path kept to at v_ref keeps the margin, or when its next look's part does and standing at its
  // end then does (the robot can always stop and look again); else standing, while that keeps the
  // margin; else whichever keeps farthest. A step aside is judged driven on for the whole horizon
  // as far as the map shows floor clear for the footprint (out of a mover's lane, not one look's
  // interval into it), and is kept the way it went unless the other is clearly better.
  Yield yield_to_movers(const std::vector<Eigen::Vector2d>& path, const sim::Pose& est, double t) {
    const MoverParams& M = C_.movers;
    const double need = L_.robot_radius + M.margin;
    const Eigen::Vector2d here(est.x, est.y);
    const double total = polyline_length(path);
    const int n = std::max(1, static_cast<int>(std::ceil(M.horizon / 0.1)));
    double going = 1e6, stopping = 1e6;
    for (int i = 1; i <= n; ++i) {
      const double tau = M.horizon * i / n;
      going = std::min(going, movers_.clearance(truncate(path, std::min(total, v_ref_ * tau)).back(), t + tau, true));
      stopping = std::min(
          stopping, movers_.clearance(truncate(path, std::min(total, v_ref_ * std::min(tau, M.look_interval))).back(),
                                      t + tau, true));
    }
    const double on_path = std::max(going, stopping);
    if (on_path >= need) return Yield::follow;
    const double standing = movers_.clearance_standing(here, t, M.horizon, true);
    if (standing >= need) return Yield::stand;
    Yield best = on_path >= standing ? Yield::follow : Yield::stand;
    double best_c = std::max(on_path, standing);
    const Eigen::Vector2d ahead(std::cos(est.phi), std::sin(est.phi));
    for (const Yield y : {Yield::forward, Yield::back}) {
      const double sign = y == Yield::forward ? 1.0 : -1.0;
      const double v = escape_speed(sign * ahead, here, t);
      const double reach = clear_run(here, sign * ahead, v * M.horizon);
      double c = 1e6;
      for (int i = 1; i <= n; ++i) {
        const double tau = M.horizon * i / n;
        c = std::min(c, movers_.clearance(here + sign * std::min(v * tau, reach) * ahead, t + tau, true));
      }
      const double bonus = y == last_aside_ ? 0.05 : 0.0;  // no back and forth
      if (c + bonus > best_c + 0.02) {
        best = y;
        best_c = c + bonus;
      }
    }
    last_aside_ = best;
    return best;
  }

  // Whether the map holds the floor of cell (r, c) seen free, with no obstacle cell next to it.
  bool seen_free(int r, int c) const {
    if (map_.state(map_.cell_centre(r, c)) != CellState::free) return false;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || cc < 0 || rr >= map_.rows() || cc >= map_.cols()) return false;
        if (map_.occupied(map_.cell_centre(rr, cc))) return false;
      }
    return true;
  }

  // Something appeared near the robot at this look where the map held floor (a mover the tracker has
  // not made out yet, one pacing on the spot): the next look comes soon.
  bool appeared_near(const Eigen::Vector2d& here) const {
    for (const auto& p : map_.appeared())
      if ((p - here).norm() <= kAppearedNear) return true;
    return false;
  }
  static constexpr double kAppearedNear = 1.5;  // [m]

  // Whether a mapped obstacle foot lies within r of p in a cell that is not a mover's trail (the
  // cells where tracked movers' feet were seen): a wall or a post that turns a mover back.
  bool still_obstacle_near(const Eigen::Vector2d& p, double r) {
    if (!map_.nearer_than(p, r)) return false;
    const double res = map_.resolution();
    const int span = static_cast<int>(std::ceil(r / res)) + 1;
    int r0 = 0, c0 = 0;
    if (!map_.cell_of(p, r0, c0)) return false;
    for (int dr = -span; dr <= span; ++dr)
      for (int dc = -span; dc <= span; ++dc) {
        const int rr = r0 + dr, cc = c0 + dc;
        if (rr < 0 || cc < 0 || rr >= map_.rows() || cc >= map_.cols()) continue;
        const Eigen::Vector2d q = map_.cell_centre(rr, cc);
        if ((q - p).norm() > r + 0.5 * res || !map_.occupied(q) || movers_.on_trail(q)) continue;
        return true;
      }
    return false;
  }
  static constexpr double kRememberRange = 0.5;  // feet seen nearer than this are remembered by the guard [m]

  // How far the footprint can drive straight from p along the unit vector d, at most `up_to` [m]:
  // on floor the map knows, keeping the guard's margin from its obstacles.
  double clear_run(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double up_to) {
    const double keep = L_.robot_radius + C_.guard.margin, step = 0.5 * map_.resolution();
    double run = 0.0;
    for (double s = step; s <= up_to + 1e-9; s += step) {
      const Eigen::Vector2d q = p + s * d;
      if (map_.clearance(q) < keep || !map_.known(q + L_.robot_radius * d)) break;
      run = s;
    }
    return run;
  }

  // Gives way for a look's interval: stands, or steps aside and stands for the rest; a safe stop once
  // the movers have kept the way blocked for max_give_way without the robot getting on.
  void give_way(Yield y, const sim::Pose& est) {
    if (y == Yield::follow) y = Yield::stand;
    double given = y == Yield::stand ? 0.0 : step_aside(y, est);
    if (given < C_.movers.look_interval - 1e-9 && !done_) given += stand(C_.movers.look_interval - given);
    give_way_ += given;
    res_.give_way_time += given;
    if (!done_ && give_way_ >= C_.movers.max_give_way)
      finish(Outcome::no_path, "moving obstacles kept the way blocked for " + detail::fixed(give_way_, 1) +
                                   " s without getting nearer the goal (giving way near (" + detail::fixed(est.x, 1) +
                                   ", " + detail::fixed(est.y, 1) + ")): safe stop");
  }

  double aside_speed() const { return std::min(C_.wheels.max_wheel_speed, std::max(v_ref_, C_.look.spin_speed)); }

  // The speed of a step aside along the unit vector d from p at time t: aside_speed, or faster than
  // a moving track near it that follows the robot that way (a mover coming at it head-on).
  double escape_speed(const Eigen::Vector2d& d, const Eigen::Vector2d& p, double t) const {
    double v = aside_speed();
    for (const MoverTrack& k : movers_.tracks())
      if (k.moving(C_.movers.min_speed) && (k.predict(t) - p).norm() <= kEscapeNear)
        v = std::max(v, k.velocity.dot(d) + kEscapeLead);
    return std::min(C_.wheels.max_wheel_speed, v);
  }
  static constexpr double kEscapeNear = 2.0;  // tracks this near count [m]
  static constexpr double kEscapeLead = 0.1;  // faster than such a track by this [m/s]

  // Stands still for `duration` [s] (the wheels stopped, a collision still possible); returns the time stood.
  double stand(double duration) {
    const long steps = std::max(1L, std::lround(duration / L_.dt));
    long k = 0;
    for (; k < steps && !done_; ++k) {
      StepRecord rec;
      rec.t = platform_.time();
      rec.look = look_count_;
      rec.estimate = estimate();
      rec.tracking = false;
      const robot::WheelSpeeds ws{0.0, 0.0, robot::WheelAction::stop};
      rec.action = ws.action;
      const bool go = advance(rec, ws, L_.dt);
      res_.steps.push_back(rec);
      if (!go) break;
    }
    return static_cast<double>(k) * L_.dt;
  }

  // Drives straight forward or back for a look's interval, out of a mover's way, every step guarded
  // (the map and the movers); returns the time it took.
  double step_aside(Yield y, const sim::Pose& start) {
    const double sign = y == Yield::forward ? 1.0 : -1.0;
    const double v = sign * escape_speed(sign * Eigen::Vector2d(std::cos(start.phi), std::sin(start.phi)),
                                         {start.x, start.y}, platform_.time());
    const long steps = std::max(1L, std::lround(C_.movers.look_interval / L_.dt));
    return static_cast<double>(drive_straight(v, steps, start)) * L_.dt;
  }

  // Backs away from the obstacle the guard keeps the robot from, straight forward or back
  // (whichever raises the clearance), about `distance` [m], every step guarded; returns the
  // distance driven [m]. 0 when the clearance rises sideways only (a straight move does not help).
  double back_off(const sim::Pose& start, double distance) {
    const Eigen::Vector2d here(start.x, start.y);
    const double h = 0.02;
    const Eigen::Vector2d dx(h, 0.0), dy(0.0, h);
    const Eigen::Vector2d grad((map_.clearance(here + dx) - map_.clearance(here - dx)) / (2 * h),
                               (map_.clearance(here + dy) - map_.clearance(here - dy)) / (2 * h));
    const double along = grad.dot(Eigen::Vector2d(std::cos(start.phi), std::sin(start.phi)));
    if (!(grad.norm() > 0.2) || std::abs(along) < 0.3 * grad.norm()) return 0.0;
    const double speed = std::min(aside_speed(), distance / L_.dt);
    const long steps = std::max(1L, std::lround(distance / (speed * L_.dt)));
    return static_cast<double>(drive_straight(along > 0 ? speed : -speed, steps, start)) * speed * L_.dt;
  }

  // Drives straight at v [m/s] (negative: back) for up to `steps` steps, every step guarded (the
  // map and the movers); returns the steps driven.
  long drive_straight(double v, long steps, const sim::Pose& start) {
    long k = 0;
    for (; k < steps && !done_; ++k) {
      const sim::Pose e = k == 0 ? start : estimate();
      StepCommand cmd;
      cmd.wheels = {v, v, robot::WheelAction::straight};
      cmd.body = robot::body_velocity(cmd.wheels, C_.wheels.wheel_base);
      cmd.speed = std::abs(v);
      cmd.turn_time = L_.dt;
      cmd.v_after = 0.0;
      const GuardVerdict g = guard_.check(map_, e, cmd, L_.dt, -1.0, &movers_, platform_.time());
      if (!g.allowed) {
        ++res_.guard_stops;
        break;
      }
      StepRecord rec;
      rec.t = platform_.time();
      rec.look = look_count_;
      rec.estimate = e;
      rec.tracking = false;
      rec.v_left = rec.v_right = v;
      rec.action = cmd.wheels.action;
      const bool go = advance(rec, cmd.wheels, L_.dt);
      res_.steps.push_back(rec);
      if (!go) break;
    }
    return k;
  }

  // The same plan again and again without getting anywhere: block where the robot keeps trying to
  // go and plan around it; after a few times, stop safely and say what blocks the way.
  void check_livelock(const sim::Pose& est, const TrackEnd& end, const Eigen::Vector2d& aim) {
    const Eigen::Vector2d here(est.x, est.y);
    recent_.push_back(here);
    const std::size_t window = static_cast<std::size_t>(L_.livelock_looks);
    if (window == 0 || recent_.size() < window) return;
    while (recent_.size() > window) recent_.erase(recent_.begin());
    for (const auto& p : recent_)
      if ((p - recent_.front()).norm() > L_.livelock_distance) return;
    ++res_.livelocks;
    recent_.clear();
    // Where the robot keeps trying to go: the unseen floor the guard refused, else the end of the
    // tracked part; at least a little beyond the footprint (never where the robot stands).
    Eigen::Vector2d blocked = end.refused && end.verdict.unknown ? end.verdict.where : aim;
    const double reach = L_.robot_radius + C_.guard.margin + 0.05;
    if ((blocked - here).norm() < reach) {
      const Eigen::Vector2d d = (blocked - here).norm() > 1e-6 ? Eigen::Vector2d((blocked - here).normalized())
                                                               : Eigen::Vector2d(std::cos(est.phi), std::sin(est.phi));
      blocked = here + reach * d;
    }
    if (res_.livelocks >= 3) {
      finish(Outcome::no_path,
             "livelock: " + std::to_string(window) + " looks in a row within " + detail::to_text(L_.livelock_distance) +
                 " m of (" + detail::fixed(here.x(), 3) + ", " + detail::fixed(here.y(), 3) +
                 ") three times; the way is blocked near (" + detail::fixed(blocked.x(), 3) + ", " +
                 detail::fixed(blocked.y(), 3) + ")" +
                 (end.refused ? (end.verdict.unknown ? " (floor never seen)" : " (an obstacle the guard keeps off)")
                              : "") +
                 ": safe stop");
      return;
    }
    map_.block(blocked);
    livelock_blocks_.push_back(blocked);
  }

  // The floor taken as the robot's own at the first look: its footprint and the camera's blind
  // zone; without the look around also the floor beside the start that the camera's view reaches
  // only once the robot has driven past it (the footprint's side at radius / sin(half view) from
  // the start), since nothing will look there and the guard refuses every step onto unseen floor.
  double start_radius() const {
    const double r = std::max(L_.robot_radius, map_.blind_radius());
    if (C_.plan.look_around) return r;
    return std::max(r, L_.robot_radius / std::max(std::sin(half_view_angle(*camera_)), 0.1));
  }
  double look_around_step() const { return std::clamp(2.0 * 0.85 * half_view_angle(*camera_), 0.3, kPi / 2); }

  const NavConfig& C_;
  const NavParams& L_;
  const double v_ref_;
  Platform& platform_;
  const Mission& mission_;
  NavResult& res_;
  LookStage look_;
  FloorMap map_;
  std::unique_ptr<PathPlanner> planner_;
  Guard guard_;
  MoverWatch movers_;
  std::vector<Eigen::Vector2d> near_feet_;  // this look's feet near the robot
  cv::Mat before_;                          // the map's log-odds before the last look
  Eigen::Vector2d before_origin_{0, 0};
  Tracker tracker_;
  robot::Odometry odometry_;
  WheelTravel wheel_left_, wheel_right_;
  std::shared_ptr<const vision::CameraModel> camera_;
  bool done_{false};
  double guard_margin_{-1.0};  // the margin the guard keeps for the path being followed
  double give_way_{0.0};       // time given way to movers since the robot last got nearer the goal [s]
  double give_way_from_{std::numeric_limits<double>::infinity()};  // the goal distance then [m]
  static constexpr double kGiveWayProgress = 0.25;                 // nearer by this: progress [m]
  Yield last_aside_{Yield::follow};                                // the last step aside's way
  int around_left_{0};                                             // turns of the look around still to go
  double around_sign_{1.0};
  std::optional<Eigen::Vector2d> look_at_;         // asked for by the guard
  static constexpr double kStoodStill = 0.005;     // moved less than this since the look: stood [m]
  static constexpr double kStoodStillTurn = 0.02;  // and turned less than this [rad]
  static constexpr int kStoodRefusals = 3;         // looks in a row refused before moving: a stall
  int stood_refusals_{0};
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> looked_at_;  // (from, toward)
  std::vector<Eigen::Vector2d> recent_;                                 // where the last looks tracked from
  std::vector<Eigen::Vector2d> livelock_blocks_;  // the cells check_livelock blocked, until they wall the goal off
  int look_count_{0};
  double no_path_since_{-1.0};
  double scan_sign_{1.0};  // one direction for the whole of a no-path episode
  double best_goal_distance_{std::numeric_limits<double>::infinity()};
  double best_since_{0.0};
};

}  // namespace

NavResult Pilot::run(Platform& outer, const Mission& mission, RunObserver* observer) const noexcept {
  NavResult res;
  std::optional<internal::ObservedPlatform> observed;
  if (observer) observed.emplace(outer, res, *observer);
  Platform& platform = observed ? static_cast<Platform&>(*observed) : outer;
  const auto wall0 = std::chrono::steady_clock::now();
  const NavParams& L = config_.loop;
  const Eigen::Vector2d start_xy(mission.start.x, mission.start.y);
  const double optimal_length =
      mission.optimal_length > 0.0 ? mission.optimal_length : (mission.goal - start_xy).norm();
  res.reference_speed = v_ref_;
  res.optimal_time = optimal_length / (L.score_speed > 0.0 ? L.score_speed : v_ref_);
  try {
    Run run(config_, controllers_, camera_, v_ref_, platform, mission, res);
    run.execute();
    if (L.keep_map) res.map = run.snapshot();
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
