// harmonav::nav: the plan stage of the navigation loop (sect. 4.2): from what
// the robot has seen to a path on the floor, or a turn to look first, or no path.
//
// The planner kind is chosen once, when the loop starts (make_path_planner):
// the paper's image-plane planner (plan in the current image) or the planner on
// the floor map of past frames. Both answer the same request with a Plan.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/nav/floor_map.hpp"
#include "harmonav/sim/unicycle.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/planner.hpp"

namespace harmonav::nav {

enum class PlannerKind {
  image,      //!< the paper's: plan in the current image, project onto the floor
  floor_map,  //!< plan on the floor map accumulated from past frames (camera only)
};
std::string to_string(PlannerKind k);
PlannerKind planner_kind_from_string(const std::string& name);  //!< throws ConfigError

//! A* on the floor map: costs of a path.
struct GridPlannerParams {
  double unknown_cost{0.5};  //!< extra cost per metre through cells never seen
  //! Extra cost per metre through unseen cells within unknown_near of a seen obstacle: a wall seen
  //! up to the edge of the view probably goes on there.
  double unknown_near_cost{2.0};
  double unknown_near{0.4};    //!< [m]
  double clearance_cost{2.0};  //!< extra cost per metre at the inflation radius, falling to 0 at preferred_clearance
  double preferred_clearance{0.5};  //!< [m] beyond this no extra cost
  //! Extra cost per metre through a passage narrower than the inflation, at the least inflation: a
  //! narrow way is taken only where there is no wider one.
  double narrow_cost{6.0};
  double partial_progress{0.3};  //!< a path toward an unreachable goal must gain this much [m]
  void validate() const;         //!< throws ConfigError
};

//! A path on the floor map.
struct GridPath {
  std::vector<Eigen::Vector2d> points;  //!< world frame [m], from the start; empty: no path
  std::vector<double> clearance;        //!< at each point, to the nearest mapped obstacle foot [m]
  bool reached_goal{false};             //!< false: it goes only as near to the goal as the map allows
  std::string why;                      //!< without a path: what is in the way
  double cost{0.0};                     //!< the search's cost of the cells' path (before string pulling)
  long expanded{0};                     //!< cells the search expanded
};

struct PlanParams {
  PlannerKind kind{PlannerKind::floor_map};
  double horizon{2.5};            //!< floor_map: path length the track fraction applies to [m]
  double inflation_margin{0.08};  //!< floor_map: planning clearance beyond the robot radius [m]
  //! floor_map: the least clearance beyond the radius, in a passage narrower than the inflation;
  //! the planner keeps to the passage's middle there and the robot slows down (narrow_speed) [m]
  double min_margin{0.02};
  double narrow_speed{0.3};      //!< speed factor at the least margin, rising to 1 at the inflation margin [-]
  double look_turn{0.6};         //!< turn in place first when the path leaves the view by more than this [rad]
  double scan_turn{0.7};         //!< turn in place to look elsewhere when no path is found [rad]
  double no_path_timeout{20.0};  //!< consecutive time without a path before a safe stop [s]
  bool look_around{true};        //!< at the start, turn once around on the spot, looking, before planning
  GridPlannerParams grid;        //!< floor_map: the A* costs
  vision::PlannerParams image;   //!< image: the image-plane planner (half_width is the robot radius)
  void validate() const;         //!< throws ConfigError
};

//! A*'s estimate of the cost still to go (both never more than it, and consistent, so the path's
//! cost is the least either way; only the ties between equal paths and the work differ).
enum class GridHeuristic {
  euclidean,  //!< the straight distance to the goal, at the least cost per metre (1)
  //! The straight distance, plus unknown_cost per metre over the part of the way that must run
  //! through never-seen cells: at least the distance from the goal to the nearest cell seen or stood
  //! on. Within what is seen it is the euclidean one raised by the same amount (the same order of
  //! the cells there); the default.
  euclidean_unseen,
  //! The same with the octile distance (the shortest 8-connected way on a grid of unit cost) for
  //! both distances: the fewest cells expanded, other ways between paths of equal cost.
  octile_unseen,
};

//! A* on a floor map (8-connected). The open set is an indexed binary heap ordered by (f, cell
//! index), one entry per cell (its key lowered in place); the heuristic and the step cost of a cell
//! are computed once per plan, when the search first reaches it; the buffers are kept from one plan
//! to the next (only the cells a plan reached are reset for the next).
class GridPlanner {
 public:
  explicit GridPlanner(GridPlannerParams params = {});
  const GridPlannerParams& params() const noexcept { return params_; }
  //! The heuristic of the next plans (default euclidean_unseen; the others for tests and benchmarks).
  void use_heuristic(GridHeuristic h) noexcept { heuristic_ = h; }
  //! Plans from `start` to `goal` [m], keeping `inflation` [m] from mapped obstacles where it can and
  //! at least `min_inflation` [m] in passages that need it (there the path keeps to the middle);
  //! the goal counts as reached within `goal_tolerance` [m] when the goal itself cannot be stood on.
  //! When the goal cannot be reached on the map, the path goes to the reachable point nearest to the
  //! goal if that is at least partial_progress nearer than the start (reached_goal false); without
  //! a path, `why` says what is in the way. Never throws.
  GridPath plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double inflation,
                double min_inflation, double goal_tolerance = 0.0) noexcept;
  //! The same with one inflation; the path's points only.
  std::vector<Eigen::Vector2d> plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    double inflation, bool* reached_goal = nullptr) noexcept;

 private:
  //! What a step into a cell reads: its cost from the start [m] (infinity: not reached) and the cost
  //! factor of entering it (< 0: not computed in this plan).
  struct Cell {
    double g;
    double step;
  };
  struct OpenEntry {
    double f;
    int k;
  };
  GridPlannerParams params_;
  GridHeuristic heuristic_{GridHeuristic::euclidean_unseen};
  std::vector<Cell> cells_;
  // Per cell, set when a plan first reaches it (its step computed):
  std::vector<double> h_;     //!< the heuristic [m]
  std::vector<int> parent_;   //!< the cell it is reached from (-1: none)
  std::vector<int> open_;     //!< its place in the open heap (-1: not in it)
  std::vector<int> touched_;  //!< the cells the last plan reached: reset before the next
  std::vector<OpenEntry> heap_;
};

