// Tests of the navigation loop's stages, one at a time: the robot-world transform,
// look, plan (both kinds behind one interface), guard and track.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/nav/guard.hpp"
#include "harmonav/nav/look.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/track.hpp"
#include "nav_support.hpp"

using namespace harmonav;
using namespace harmonav::nav;
using nav_test::binary_view;
using nav_test::StillPlatform;
using nav_test::straight_step;

namespace {
constexpr double kPi = 3.14159265358979323846;

World one_cylinder(const Eigen::Vector2d& at, double radius = 0.2) {
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  Obstacle o;
  o.position = at;
  o.radius = radius;
  w.obstacles.push_back(o);
  return w;
}
}  // namespace

TEST(Frames, RobotFrameRoundTripsAndPointsForward) {
  const sim::Pose pose{1.0, -2.0, 0.7};
  const RobotFrame f(pose);
  const Eigen::Vector2d ahead = f.to_world(0.0, 1.0);
  EXPECT_NEAR(ahead.x(), 1.0 + std::cos(0.7), 1e-12);  // forward is the heading
  EXPECT_NEAR(ahead.y(), -2.0 + std::sin(0.7), 1e-12);
  const Eigen::Vector2d right = f.to_world(1.0, 0.0);
  EXPECT_NEAR(right.x(), 1.0 + std::sin(0.7), 1e-12);  // right is the heading minus 90 degrees
  EXPECT_NEAR(right.y(), -2.0 - std::cos(0.7), 1e-12);
  const Eigen::Vector2d p(0.3, -1.7);
  EXPECT_NEAR((f.to_robot(f.to_world(p)) - p).norm(), 0.0, 1e-12);
  EXPECT_NEAR((world_to_robot(pose, robot_to_world(pose, p)) - p).norm(), 0.0, 1e-12);
  const Eigen::Vector2d d = f.direction_to_robot(std::cos(0.7), std::sin(0.7));
  EXPECT_NEAR((d - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Frames, TheRendererAndTheMapAgreeWithTheTransform) {
  // An obstacle placed ahead-left in the robot frame is drawn where the camera sees that
  // robot-frame point, and the map marks the world point the transform gives.
  auto cam = default_camera();
  const sim::Pose pose{2.0, 1.0, 2.3};
  const Eigen::Vector2d foot_r(-0.35, 1.6);
  World w = one_cylinder(robot_to_world(pose, foot_r + Eigen::Vector2d(0.0, 0.2)));
  w.obstacles[0].colour = {0, 0, 220};
  w.obstacles[0].stripes = 0.0;
  Renderer r(cam);
  cv::Mat frame;
  ASSERT_TRUE(r.render(w, pose, 0.0, frame));
  Eigen::Vector3d px;
  ASSERT_TRUE(cam->project({foot_r.x(), foot_r.y() + 0.02, 0.1}, px));
  EXPECT_GT(frame.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()))[2], 80);
  FloorMap map({-3, -3, 6, 6}, cam);
  ASSERT_TRUE(map.integrate(binary_view(w, pose, cam), pose));
  EXPECT_TRUE(map.occupied(robot_to_world(pose, foot_r + Eigen::Vector2d(0.0, 0.03))));
  EXPECT_FALSE(map.occupied(robot_to_world(pose, {0.0, 0.8})));
}

TEST(LookStage, RunsThePipelineScalesFramesAndDecidesTheFreeSideOnce) {
  auto cam = default_camera();
  World w = one_cylinder({0.0, 2.0});
  StillPlatform platform(w, cam, w.start);
  vision::PipelineParams pp;
  pp.free_side = vision::FreeSide::floor;
  LookParams lp;
  lp.look_time = 0.5;
  LookStage look(cam, pp, lp);
  View view;
  Outcome o;
  std::string msg;
  ASSERT_TRUE(look.look(platform, view, o, msg)) << msg;
  EXPECT_EQ(view.binary.size(), cv::Size(cam->width(), cam->height()));
  EXPECT_EQ(view.binary.at<std::uint8_t>(cam->height() - 2, cam->width() / 2), 255);  // the floor ahead
  EXPECT_EQ(look.free_side(), vision::FreeSide::bright);  // the light floor, decided on the first frame
  EXPECT_DOUBLE_EQ(platform.time(), 0.5);                 // the look took look_time
  // The same camera at twice the resolution is scaled; another aspect ratio is refused.
  cv::Mat big;
  cv::resize(view.frame, big, cv::Size(2 * cam->width(), 2 * cam->height()));
  platform.frame_override_ = big;
  ASSERT_TRUE(look.look(platform, view, o, msg)) << msg;
  EXPECT_EQ(view.frame.size(), cv::Size(cam->width(), cam->height()));
  platform.frame_override_ = cv::Mat(100, 300, CV_8UC3, cv::Scalar::all(128));
  EXPECT_FALSE(look.look(platform, view, o, msg));
  EXPECT_EQ(o, Outcome::error);
  EXPECT_NE(msg.find("camera file"), std::string::npos) << msg;
  // Recording every third look: looks 1, 4, 7.
  lp.record_frames_every = 3;
  LookStage rec(cam, pp, lp);
  EXPECT_TRUE(rec.records(1));
  EXPECT_FALSE(rec.records(2));
  EXPECT_TRUE(rec.records(4));
  lp.look_time = -1.0;
  try {
    LookStage bad(cam, pp, lp);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "look_time");
  }
}

