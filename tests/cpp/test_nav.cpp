// Tests of harmonav::nav: worlds, the simulated camera, the floor map and the navigation loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <string>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/simulated_platform.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "nav_support.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
constexpr double kPi = 3.14159265358979323846;

World open_world() {
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  Obstacle o;
  o.position = {0.15, 2.0};
  o.radius = 0.2;
  w.obstacles.push_back(o);
  return w;
}
}  // namespace

TEST(World, ReadsBarnAndOwnFormatAndNamesBadFields) {
  const World barn = world_from_json(
      R"({"name": "b", "start": [-2, 3, 1.57], "goal": [-2, 13], "obstacles": [[-1, 5, 0.075]],
          "reference_path_length": 10.5, "source": "x"})");
  ASSERT_EQ(barn.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(barn.obstacles[0].radius, 0.075);
  EXPECT_DOUBLE_EQ(barn.reference_path_length, 10.5);
  const World back = world_from_json(world_to_json(open_world()));
  EXPECT_EQ(world_to_json(back), world_to_json(open_world()));
  auto field_of = [](const std::string& text) {
    try {
      world_from_json(text, "w.json");
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.source(), "w.json");
      return e.field();
    }
    return std::string("no error");
  };
  const std::string h = R"("format": "harmonav.world", "version": 1, )";
  EXPECT_EQ(
      field_of("{" + h + R"("start": [0, 0], "goal": [1, 1], "obstacles": [{"position": [1, 2], "radius": -1}]})"),
      "obstacles[0].radius");
  EXPECT_EQ(field_of(R"({"start": [0, 0], "goal": [1]})"), "goal");
  EXPECT_EQ(field_of("{" + h + R"("start": [0, 0], "goal": [1, 1], "walls": [[0, 0, 0, 0]]})"), "walls[0]");
  EXPECT_EQ(field_of("{" + h + R"("start": [0, 0], "goal": [1, 1], "colour": 3})"), "colour");
  EXPECT_EQ(field_of(R"({"goal": [1, 1]})"), "start");
  EXPECT_EQ(field_of("{oops"), "(file)");
  // a file without the header is a BARN scene: its obstacles are [x, y, radius]
  EXPECT_EQ(field_of(R"({"start": [0, 0], "goal": [1, 1], "obstacles": [{"position": [1, 2], "radius": 1}]})"),
            "obstacles[0]");
}

