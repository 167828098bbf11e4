// Tests of the guard stage's memory of obstacle feet: the floor map keeps one foot per cell, so a
// later look can replace a jamb's corner by a point of its face farther away; the guard measures
// to every foot the looks mapped in cells the map still holds occupied.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/guard.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "nav_support.hpp"

using namespace harmonav;
using namespace harmonav::nav;
using nav_test::binary_view;
using nav_test::straight_step;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 0.215;  // the 0.43 m footprint

//! A wall (a door's jamb) from x = -1.5 to 0.5 m, y = 0.95 to 1.05 m: its corner at (0.5, 0.95).
World jamb() {
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  Obstacle o;
  o.shape = Shape::box;
  o.position = {-0.5, 1.0};
  o.size = {2.0, 0.1};
  w.obstacles.push_back(o);
  return w;
}

double nearest_foot(const FloorMap& map, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const auto& f : map.obstacle_points()) best = std::min(best, (f - p).norm());
  return best;
}
}  // namespace

TEST(GuardFeet, ACornerTheMapLostToALaterLookStillStopsTheStepIntoIt) {
  auto cam = default_camera();
  const World w = jamb();
  const Eigen::Vector2d corner(0.5, 0.95);
  FloorMap map({-3, -1, 3, 4}, cam);
  Guard guard(GuardParams{}, kRadius), forgetful(GuardParams{}, kRadius);
  // From below, the corner's cell gets the corner's foot; from near and at an angle, a later look
  // replaces it by a point of the wall's face 4 cm to the left.
  const sim::Pose first{0.75, 0.2, kPi / 2}, second{0.8, 0.72, 1.27};
  ASSERT_TRUE(map.integrate(binary_view(w, first, cam), first));
  guard.remember(map.view_feet());
  ASSERT_LT(nearest_foot(map, corner), 0.01);
  ASSERT_TRUE(map.integrate(binary_view(w, second, cam), second));
  guard.remember(map.view_feet());
  ASSERT_GT(nearest_foot(map, corner), 0.035);  // the map lost the corner
  // The robot 0.27 m from the corner, stepping 1 cm toward it: 0.26 m, within radius + margin
  // (0.265 m) of the corner, and farther than that from every foot the map holds.
  const Eigen::Vector2d toward = Eigen::Vector2d(-1.0, 1.0).normalized();
  const Eigen::Vector2d at = corner - 0.27 * toward;
  const sim::Pose pose{at.x(), at.y(), std::atan2(toward.y(), toward.x())};
  const double dt = 0.1;
  const StepCommand step = straight_step(0.1, dt);
  ASSERT_GT(map.clearance(at + 0.01 * toward), kRadius + GuardParams{}.margin + 0.01);
  EXPECT_TRUE(forgetful.check(map, pose, step, dt).allowed);  // the map's feet alone let it through
  EXPECT_NEAR(guard.clearance(map, at), 0.27, 0.01);
  const GuardVerdict v = guard.check(map, pose, step, dt);
  EXPECT_FALSE(v.allowed);
  EXPECT_FALSE(v.unknown);
  EXPECT_LT(v.clearance, kRadius + GuardParams{}.margin);
  // Stepping back from it is allowed.
  EXPECT_TRUE(guard.check(map, pose, straight_step(-0.1, dt), dt).allowed);
}

TEST(GuardFeet, AFootWhoseCellTheMapNoLongerHoldsOccupiedIsNotMeasuredTo) {
  auto cam = default_camera();
  World w;
  w.start = {0.0, 0.0, kPi / 2};
  w.goal = {0.0, 4.0};
  Obstacle o;
  o.position = {0.3, 1.0};
  o.radius = 0.1;
  w.obstacles.push_back(o);
  FloorMap map({-3, -1, 3, 4}, cam);
  Guard guard(GuardParams{}, kRadius);
  ASSERT_TRUE(map.integrate(binary_view(w, w.start, cam), w.start));
  guard.remember(map.view_feet());
  const Eigen::Vector2d at(0.0, 0.75);
  const double c = guard.clearance(map, at);  // every foot of the look: at most the map's
  EXPECT_LE(c, map.clearance(at));
  EXPECT_GT(c, map.clearance(at) - 0.02);
  ASSERT_LT(c, kRadius + GuardParams{}.margin + 0.05);
  // A foot remembered nearer, where the map now shows floor (a mover that has left): not counted.
  const Eigen::Vector2d gone(0.0, 0.98);
  ASSERT_TRUE(map.known(gone));
  ASSERT_FALSE(map.occupied(gone));
  ASSERT_LT((gone - at).norm(), c - 0.02);
  guard.remember({gone});
  EXPECT_DOUBLE_EQ(guard.clearance(map, at), c);
}

TEST(GuardUnseen, StepsShorterThanACellDoNotCreepOntoFloorNeverSeen) {
  auto cam = default_camera();
  FloorMap map({-3, -1, 3, 4}, cam);
  Guard guard(GuardParams{}, kRadius);
  // Only the floor the robot stood on is known: nothing was ever seen.
  const sim::Pose stood{0.0, 0.0, kPi / 2};
  map.mark_footprint(stood, kRadius);
  const double dt = 0.1;
  const StepCommand step = straight_step(0.15, dt);  // 1.5 cm, a tenth of a second at walking pace
  // From where it stood, its footprint's front 1.5 cm further lies on floor never seen.
  GuardVerdict v = guard.check(map, stood, step, dt);
  EXPECT_FALSE(v.allowed);
  EXPECT_TRUE(v.unknown);
  // Nor after it crept 4 cm by earlier steps (each within a cell of where it stood).
  v = guard.check(map, {0.0, 0.04, kPi / 2}, step, dt);
  EXPECT_FALSE(v.allowed);
  EXPECT_TRUE(v.unknown);
  EXPECT_GT((v.where - Eigen::Vector2d(0.0, 0.04)).norm(), kRadius);  // beyond where it stands
  // Turning on the spot covers no new floor.
  StepCommand spin;
  spin.wheels = {-0.1, 0.1, robot::WheelAction::spin_left};
  spin.body = {0.0, 0.2 / 0.34};
  spin.turn_time = dt;
  EXPECT_TRUE(guard.check(map, stood, spin, dt).allowed);
  // Once the looks around the start have seen the floor around (and the floor nearer than the
  // camera sees is marked, as at the start of a run), the same steps go.
  World empty;
  empty.start = stood;
  empty.goal = {0.0, 4.0};
  for (int k = 0; k < 8; ++k) {
    const sim::Pose turned{0.0, 0.0, kPi / 2 + k * kPi / 4};
    ASSERT_TRUE(map.integrate(binary_view(empty, turned, cam), turned));
  }
  map.mark_footprint(stood, std::max(kRadius, map.blind_radius()));
  EXPECT_TRUE(guard.check(map, stood, step, dt).allowed);
  EXPECT_TRUE(guard.check(map, {0.0, 0.04, kPi / 2}, step, dt).allowed);
}
