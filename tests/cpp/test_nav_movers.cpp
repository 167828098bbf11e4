// Tests of moving obstacles in the navigation loop (nav/movers.hpp), and of the loop's safety
// whatever the controllers: the guard, the tracking aborts, the livelock stop.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harmonav/design/axis.hpp"
#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/guard.hpp"
#include "harmonav/nav/movers.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/simulated_platform.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/rng.hpp"
#include "nav_support.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
constexpr double kPi = 3.14159265358979323846;

//! The feet a camera at `eye` sees of a disc (its near half, every 2.5 cm).
std::vector<Eigen::Vector2d> near_side(const Eigen::Vector2d& centre, double radius, const Eigen::Vector2d& eye) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d toward = (eye - centre).normalized();
  const double a0 = std::atan2(toward.y(), toward.x());
  const int n = std::max(3, static_cast<int>(std::ceil(kPi * radius / 0.025)));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 - kPi / 2 + kPi * i / n;
    out.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

const auto kNothingInView = [](const Eigen::Vector2d&) { return false; };

MoverParams on() {
  MoverParams p;
  p.enabled = true;
  return p;
}
}  // namespace

TEST(MoverWatch, EstimatesTheVelocityOfWhatMovedBetweenLooksAndPredictsIt) {
  MoverWatch watch(on());
  const Eigen::Vector2d eye(0.0, 0.0), v(0.3, 0.0);
  for (int k = 0; k < 4; ++k) {  // a disc crossing at 0.3 m/s, on floor seen free before: every foot moved in
    const double t = 0.5 * k;
    const auto feet = near_side(Eigen::Vector2d(-0.6, 2.0) + v * t, 0.2, eye);
    watch.update(t, feet, feet, kNothingInView);
  }
  ASSERT_EQ(watch.tracks().size(), 1u);
  const MoverTrack& tr = watch.tracks()[0];
  EXPECT_TRUE(tr.velocity_known);
  EXPECT_NEAR(tr.velocity.x(), 0.3, 0.03);
  EXPECT_NEAR(tr.velocity.y(), 0.0, 0.03);
  EXPECT_NEAR(tr.turn_rate, 0.0, 0.05);
  EXPECT_TRUE(watch.active(2.0));
  EXPECT_FALSE(watch.active(2.0 + watch.params().linger + 1.0));
  // Two seconds after the last look it is 0.6 m further on: the clearance of its front then is about 0,
  // of its front when last seen the distance to the disc 0.6 m on, less the widening.
  const double t = 1.5 + 2.0;
  const Eigen::Vector2d front_then = Eigen::Vector2d(-0.6 + 0.3 * 1.5, 1.8);
  EXPECT_LT(watch.clearance(front_then + v * 2.0, t), 0.05);
  EXPECT_NEAR(watch.clearance(front_then, t), std::hypot(0.6, 0.2) - 0.2 - watch.params().growth * 2.0, 0.04);
  // Standing where it will pass: unsafe over the next seconds, safe behind it.
  EXPECT_LT(watch.clearance_standing(front_then + v * 1.0 - Eigen::Vector2d(0.0, 0.1), 1.5, 4.0), 0.1);
  EXPECT_GT(watch.clearance_standing(front_then - Eigen::Vector2d(0.8, 0.0), 1.5, 2.0), 0.3);
}

TEST(MoverWatch, FollowsACircleAndForgetsWhatTheViewShowsGone) {
  MoverWatch watch(on());
  const Eigen::Vector2d eye(0.0, 0.0), centre(0.0, 2.5);
  const double R = 0.8, w = 0.3 / 0.8;  // 0.3 m/s on a circle of 0.8 m
  for (int k = 0; k < 8; ++k) {
    const double t = 0.5 * k, a = w * t;
    const auto feet = near_side(centre + R * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.15, eye);
    watch.update(t, feet, feet, kNothingInView);
  }
  ASSERT_EQ(watch.tracks().size(), 1u);
  EXPECT_NEAR(watch.tracks()[0].turn_rate, w, 0.15);
  EXPECT_NEAR(watch.tracks()[0].velocity.norm(), 0.3, 0.05);
  // The next look shows floor where it should be, and nothing moved in: it is gone.
  watch.update(4.0, {}, {}, [](const Eigen::Vector2d&) { return true; });
  EXPECT_TRUE(watch.tracks().empty());
  EXPECT_GT(watch.clearance({0.0, 2.5}, 4.0), 1e5);
}