TEST(World, MovingObstaclesAndDistances) {
  Obstacle o;
  o.position = {0.0, 0.0};
  o.motion.kind = MotionKind::line;
  o.motion.to = {2.0, 0.0};
  o.motion.speed = 1.0;
  EXPECT_NEAR(o.position_at(1.5).x(), 1.5, 1e-12);
  EXPECT_NEAR(o.position_at(3.0).x(), 1.0, 1e-12);  // on its way back
  Obstacle c = o;
  c.motion.kind = MotionKind::circle;
  c.motion.centre = {0.0, 1.0};
  EXPECT_NEAR((c.position_at(kPi / 2) - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, 1e-12);
  Obstacle box;
  box.shape = Shape::box;
  box.size = {2.0, 1.0};
  EXPECT_NEAR(box.distance({3.0, 0.0}, 0.0), 2.0, 1e-12);
  EXPECT_NEAR(box.distance({0.0, 0.0}, 0.0), -0.5, 1e-12);
}

TEST(Renderer, AFloorPointRenderedAndConvertedBackLandsWhereItWas) {
  auto cam = default_camera();
  World w;
  w.floor.noise = 0.0;
  w.floor.tile = 0.25;
  Renderer r(cam);
  cv::Mat frame;
  const sim::Pose pose{1.0, -2.0, 0.3};
  ASSERT_TRUE(r.render(w, pose, 0.0, frame));
  int checked = 0;
  for (int v = 100; v < cam->height(); v += 13)
    for (int u = 5; u < cam->width(); u += 17) {
      Eigen::Vector2d f;
      ASSERT_TRUE(cam->image_to_floor({double(u), double(v)}, f));
      const double c = std::cos(pose.phi), s = std::sin(pose.phi);
      const Eigen::Vector2d wpt(pose.x + f.x() * s + f.y() * c, pose.y - f.x() * c + f.y() * s);
      const Colour expect = Renderer::floor_colour(w.floor, wpt.x(), wpt.y());
      const auto got = frame.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], expect[k]);
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

TEST(Renderer, ObstaclesOccludeAndBadPosesAreRefused) {
  auto cam = default_camera();
  World w = open_world();
  w.obstacles[0].position = {0.0, 1.5};
  w.obstacles[0].colour = {0, 0, 200};
  w.obstacles[0].stripes = 0.0;
  Obstacle far = w.obstacles[0];
  far.position = {0.0, 3.0};
  far.radius = 0.6;
  far.colour = {200, 0, 0};
  w.obstacles.push_back(far);
  Renderer r(cam);
  cv::Mat frame;
  ASSERT_TRUE(r.render(w, w.start, 0.0, frame));
  Eigen::Vector3d px;
  ASSERT_TRUE(cam->project({0.0, 1.3, 0.3}, px));  // the near cylinder's front, in front of the far one
  const auto c = frame.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
  EXPECT_GT(c[2], 50);
  EXPECT_EQ(c[0], 0);
  EXPECT_FALSE(r.render(w, {std::nan(""), 0.0, 0.0}, 0.0, frame));
}

TEST(FloorMap, MarksTheObstacleEdgeAndPlansAroundIt) {
  auto cam = default_camera();
  World w = open_world();
  Renderer r(cam);
  vision::Pipeline p;
  cv::Mat frame, binary;
  ASSERT_TRUE(r.render(w, w.start, 0.0, frame));
  ASSERT_EQ(p.run(frame, binary), vision::PipelineStatus::ok);
  FloorMap map({-3, -1, 3, 6}, cam);
  ASSERT_TRUE(map.integrate(binary, w.start));
  double nearest = 1e9;  // the cylinder's near side was seen
  for (const auto& f : map.obstacle_points()) nearest = std::min(nearest, (f - Eigen::Vector2d(0.15, 1.8)).norm());
  EXPECT_LT(nearest, 0.03);
  EXPECT_FALSE(map.occupied({0.0, 1.0}));
  GridPlanner planner;
  const auto path = planner.plan(map, {0.0, 0.0}, w.goal, 0.25);
  ASSERT_GE(path.size(), 2u);
  for (std::size_t i = 1; i < path.size(); ++i)
    for (double a = 0; a <= 1.0; a += 0.05) {
      const Eigen::Vector2d q = path[i - 1] + a * (path[i] - path[i - 1]);
      EXPECT_GT(w.clearance(q, 0.0), 0.15);
    }
}

// One look of the open world from its start (the default camera) into `map`, and a cell blocked
// at (-0.6, 2.5): the planners' tests' map.
void look_once_and_block(FloorMap& map) {
  const World w = open_world();
  Renderer r(default_camera());
  vision::Pipeline p;
  cv::Mat frame, binary;
  ASSERT_TRUE(r.render(w, w.start, 0.0, frame));
  ASSERT_EQ(p.run(frame, binary), vision::PipelineStatus::ok);
  ASSERT_TRUE(map.integrate(binary, w.start));
  map.block({-0.6, 2.5});
}

TEST(FloorMap, UnblockUndoesBlock) {
  // A blocked cell is an obstacle to the distances; unblocked, every distance is again that of
  // the same map never blocked (to float rounding: the update after unblock() works out the cells'
  // centres from another corner).
  FloorMap blocked({-3, -1, 3, 6}, default_camera()), plain({-3, -1, 3, 6}, default_camera());
  ASSERT_NO_FATAL_FAILURE(look_once_and_block(blocked));
  ASSERT_NO_FATAL_FAILURE(look_once_and_block(plain));
  plain.unblock({-0.6, 2.5});
  const Eigen::Vector2d near(-0.5, 2.5);
  EXPECT_LT(blocked.clearance(near), 0.11);
  EXPECT_GT(plain.clearance(near), 0.3);
  blocked.unblock({-0.6, 2.5});
  blocked.unblock({5.0, 50.0});  // off the map: nothing
  const cv::Mat& a = blocked.distance();
  const cv::Mat& b = plain.distance();
  ASSERT_EQ(a.size(), b.size());
  double most = 0.0;
  cv::minMaxLoc(cv::abs(a - b), nullptr, &most);
  EXPECT_LT(most, 1e-5);
}

TEST(GridPlanner, AReusedPlannerAnswersAsAFreshOne) {
  // The planner keeps its buffers from one plan to the next and resets only the cells a plan
  // reached: each answer must be the one a new planner gives on the same map, whatever came before
  // (other starts and goals, a goal it cannot reach, a map grown in between).
  FloorMap map({-3, -1, 3, 6}, default_camera());
  ASSERT_NO_FATAL_FAILURE(look_once_and_block(map));
  GridPlanner reused;
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> requests = {
      {{0.0, 0.0}, {0.0, 4.0}},  {{0.3, 0.5}, {-1.5, 3.0}}, {{0.0, 0.0}, {0.15, 2.0}}, {{0.0, 0.0}, {0.0, 4.0}},
      {{-1.0, 1.0}, {1.0, 1.2}}, {{0.0, 0.0}, {0.0, 9.0}},  {{0.0, 0.2}, {0.0, 4.0}}};
  int reached = 0;
  for (const auto& [start, goal] : requests) {
    GridPlanner fresh;
    const GridPath a = fresh.plan(map, start, goal, 0.3, 0.24, 0.3);
    const GridPath b = reused.plan(map, start, goal, 0.3, 0.24, 0.3);
    reached += a.reached_goal ? 1 : 0;
    EXPECT_EQ(a.reached_goal, b.reached_goal);
    EXPECT_EQ(a.why, b.why);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << i;
    EXPECT_EQ(a.clearance, b.clearance);
  }
  EXPECT_GE(reached, 4);
  EXPECT_GT(map.rows() * map.resolution(), 9.0);  // the far goal grew the map
}

TEST(GridPlanner, TheUnseenBoundHeuristicsFindTheLeastCostWithFewerExpansions) {
  // Every heuristic is admissible and consistent: every plan's least cost is the same (the paths may
  // differ between equal ways); counting the stretch that must run through unseen cells expands far
  // fewer cells toward a goal beyond what is seen.
  FloorMap map({-3, -1, 3, 6}, default_camera());
  ASSERT_NO_FATAL_FAILURE(look_once_and_block(map));
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> requests = {
      {{0.0, 0.0}, {0.0, 4.0}}, {{0.3, 0.5}, {-1.5, 3.0}}, {{0.0, 0.0}, {0.15, 2.0}}, {{-1.0, 1.0}, {1.0, 1.2}},
      {{0.0, 0.0}, {0.0, 9.0}}, {{0.0, 0.2}, {3.0, 12.0}}, {{0.0, 0.0}, {-4.0, 15.0}}};
  for (GridHeuristic kind : {GridHeuristic::euclidean_unseen, GridHeuristic::octile_unseen}) {
    GridPlanner tight, euclidean;
    tight.use_heuristic(kind);
    euclidean.use_heuristic(GridHeuristic::euclidean);
    long far_tight = 0, far_euclidean = 0;
    for (const auto& [start, goal] : requests)
      for (double tolerance : {0.0, 0.3}) {
        const GridPath a = euclidean.plan(map, start, goal, 0.3, 0.24, tolerance);
        const GridPath b = tight.plan(map, start, goal, 0.3, 0.24, tolerance);
        ASSERT_EQ(a.reached_goal, b.reached_goal) << goal.transpose();
        ASSERT_TRUE(a.reached_goal) << goal.transpose();
        EXPECT_NEAR(a.cost, b.cost, 1e-9 * a.cost) << goal.transpose() << " tolerance " << tolerance;
        EXPECT_LE(b.expanded, a.expanded);
        if (goal.y() > 8.0) {
          far_tight += b.expanded;
          far_euclidean += a.expanded;
        }
      }
    EXPECT_LT(far_tight * 3, far_euclidean) << static_cast<int>(kind);
  }
  // The default is the euclidean one raised by the unseen stretch.
  GridPlanner fresh, chosen;
  chosen.use_heuristic(GridHeuristic::euclidean_unseen);
  const GridPath a = fresh.plan(map, {0.0, 0.0}, {-4.0, 15.0}, 0.3, 0.24, 0.3);
  const GridPath b = chosen.plan(map, {0.0, 0.0}, {-4.0, 15.0}, 0.3, 0.24, 0.3);
  EXPECT_EQ(a.expanded, b.expanded);
  EXPECT_EQ(a.points, b.points);
}

TEST(Navigator, ReachesTheGoalInASimpleWorldWithBothPlanners) {
  for (PlannerKind kind : {PlannerKind::floor_map, PlannerKind::image}) {
    NavConfig cfg = default_config(0.4);
    cfg.plan.kind = kind;
    Navigator nav(open_world(), default_controller_pair(), default_camera(), cfg);
    const NavResult r = nav.run();
    EXPECT_EQ(r.outcome, Outcome::reached_goal) << to_string(kind) << ": " << r.message;
    EXPECT_GT(r.min_clearance, 0.0);
    EXPECT_GT(r.path_length, 3.0);
    EXPECT_GT(r.iae, 0.0);
    EXPECT_GT(r.looks, 2);
    EXPECT_GT(r.score, 0.0);
  }
}

TEST(Navigator, ABlockedWorldEndsInASafeStop) {
  World w = open_world();
  w.obstacles.clear();
  for (double a = 0; a < 2 * kPi; a += 0.1) {
    Obstacle o;
    o.position = {1.2 * std::cos(a), 1.2 * std::sin(a)};
    o.radius = 0.1;
    w.obstacles.push_back(o);
  }
  NavConfig cfg = default_config(0.4);
  cfg.plan.no_path_timeout = 8.0;
  const NavResult r = Navigator(w, default_controller_pair(), default_camera(), cfg).run();
  EXPECT_EQ(r.outcome, Outcome::no_path) << r.message;
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(Navigator, TheSamePlanOverAndOverFromOnePlaceEndsInTheLivelockStop) {
  // The wheels turn and the robot stays where it stands (stuck on the spot): every look sees the
  // same floor and plans the same way from the same place, the guard allowing each step.
  const World w = open_world();
  NavConfig cfg = default_config(0.4);
  cfg.loop.time_limit = 1000.0;  // no other limit ends the run first
  const Pilot pilot(default_controller_pair(), default_camera(), cfg);
  auto run = [&](const Pilot& p) {
    nav_test::StillPlatform stuck(w, default_camera(), w.start);
    return p.run(stuck, world_mission(w));
  };
  const NavResult r = run(pilot);
  EXPECT_EQ(to_string(r.outcome), "no_path") << r.message;
  EXPECT_EQ(r.livelocks, 3);
  EXPECT_GE(r.looks, 3 * cfg.loop.livelock_looks);
  // where the robot stood (its odometry: within a pulse of the start) and where it kept trying to go
  const std::regex said(
      R"(livelock: 12 looks in a row within 0\.15 m of \((\S+), (\S+)\) three times; the way is blocked near )"
      R"(\((\S+), (\S+)\)( \(.*\))?: safe stop)");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.message, m, said)) << r.message;
  const Eigen::Vector2d stood(std::stod(m[1]), std::stod(m[2])), blocked(std::stod(m[3]), std::stod(m[4]));
  EXPECT_LT(stood.norm(), 0.05) << r.message;
  EXPECT_GE((blocked - stood).norm(), cfg.loop.robot_radius + cfg.guard.margin) << r.message;
  // Without the livelock check the same run goes on until the time limit.
  NavConfig off = cfg;
  off.loop.livelock_looks = 0;
  off.loop.time_limit = r.time + 30.0;
  const NavResult endless = run(Pilot(default_controller_pair(), default_camera(), off));
  EXPECT_EQ(endless.livelocks, 0);
  EXPECT_EQ(to_string(endless.outcome), "timeout") << endless.message;
}