TEST(PlanStage, BothKindsAnswerThroughOneInterface) {
  auto cam = default_camera();
  World w = one_cylinder({0.15, 2.0});
  const cv::Mat binary = binary_view(w, w.start, cam);
  for (PlannerKind kind : {PlannerKind::floor_map, PlannerKind::image}) {
    PlanParams pp;
    pp.kind = kind;
    std::unique_ptr<PathPlanner> planner = make_path_planner(pp, cam, 0.2);
    FloorMap map({-3, -1, 3, 6}, cam);
    map.integrate(binary, w.start);
    PlanRequest q;
    q.binary = &binary;
    q.estimate = w.start;
    q.goal = w.goal;
    const Plan plan = planner->plan(q, map);
    ASSERT_EQ(plan.status, vision::PlanStatus::ok) << to_string(kind);
    EXPECT_FALSE(plan.turn_first) << to_string(kind);
    ASSERT_GE(plan.path.size(), 2u);
    EXPECT_NEAR((plan.path.front() - Eigen::Vector2d(0.0, 0.0)).norm(), 0.0, 0.05) << to_string(kind);
    EXPECT_LE(polyline_length(plan.path), pp.horizon + 1.5) << to_string(kind);
    for (std::size_t i = 1; i < plan.path.size(); ++i)
      for (double a = 0; a <= 1.0; a += 0.05)
        EXPECT_GT(w.clearance(plan.path[i - 1] + a * (plan.path[i] - plan.path[i - 1]), 0.0), 0.15) << to_string(kind);
    EXPECT_EQ(kind == PlannerKind::image, plan.pixels.size() > 0);
    // A goal behind the robot: the image planner turns toward it first; the map planner
    // plans there through what it has not seen, then turns to look where the path goes.
    q.goal = {0.0, -3.0};
    const Plan behind = planner->plan(q, map);
    EXPECT_TRUE(behind.turn_first) << to_string(kind);
    EXPECT_GT(std::abs(behind.turn), 1.5) << to_string(kind);
  }
  PlanParams bad;
  bad.horizon = 0.0;
  EXPECT_THROW(make_path_planner(bad, cam, 0.2), ConfigError);
  EXPECT_EQ(planner_kind_from_string("image"), PlannerKind::image);
  EXPECT_THROW(planner_kind_from_string("rrt"), ConfigError);
}

TEST(PlanStage, TheMapPlannerTurnsToLookAtMostTwiceInARow) {
  auto cam = default_camera();
  PlanParams pp;
  auto planner = make_path_planner(pp, cam, 0.2);
  FloorMap map({-3, -3, 3, 3}, cam);
  PlanRequest q;
  cv::Mat binary(cam->height(), cam->width(), CV_8UC1, cv::Scalar(255));
  q.binary = &binary;
  q.estimate = {0.0, 0.0, kPi / 2};
  q.goal = {0.0, -2.5};
  EXPECT_TRUE(planner->plan(q, map).turn_first);
  EXPECT_TRUE(planner->plan(q, map).turn_first);
  EXPECT_FALSE(planner->plan(q, map).turn_first);  // the third time: follow the path
  planner->followed();
  EXPECT_TRUE(planner->plan(q, map).turn_first);
}

TEST(GuardStage, RefusesAStepOntoAMappedObstacleAndAllowsMovingAway) {
  auto cam = default_camera();
  World w = one_cylinder({0.0, 0.9});
  FloorMap map({-3, -1, 3, 6}, cam);
  ASSERT_TRUE(map.integrate(binary_view(w, w.start, cam), w.start));
  GuardParams seen_or_not;
  seen_or_not.unknown = false;  // one look from the start: the floor beside it is unseen (test_nav_guard.cpp)
  Guard guard(seen_or_not, 0.2);
  const double dt = 0.1;
  const StepCommand fwd = straight_step(0.5, dt);
  const sim::Pose near{0.0, 0.47, kPi / 2};                      // 0.23 m from the cylinder's front
  EXPECT_TRUE(guard.allows(map, {0.0, 0.0, kPi / 2}, fwd, dt));  // far enough still
  EXPECT_FALSE(guard.allows(map, near, fwd, dt));                // into it
  StepCommand back = straight_step(-0.5, dt);
  EXPECT_TRUE(guard.allows(map, near, back, dt));  // away from it
  // Already within the margin (it got there): a step that does not come nearer may go.
  const sim::Pose inside{0.0, 0.53, kPi / 2};
  back = straight_step(-0.1, dt);
  EXPECT_TRUE(guard.allows(map, inside, back, dt));
  EXPECT_FALSE(guard.allows(map, inside, fwd, dt));
  // A settled turn: the turn, then straight for the rest of the step toward the obstacle.
  StepCommand turn;
  turn.wheels = {0.0, 0.5, robot::WheelAction::turn_left};
  turn.body = {0.25, 0.5 / 0.34};
  turn.turn_time = 0.02;
  turn.v_after = 0.5;
  EXPECT_FALSE(guard.allows(map, near, turn, dt));
  GuardParams off;
  off.enabled = false;
  EXPECT_TRUE(Guard(off, 0.2).allows(map, near, fwd, dt));
  GuardParams bad;
  bad.margin = -0.1;
  EXPECT_THROW(Guard(bad, 0.2), ConfigError);
}