TEST(MoverWatch, StillObstaclesNoiseAndShiftedWallsAreNoMovers) {
  MoverWatch watch(on());
  const auto post = near_side({0.5, 2.0}, 0.2, {0.0, 0.0});
  watch.update(0.0, post, {}, kNothingInView);  // seen where the map held it: nothing moved in
  EXPECT_TRUE(watch.tracks().empty());
  watch.update(0.5, post, {post[0], post[1]}, kNothingInView);  // two feet: under min_points
  EXPECT_TRUE(watch.tracks().empty());
  std::vector<Eigen::Vector2d> wall;
  for (double x = -1.0; x <= 1.0; x += 0.025) wall.push_back({x, 3.0});
  watch.update(1.0, wall, wall, kNothingInView);  // a whole wall a cell off (odometry): wider than a mover
  EXPECT_TRUE(watch.tracks().empty());
  EXPECT_FALSE(watch.active(1.0));
  // Seen twice at one place: a track, but a still one.
  watch.update(1.5, post, post, kNothingInView);
  watch.update(2.0, post, post, kNothingInView);
  ASSERT_EQ(watch.tracks().size(), 1u);
  EXPECT_TRUE(watch.tracks()[0].velocity_known);
  EXPECT_FALSE(watch.any_moving());
  EXPECT_FALSE(watch.active(2.0));
  EXPECT_GT(watch.clearance({0.5, 2.0}, 2.0, true), 1e5);    // not among the moving
  EXPECT_NEAR(watch.clearance({0.5, 2.0}, 2.0), 0.2, 0.01);  // but the guard keeps off it (its centre)
  MoverParams bad;
  bad.max_speed = 0.0;
  EXPECT_THROW(MoverWatch{bad}, ConfigError);
  bad = MoverParams{};
  bad.min_points = 0;
  try {
    MoverWatch{bad};
    FAIL() << "min_points 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "min_points");
  }
}

// A mover slower than still_gap per look: seen every 0.1 s, its feet never land away from the cells
// the last look mapped, so nothing of it moves in (movers_0022 of seed 64481, docs/navigation.md,
// "Following a track through the looks").
TEST(MoverWatch, ASlowMoverSeenByQuickLooksFromOneSpotIsFoundMoving) {
  const Eigen::Vector3d eye(0.0, 0.0, kPi / 2);
  const Eigen::Vector2d v(0.13, 0.0);
  for (const bool follow : {true, false}) {
    MoverParams p = on();
    p.follow = follow;
    MoverWatch watch(p), still(p);
    for (int k = 0; k <= 20; ++k) {  // 2 s, a look every 0.1 s, nothing moved in
      const double t = 0.1 * k;
      watch.update(t, near_side(Eigen::Vector2d(-0.3, 0.8) + v * t, 0.15, eye.head<2>()), {}, kNothingInView, {}, &eye);
      still.update(t, near_side({0.3, 1.2}, 0.15, eye.head<2>()), {}, kNothingInView, {}, &eye);
    }
    EXPECT_TRUE(still.tracks().empty());  // a post seen from one spot: the same feet every time
    if (!follow) {
      EXPECT_TRUE(watch.tracks().empty());
      continue;
    }
    ASSERT_EQ(watch.tracks().size(), 1u);
    EXPECT_TRUE(watch.any_moving());
    EXPECT_TRUE(watch.active(2.0));
    EXPECT_NEAR(watch.tracks()[0].velocity.x(), 0.13, 0.03);
    EXPECT_NEAR(watch.tracks()[0].velocity.y(), 0.0, 0.03);
  }
}