TEST(Navigator, RefusesAStartInsideAnObstacle) {
  World w = open_world();
  w.obstacles[0].position = {0.1, 0.1};
  try {
    Navigator(w, default_controller_pair(), default_camera(), default_config(0.4));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "start");
  }
  World nan_world = open_world();
  nan_world.start.x = std::nan("");
  EXPECT_THROW(Navigator(nan_world, default_controller_pair(), default_camera(), default_config(0.4)), ConfigError);
}

TEST(Navigator, TheStallLimitAndTheTurnModesAreValidatedAndNamed) {
  EXPECT_EQ(turn_mode_from_string("settle"), TurnMode::settle);
  EXPECT_EQ(to_string(turn_mode_from_string("held")), "held");
  try {
    turn_mode_from_string("spin");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "turns");
  }
  NavParams p;
  p.stall_time = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "stall_time");
  }
  p.stall_time = 10.0;
  p.stall_progress = 0.0;
  EXPECT_THROW(p.validate(), ConfigError);
}

TEST(Navigator, AtTheSlowSamplingOfThePaperSettledTurnsStillReachTheGoal) {
  NavConfig cfg = default_config(0.4);
  cfg.loop.dt = 0.5;
  cfg.loop.feedback = Feedback::true_pose;
  const NavResult r = Navigator(open_world(), default_controller_pair(), default_camera(), cfg).run();
  EXPECT_EQ(r.outcome, Outcome::reached_goal) << r.message;
}