TEST(TrackStage, FollowsAFractionAndCommandsTheWheels) {
  const control::ControllerPair pair = default_controller_pair();
  const robot::WheelParams wp = default_config(0.4).wheels;
  TrackParams tp;
  Tracker tracker(pair, tp, wp, 0.1);
  const sim::Pose start{0.0, 0.0, kPi / 2};
  tracker.reset(start);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {0.0, 2.0}};
  const long steps = tracker.follow(path, 0.4, {0.0, 10.0}, 0.3);
  EXPECT_DOUBLE_EQ(tracker.tracked_length(), 0.5);  // 25 % of 2 m
  EXPECT_EQ(steps, 13);                             // 0.5 m at 0.4 m/s, every 0.1 s
  StepCommand c0 = tracker.step(0, start);
  EXPECT_DOUBLE_EQ(c0.r_y, 0.0);
  EXPECT_FALSE(c0.off_track);
  const sim::Pose later{0.0, 0.2, kPi / 2};
  StepCommand c = tracker.step(5, later);
  EXPECT_NEAR(c.r_y, 0.2, 1e-9);
  EXPECT_GT(c.u_y, 0.2);  // the reference moves ahead at 0.4 m/s
  EXPECT_EQ(c.wheels.action, robot::WheelAction::straight);
  EXPECT_DOUBLE_EQ(c.turn_time, 0.1);
  // Far from the reference: off the track.
  EXPECT_TRUE(tracker.step(6, {0.5, 0.2, kPi / 2}).off_track);
  // A path that ends at the goal within 1 m is tracked whole.
  tracker.follow({{0.0, 0.0}, {0.0, 0.8}}, 0.4, {0.0, 0.8}, 0.3);
  EXPECT_DOUBLE_EQ(tracker.tracked_length(), 0.8);
  // first_step_rate: the first step sees the path's rate, not the hold's 0.
  tp.first_step_rate = true;
  Tracker fsr(pair, tp, wp, 0.1);
  fsr.reset(start);
  fsr.follow(path, 0.4, {0.0, 10.0}, 0.3);
  tracker.reset(start);
  tracker.follow(path, 0.4, {0.0, 10.0}, 0.3);
  EXPECT_GT(fsr.step(0, start).u_y, tracker.step(0, start).u_y + 0.1);
  tp.fraction = 0.0;
  EXPECT_THROW(Tracker(pair, tp, wp, 0.1), ConfigError);
}

TEST(TrackStage, SettledTurnsStopOnTheHeading) {
  const control::ControllerPair pair = default_controller_pair();
  const robot::WheelParams wp = default_config(0.4).wheels;
  TrackParams tp;
  Tracker settle(pair, tp, wp, 1.0);
  tp.turns = TurnMode::held;
  Tracker held(pair, tp, wp, 1.0);
  // the path goes +y, 17 degrees to the left: a pivot turn that the default robot's servos (0.18 m/s,
  // 0.61 rad/s about one wheel) finish within the 1-s step
  const sim::Pose start{0.0, 0.0, kPi / 2 - 0.3};
  for (Tracker* t : {&settle, &held}) {
    t->reset(start);
    t->follow({{0.0, 0.0}, {0.0, 4.0}}, 0.4, {0.0, 10.0}, 0.3);
  }
  const StepCommand s = settle.step(1, start), h = held.step(1, start);
  ASSERT_EQ(s.wheels.action, robot::WheelAction::turn_left);
  EXPECT_LT(s.turn_time, 1.0);
  EXPECT_NEAR(s.turn_time * s.body.omega, std::abs(s.heading_error), 1e-9);
  EXPECT_DOUBLE_EQ(h.turn_time, 1.0);
  EXPECT_EQ(turn_mode_from_string("held"), TurnMode::held);
  EXPECT_THROW(turn_mode_from_string("spin"), ConfigError);
}