// A track made from what moved in, then seen at quick looks while the robot drives on: followed
// through its blob, it gets its velocity; a post the robot drives past does not.
TEST(MoverWatch, ATrackIsFollowedThroughTheLooksWhileTheRobotDrives) {
  const Eigen::Vector2d v(-0.13, 0.0);
  const auto mover = [&](double t) -> Eigen::Vector2d { return Eigen::Vector2d(0.4, 1.0) + v * t; };
  for (const bool follow : {true, false}) {
    MoverParams p = on();
    p.follow = follow;
    MoverWatch watch(p);
    for (int k = 0; k <= 20; ++k) {
      const double t = 0.1 * k;
      const Eigen::Vector3d eye(0.0, 0.12 * t, kPi / 2);  // driving ahead at 0.12 m/s
      auto feet = near_side(mover(t), 0.15, eye.head<2>());
      const auto moved = k == 0 ? feet : std::vector<Eigen::Vector2d>{};  // the first look: on floor seen free
      const auto post = near_side({-0.5, 1.3}, 0.12, eye.head<2>());
      feet.insert(feet.end(), post.begin(), post.end());
      watch.update(t, feet, moved, kNothingInView, {}, &eye);
    }
    if (!follow) {  // seen once: its velocity never known
      ASSERT_EQ(watch.tracks().size(), 1u);
      EXPECT_FALSE(watch.tracks()[0].velocity_known);
      continue;
    }
    ASSERT_EQ(watch.tracks().size(), 1u);  // the post gave no track
    const MoverTrack& tr = watch.tracks()[0];
    EXPECT_TRUE(tr.moving(p.min_speed));
    EXPECT_NEAR(tr.velocity.x(), -0.13, 0.03);
    EXPECT_NEAR(tr.velocity.y(), 0.0, 0.03);
    EXPECT_NEAR(tr.seen, 2.0, 1e-9);
    EXPECT_LT((tr.predict(3.0) - (mover(3.0) + (tr.centre - mover(2.0)))).norm(), 0.05);
  }
}

TEST(MoverWatch, TheGuardKeepsStepsOffAMoversPredictedPlace) {
  auto cam = default_camera();
  FloorMap map({-3, -1, 3, 6}, cam);
  map.mark_footprint({0.0, 0.0, kPi / 2}, 1.5);  // known floor all around, no obstacle on the map
  MoverWatch watch(on());
  const Eigen::Vector2d eye(0.0, 0.0), v(0.0, -0.3);  // coming straight at the robot
  for (int k = 0; k < 3; ++k) {
    const auto feet = near_side(Eigen::Vector2d(0.0, 1.4) + v * (0.5 * k), 0.2, eye);
    watch.update(0.5 * k, feet, feet, kNothingInView);
  }
  ASSERT_EQ(watch.tracks().size(), 1u);  // its front 0.9 m ahead at t = 1, 0.3 m at t = 3
  Guard guard(GuardParams{}, 0.2);
  const double dt = 0.1;
  const StepCommand fwd = nav_test::straight_step(0.15, dt);
  const sim::Pose here{0.0, 0.0, kPi / 2};
  EXPECT_TRUE(guard.check(map, here, fwd, dt, -1.0, &watch, 1.0).allowed);    // 0.9 m ahead: room still
  const GuardVerdict g = guard.check(map, here, fwd, dt, -1.0, &watch, 3.0);  // 0.3 m: not toward it
  EXPECT_FALSE(g.allowed);
  EXPECT_TRUE(g.mover);
  EXPECT_FALSE(g.unknown);
  EXPECT_TRUE(guard.check(map, here, fwd, dt).allowed);  // the map alone shows nothing there
  const StepCommand back = nav_test::straight_step(-0.15, dt);
  EXPECT_TRUE(guard.check(map, here, back, dt, -1.0, &watch, 3.0).allowed);  // away from it
}