TEST(Navigator, BarnScore) {
  EXPECT_DOUBLE_EQ(barn_score(true, 10.0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(barn_score(true, 40.0, 10.0), 0.25);
  EXPECT_DOUBLE_EQ(barn_score(true, 400.0, 10.0), 0.125);
  EXPECT_DOUBLE_EQ(barn_score(false, 20.0, 10.0), 0.0);
}

TEST(CheckPassage, TheClearanceGridHoldsWorldClearanceInEveryCell) {
  // Random cylinders and turned boxes, some overlapping, some far off; the grid's cells hold the
  // same float as World::clearance less the radius, although each 16 x 16 block measures to the
  // obstacles that can be nearest only.
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    World w;
    const int count = 1 + trial * 9;
    for (int i = 0; i < count; ++i) {
      Obstacle o;
      o.shape = u(rng) < 0.5 ? Shape::cylinder : Shape::box;
      o.position = {-2.0 + 7.0 * u(rng), -1.0 + 6.0 * u(rng)};
      o.radius = 0.05 + 0.4 * u(rng);
      o.size = {0.05 + 3.0 * u(rng), 0.05 + 0.6 * u(rng)};
      o.yaw = 6.3 * u(rng);
      w.obstacles.push_back(o);
    }
    const double x0 = -1.3, y0 = -0.7, res = 0.023, radius = 0.215;
    const int nx = 231, ny = 187;  // not a multiple of the block
    std::vector<float> grid;
    clearance_grid(w.obstacles, x0, y0, res, nx, ny, radius, grid);
    ASSERT_EQ(grid.size(), static_cast<std::size_t>(nx) * ny);
    int differ = 0;
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const float want = static_cast<float>(w.clearance({x0 + ix * res, y0 + iy * res}, 0.0) - radius);
        differ += grid[static_cast<std::size_t>(iy) * nx + ix] != want;
      }
    EXPECT_EQ(differ, 0) << count << " obstacles";
  }
}
