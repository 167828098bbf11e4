// harmonav::nav: the plan stage of the navigation loop (sect. 4.2): from what
// the robot has seen to a path on the floor, or a turn to look first, or no path.
//
// The planner kind is chosen once, when the loop starts (make_path_planner):
// the paper's image-plane planner (plan in the current image) or the planner on
// the floor map of past frames. Both answer the same request with a Plan.
#pragma once

#include <Eigen/Core>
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
  double unknown_cost{0.5};    //!< extra cost per metre through cells never seen
  double clearance_cost{2.0};  //!< extra cost per metre at the inflation radius, falling to 0 at preferred_clearance
  double preferred_clearance{0.5};  //!< [m] beyond this no extra cost
  double partial_progress{0.3};     //!< a path toward an unreachable goal must gain this much [m]
  void validate() const;            //!< throws ConfigError
};

struct PlanParams {
  PlannerKind kind{PlannerKind::floor_map};
  double horizon{2.5};            //!< floor_map: path length the track fraction applies to [m]
  double inflation_margin{0.08};  //!< floor_map: planning clearance beyond the robot radius [m]
  double look_turn{0.6};          //!< turn in place first when the path leaves the view by more than this [rad]
  double scan_turn{0.7};          //!< turn in place to look elsewhere when no path is found [rad]
  double no_path_timeout{20.0};   //!< consecutive time without a path before a safe stop [s]
  GridPlannerParams grid;         //!< floor_map: the A* costs
  vision::PlannerParams image;    //!< image: the image-plane planner (half_width is the robot radius)
  void validate() const;          //!< throws ConfigError
};

//! A* on a floor map (8-connected), cells within `inflation` of an occupied cell blocked.
class GridPlanner {
 public:
  explicit GridPlanner(GridPlannerParams params = {});
  const GridPlannerParams& params() const noexcept { return params_; }
  //! Plans from `start` to `goal` [m] with `inflation` [m] clear of occupied cells;
  //! returns world points (empty: no path). When the goal cannot be reached on the
  //! map, the path goes to the reachable point nearest to the goal, if that is at
  //! least partial_progress nearer than the start (`reached_goal` says which). Never throws.
  std::vector<Eigen::Vector2d> plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    double inflation, bool* reached_goal = nullptr) noexcept;

 private:
  GridPlannerParams params_;
  std::vector<double> g_;
  std::vector<int> parent_;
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
  bool turn_first{false};               //!< turn in place by `turn` to look before following a path
  double turn{0.0};                     //!< [rad], counterclockwise
  std::string message;                  //!< why, when the planner failed (status failed, bad_image or bad_goal)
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