TEST(MoverWatch, WhatMovedInIsFeetOnWellSeenFloorAwayFromTheObstaclesTheMapHeld) {
  MoverParams mp;
  cv::Mat L(40, 40, CV_32F, cv::Scalar(-1.2f));  // floor seen free three times
  L.at<float>(20, 20) = 2.0f;                    // an obstacle at (1.025, 1.025)
  L.at<float>(5, 30) = -0.4f;                    // floor seen free once
  L.at<float>(30, 5) = 0.0f;                     // never seen
  const Eigen::Vector2d origin(0.0, 0.0);
  const std::vector<Eigen::Vector2d> feet{{1.025, 1.075},   // next to the obstacle: the obstacle seen again
                                          {1.025, 1.225},   // 0.2 m from it, on well-seen floor: moved in
                                          {1.525, 0.275},   // on floor seen once
                                          {0.275, 1.525},   // on floor never seen
                                          {-0.5, 0.5},      // off the map
                                          {0.525, 0.525}};  // well-seen floor
  const auto moved = moved_in(feet, L, origin, 0.05, mp);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0], feet[1]);
  EXPECT_EQ(moved[1], feet[5]);
  mp.free_evidence = 0.3;  // once is enough
  EXPECT_EQ(moved_in(feet, L, origin, 0.05, mp).size(), 3u);
  EXPECT_TRUE(moved_in(feet, cv::Mat(), origin, 0.05, mp).empty());
}

namespace {
//! A box wall from (x0, y0) to (x1, y1), 0.1 m thick.
Obstacle wall(double x0, double y0, double x1, double y1) {
  Obstacle o;
  o.shape = Shape::box;
  o.position = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  o.size = {std::hypot(x1 - x0, y1 - y0) + 0.1, 0.1};
  o.yaw = std::atan2(y1 - y0, x1 - x0);
  o.colour = {150, 150, 140};
  o.stripes = 0.0;
  return o;
}

//! A cylinder going back and forth between `from` and `to`.
Obstacle pacing(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius, double speed) {
  Obstacle m;
  m.position = from;
  m.radius = radius;
  m.motion.kind = MotionKind::line;
  m.motion.to = to;
  m.motion.speed = speed;
  return m;
}
}  // namespace

TEST(SimulatedPlatform, AMoverThatRunsIntoTheRobotStandingStillIsACollision) {
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  // from the robot's left at 0.5 m/s: touches the 0.215 m footprint at t = (2 - 0.315) / 0.5
  w.obstacles.push_back(pacing({-2.0, 0.0}, {2.0, 0.0}, 0.1, 0.5));
  NavConfig cfg = default_config(0.43);
  SimulatedPlatform sim(w, default_camera(), cfg);
  cv::Mat frame;
  std::string error;
  Outcome outcome = Outcome::error;
  sim.wait(2.0);  // still 0.69 m apart
  EXPECT_TRUE(sim.capture(frame, error, outcome));
  EXPECT_LT(sim.collided_with(), 0);
  sim.wait(3.0);
  EXPECT_EQ(sim.collided_with(), 0);
  EXPECT_NEAR(sim.time(), (2.0 - 0.315) / 0.5, 0.011);  // the wait ends where it was hit
  EXPECT_FALSE(sim.capture(frame, error, outcome));
  EXPECT_EQ(outcome, Outcome::collision);
  EXPECT_NE(error.find("standing still"), std::string::npos) << error;
  StepRecord rec;
  const DriveResult d = sim.drive({0.1, 0.1, robot::WheelAction::straight}, 0.1, rec);
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(d.outcome, Outcome::collision);
  NavResult res;
  res.outcome = Outcome::timeout;  // the loop ended otherwise before it drove or looked again
  sim.annotate(res);
  EXPECT_EQ(res.outcome, Outcome::collision);
  EXPECT_TRUE(res.collision_moving);
  EXPECT_NEAR(res.collision_robot_speed, 0.0, 1e-12);
  EXPECT_LT(res.min_clearance, 0.0);
}