//! What the plan stage is asked.
struct PlanRequest {
  const cv::Mat* binary{nullptr};  //!< this look's binary image (free 255)
  sim::Pose estimate;              //!< where the robot believes it stands
  Eigen::Vector2d goal{0, 0};      //!< world frame [m]
  double goal_tolerance{0.3};      //!< [m]
  bool searching{false};           //!< no path was found at the last look (the robot scans)
};

//! What the plan stage answers.
struct Plan {
  vision::PlanStatus status{vision::PlanStatus::no_path};
  std::vector<Eigen::Vector2d> path;    //!< world frame [m]; at least 2 points when status is ok
  std::vector<Eigen::Vector2i> pixels;  //!< image planner: the path in the image
  std::vector<double> clearance;        //!< floor_map: per path point, to the nearest mapped obstacle [m]
  //! Per path point: the speed factor there (1: v_ref; lower in narrow passages); empty: 1 throughout.
  std::vector<double> speed;
  //! The least clearance beyond the robot radius the path asks for [m] (the guard keeps at most this).
  double needed_margin{1e6};
  std::string why;         //!< without a path: what the planner found in the way
  std::string message;     //!< why, when the planner failed (status failed, bad_image or bad_goal)
  bool turn_first{false};  //!< turn in place by `turn` to look before following a path
  double turn{0.0};        //!< [rad], counterclockwise
};

//! A planner of the loop (one kind, chosen once).
class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  //! Plans on this look's image and the floor map (integrated with this look). Never throws.
  virtual Plan plan(const PlanRequest& request, FloorMap& map) noexcept = 0;
  //! The robot follows the last plan (it did not turn to look instead).
  virtual void followed() noexcept {}
};

//! The planner of `params.kind` for a robot of this radius [m]. Throws ConfigError.
std::unique_ptr<PathPlanner> make_path_planner(const PlanParams& params,
                                               std::shared_ptr<const vision::CameraModel> camera, double robot_radius);

//! Half the horizontal field of view on the floor [rad], from rays across the image.
double half_view_angle(const vision::CameraModel& camera) noexcept;

//! Path helpers of the loop.
double polyline_length(const std::vector<Eigen::Vector2d>& path) noexcept;
double distance_to_polyline(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& point) noexcept;
//! The first `length` [m] of a path.
std::vector<Eigen::Vector2d> truncate(const std::vector<Eigen::Vector2d>& path, double length);

}  // namespace harmonav::nav
