// harmonav::nav: the simulated world: a textured floor, obstacles (cylinders and
// boxes, standing still or moving on lines or circles), walls, a start and a goal.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

//! 8-bit colour in OpenCV's channel order (blue, green, red).
using Colour = std::array<std::uint8_t, 3>;

enum class Shape { cylinder, box };
enum class MotionKind { none, line, circle };

//! The names of world files ("cylinder", "line", ...); the readers throw ConfigError naming the field.
std::string to_string(Shape s);
Shape shape_from_string(const std::string& name);
std::string to_string(MotionKind k);
MotionKind motion_kind_from_string(const std::string& name);

//! How an obstacle moves; its position at t = 0 is the obstacle's `position`.
struct Motion {
  MotionKind kind{MotionKind::none};
  Eigen::Vector2d to{0.0, 0.0};      //!< line: the far end; it goes back and forth [m]
  Eigen::Vector2d centre{0.0, 0.0};  //!< circle: the centre [m]
  double speed{0.0};                 //!< [m/s]
  bool clockwise{false};             //!< circle: the direction
};

struct Obstacle {
  Shape shape{Shape::cylinder};
  Eigen::Vector2d position{0.0, 0.0};  //!< centre at t = 0 [m]
  double radius{0.1};                  //!< cylinder [m]
  Eigen::Vector2d size{0.2, 0.2};      //!< box: full lengths along its own axes [m]
  double yaw{0.0};                     //!< box: rotation [rad]
  double height{0.8};                  //!< [m]
  Colour colour{40, 40, 160};
  double stripes{0.25};  //!< contrast of the vertical stripe texture, 0 (plain) to 1 [-]
  Motion motion;
  Eigen::Vector2d position_at(double t) const noexcept;
  //! Signed distance from a floor point to the obstacle's outline at time t [m] (< 0 inside).
  double distance(const Eigen::Vector2d& point, double t) const noexcept;
  //! Radius of the circle around the centre holding the footprint [m].
  double bounding_radius() const noexcept;
};

struct FloorStyle {
  Colour colour{172, 182, 190};   //!< first tile colour
  Colour colour2{160, 170, 178};  //!< second tile colour
  double tile{0.5};               //!< checkerboard tile size [m]
  double grain{0.02};             //!< size of the texture grain [m]
  double noise{6.0};              //!< amplitude of the grain [grey levels]
};

//! The world's lighting, on top of the simulated camera's own (RenderParams): a brightness factor,
//! a slow change of it over time, and sensor noise.
struct LightStyle {
  double gain{1.0};       //!< brightness factor [-]
  double variation{0.0};  //!< relative amplitude of a slow brightness change [-]
  double period{20.0};    //!< of that change [s]
  double noise{0.0};      //!< sensor noise [grey levels]
};

//! The most obstacles (walls included) a world may hold: every frame tests each of them.
constexpr std::size_t kMaxObstacles = 100000;

struct World {
  std::string name{"world"};
  sim::Pose start;
  Eigen::Vector2d goal{0.0, 5.0};
  double goal_tolerance{0.3};  //!< [m]
  std::vector<Obstacle> obstacles;
  FloorStyle floor;
  Colour sky{70, 60, 55};  //!< what is seen above the horizon
  LightStyle light;
  //! Length of a collision-free reference path from start to goal [m] (BARN), > 0, or NaN (unknown).
  double reference_path_length{std::numeric_limits<double>::quiet_NaN()};
  void validate() const;  //!< throws ConfigError naming the field
  //! Smallest signed distance from a point to any obstacle at time t [m] (infinity without obstacles).
  double clearance(const Eigen::Vector2d& point, double t) const noexcept;
  //! Index of the obstacle nearest to the point, -1 without obstacles.
  int nearest(const Eigen::Vector2d& point, double t) const noexcept;
  //! Bounding box (min x, min y, max x, max y) of the start, the goal and every obstacle over its motion [m].
  Eigen::Vector4d bounds() const;
  bool has_moving_obstacles() const noexcept;
};

//! Reads a world file: format "harmonav.world" version 1 (docs/navigation.md;
//! the header is required), or a BARN scene (no header; only the keys name,
//! source, start, goal, obstacles as [x, y, radius], reference_path_length).
//! Read by harmonav/json.hpp's rules (unknown keys refused, depth, duplicates);
//! throws ConfigError naming the source, the field and the value.
World world_from_json(const std::string& text, const std::string& source = {});

//! Whether the robot's footprint (a disc of `radius` [m]) gets from the start to within the goal
//! tolerance of the goal keeping `side_margin` [m] from every obstacle standing still (moving ones
//! are left out), by a grid search over the footprint's centre (cells of `resolution` [m]).
struct PassageCheck {
  bool passable{false};
  double length{0.0};     //!< of the shortest such way [m] (0 when not passable)
  double narrowest{0.0};  //!< least clearance beyond the radius along it [m]
};
PassageCheck check_passage(const World& world, double radius, double side_margin = 0.03, double resolution = 0.02);
//! check_passage's grid: per cell (ix, iy) at (x0 + ix res, y0 + iy res), row-major, the least of
//! Obstacle::distance at t = 0 over `obstacles` less `radius` (the same values as World::clearance,
//! from the obstacles that can be the nearest of each 16 x 16 block of cells).
void clearance_grid(const std::vector<Obstacle>& obstacles, double x0, double y0, double res, int nx, int ny,
                    double radius, std::vector<float>& out);
World load_world(const std::string& path);
std::string world_to_json(const World& world, int indent = 2);
void save_world(const World& world, const std::string& path);  //!< atomic

}  // namespace harmonav::nav