// The simulator's clearance comes from a list of the standing obstacles that can be nearest near
// where it was made (SimulatedPlatform::world_clearance): at every step of a long wander among
// many boxes and cylinders, some moving, it is the world's clearance to the last bit.
TEST(SimulatedPlatform, TheClearanceIsTheWorldsExactlyAtEveryStep) {
  World w;
  w.start = {0.0, 0.0, 0.3};
  w.goal = {0.0, 9.0};
  Rng rng(4711);
  for (int k = 0; k < 120; ++k) {
    Obstacle o;
    o.shape = k % 3 == 0 ? Shape::box : Shape::cylinder;
    do {  // outside the circle the robot drives (within 1.2 m of the start) with room to spare
      o.position = {rng.uniform(-6.0, 6.0), rng.uniform(-6.0, 6.0)};
    } while (o.position.norm() < 2.5);
    o.radius = rng.uniform(0.05, 0.4);
    o.size = {rng.uniform(0.1, 1.5), rng.uniform(0.1, 0.8)};
    o.yaw = rng.uniform(-3.0, 3.0);
    if (k % 10 == 0) {
      o.motion.kind = MotionKind::line;
      o.motion.to = o.position * 1.3;  // out and back, away from the robot's circle
      o.motion.speed = 0.3;
    }
    w.obstacles.push_back(o);
  }
  NavConfig cfg = default_config(0.43);
  cfg.loop.substeps = 2;
  SimulatedPlatform sim(w, default_camera(), cfg);
  StepRecord rec;
  int steps = 0;
  // round a circle of 0.6 m radius, 0.15 m/s: 45 m in all, the list remade every 0.1 m
  const double turn = 0.15 / 0.6 * cfg.wheels.wheel_base / 2.0;
  for (int i = 0; i < 3000 && sim.collided_with() < 0; ++i, ++steps) {
    const DriveResult d = sim.drive({0.15 - turn, 0.15 + turn, robot::WheelAction::straight}, 0.1, rec);
    if (!d.ok) break;
    const double want = w.clearance({rec.pose.x, rec.pose.y}, sim.time()) - cfg.loop.robot_radius;
    ASSERT_EQ(rec.clearance, want) << "step " << i;
  }
  EXPECT_EQ(steps, 3000);
}

// What the camera had in view is worked out when there is a collision (from the last capture's
// pose and time), not at every capture: an obstacle straight ahead was in view, one behind was not.
TEST(SimulatedPlatform, ACollisionKnowsWhetherTheObstacleWasInViewAtTheLastCapture) {
  for (const bool ahead : {true, false}) {
    World w;
    w.start = {0.0, 0.0, ahead ? kPi / 2 : -kPi / 2};
    w.goal = {0.0, 4.0};
    Obstacle o;
    o.shape = Shape::cylinder;
    o.position = {0.0, 0.6};
    o.radius = 0.1;
    w.obstacles.push_back(o);
    NavConfig cfg = default_config(0.43);
    SimulatedPlatform sim(w, default_camera(), cfg);
    cv::Mat frame;
    std::string error;
    Outcome outcome = Outcome::error;
    ASSERT_TRUE(sim.capture(frame, error, outcome));
    StepRecord rec;
    const double v = ahead ? 0.15 : -0.15;  // toward it: forward, or backing up
    for (int i = 0; i < 100 && sim.collided_with() < 0; ++i) sim.drive({v, v, robot::WheelAction::straight}, 0.1, rec);
    ASSERT_EQ(sim.collided_with(), 0);
    NavResult res;
    sim.annotate(res);
    EXPECT_EQ(res.collision_in_view, ahead);
  }
}

TEST(MoverWatch, AMoverPacingInTheOnlyWayIsGivenWayToForABoundedTimeThenASafeStop) {
  // A corridor 1.1 m wide with a mover pacing across it 1.4 m ahead: no way past it, ever.
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  w.obstacles = {wall(-0.55, -0.6, -0.55, 4.6), wall(0.55, -0.6, 0.55, 4.6), wall(-0.55, -0.6, 0.55, -0.6),
                 wall(-0.55, 4.6, 0.55, 4.6)};
  w.obstacles.push_back(pacing({-0.3, 1.4}, {0.3, 1.4}, 0.15, 0.2));
  NavConfig cfg = default_config(0.43);
  ASSERT_TRUE(cfg.movers.enabled);  // on by default
  const NavResult r = Navigator(w, default_controller_pair(), default_camera(), cfg).run();
  EXPECT_NE(r.outcome, Outcome::collision) << r.message;
  EXPECT_NE(r.outcome, Outcome::timeout) << r.message;
  EXPECT_LT(r.time, 120.0) << r.message;
  EXPECT_GT(r.give_way_time, 0.0) << r.message;
}

TEST(MoverWatch, AFittedPathFollowsTheCircleTheSightingsLieOnLongAfterTheLastOne) {
  MoverParams p = on();
  p.paths = true;
  MoverWatch watch(p);
  const Eigen::Vector2d eye(0.0, 0.0), centre(0.0, 2.5);
  const double R = 0.8, w = 0.3 / 0.8;  // 0.3 m/s on a circle of 0.8 m, counter-clockwise
  auto place = [&](double t) -> Eigen::Vector2d {
    return centre + R * Eigen::Vector2d(std::cos(w * t), std::sin(w * t));
  };
  for (int k = 0; k < 8; ++k) {
    const double t = 0.5 * k;
    const auto feet = near_side(place(t), 0.15, eye);
    watch.update(t, feet, feet, kNothingInView);
  }
  ASSERT_EQ(watch.tracks().size(), 1u);
  const MoverTrack& tr = watch.tracks()[0];
  ASSERT_TRUE(tr.on_circle);
  EXPECT_NEAR(tr.angular_speed, w, 0.05);
  // the feet's centre lies a little toward the camera from the disc's: the circle a little off
  EXPECT_LT((tr.around - centre).norm(), 0.15);
  EXPECT_NEAR(tr.circle_radius, R, 0.15);
  // 10 s after the last sighting (3.75 rad further round) its place is still known: on the far
  // side of the circle, not where a straight line from its last velocity would put it.
  const double later = 3.5 + 10.0;
  watch.update(later, {}, {}, kNothingInView);
  ASSERT_EQ(watch.tracks().size(), 1u);  // kept: fitted_forget, not forget
  EXPECT_LT((watch.tracks()[0].predict(later) - place(later)).norm(), 0.3);
  // The same sightings without fitted paths: dropped after `forget`.
  MoverWatch plain(on());
  for (int k = 0; k < 8; ++k) {
    const auto feet = near_side(place(0.5 * k), 0.15, eye);
    plain.update(0.5 * k, feet, feet, kNothingInView);
  }
  plain.update(later, {}, {}, kNothingInView);
  EXPECT_TRUE(plain.tracks().empty());
}

TEST(MoverWatch, AFittedCourseTurnsBackAtAWallNotAtItsOwnTrail) {
  MoverParams p = on();
  p.paths = true;
  MoverWatch watch(p);
  const Eigen::Vector2d eye(0.0, -2.0);
  const double speed = 0.25, wall = 1.5;  // a disc of 0.15 m crossing toward a wall at x = 1.5
  auto place = [&](double t) -> Eigen::Vector2d { return Eigen::Vector2d(-1.0 + speed * t, 0.0); };
  // the map's still obstacles: the wall, and every place the mover's feet were seen (its trail)
  std::vector<Eigen::Vector2d> seen_feet;
  auto still_near = [&](const Eigen::Vector2d& q, double r) {
    if (q.x() + r >= wall) return true;
    for (const auto& f : seen_feet)
      if ((f - q).norm() <= r && !watch.on_trail(f)) return true;
    return false;
  };
  for (int k = 0; k < 6; ++k) {
    const double t = 0.5 * k;
    const auto feet = near_side(place(t), 0.15, eye);
    seen_feet.insert(seen_feet.end(), feet.begin(), feet.end());
    watch.update(t, feet, feet, kNothingInView, still_near);
  }
  ASSERT_EQ(watch.tracks().size(), 1u);
  const MoverTrack& tr = watch.tracks()[0];
  EXPECT_FALSE(tr.on_circle);
  ASSERT_FALSE(tr.course.empty());
  EXPECT_NEAR(tr.velocity.x(), speed, 0.03);
  EXPECT_TRUE(watch.on_trail(tr.centre));
  EXPECT_FALSE(watch.on_trail({wall, 0.0}));
  // Last seen at x = 0.25 at t = 2.5; on straight on, it would be in the wall by t = 7.5. It turns
  // back before the wall and is on its way back at t = 12.
  double furthest = -1e9;
  for (double t = 2.5; t <= 12.0; t += 0.1) furthest = std::max(furthest, tr.predict(t).x());
  EXPECT_LT(furthest, wall - 0.15);
  EXPECT_GT(furthest, wall - 0.6);
  EXPECT_LT(tr.predict(12.0).x(), tr.predict(11.0).x());
}
