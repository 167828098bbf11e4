// harmonav::vision: the image-plane path planner (sect. 4.2).
//
// From the binary image (free floor 255), a path from the robot, below the
// bottom of the image, through free floor toward the goal, with the robot's
// half-width (plus a margin) clear of obstacles on the floor, bounded heading
// changes, and an explicit "no path" answer. docs/navigation.md explains the
// design: dynamic programming over the image rows on a coarse cell grid, with
// the footprint measured on the floor through the camera model.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/call_lock.hpp"
#include "harmonav/vision/camera.hpp"

namespace harmonav::vision {

struct PlannerParams {
  double half_width{0.2};           //!< half the robot's width [m]
  double margin{0.05};              //!< clearance kept beyond the half-width [m]
  int grid_columns{80};             //!< cells across the image (cell size = width / grid_columns) [cells]
  double max_heading{1.0};          //!< largest angle between a path step and straight ahead, on the floor [rad]
  int max_lateral_cells{24};        //!< largest sideways step between two cell rows [cells]
  double preferred_clearance{0.4};  //!< lateral clearance beyond which no penalty applies [m]
  double clearance_weight{0.5};     //!< penalty per metre of path at zero clearance (relative to goal metres)
  double length_weight{0.25};       //!< cost per metre of path (relative to metres of remaining goal distance)
  double min_length{0.5};           //!< a best path shorter than this is "no path" [m]
  int smoothing{2};                 //!< half-window of the moving average over cell rows [cells]
  void validate() const;            //!< throws ConfigError
};

enum class PlanStatus {
  ok,
  no_path,    //!< the way ahead is blocked
  bad_image,  //!< empty, not 8-bit one-channel, or not the camera's size
  bad_goal,   //!< goal not finite
  failed,     //!< an internal error (ImagePath::message says which)
};
std::string to_string(PlanStatus s);

//! A planned path.
struct ImagePath {
  PlanStatus status{PlanStatus::no_path};
  std::vector<Eigen::Vector2d> waypoints;  //!< pixel (u, v) per cell row, from the bottom row to the end
  std::vector<Eigen::Vector2i> pixels;     //!< the waypoints joined into an 8-connected chain of pixels
  std::vector<Eigen::Vector2d> floor;      //!< robot frame (x right, y forward) [m]: the origin, then each waypoint
  double length{0.0};                      //!< along `floor` [m]
  double cost{0.0};                        //!< the objective of the chosen end
  std::string message;                     //!< what went wrong, for bad_image, bad_goal and failed
};

//! Keeps its cell grids between plans. Safe to share between threads: concurrent
//! plan() calls on one planner take turns (a lock); clear_cells() and free_cells()
//! show the last plan of any thread.
class ImagePlanner {
 public:
  ImagePlanner(std::shared_ptr<const CameraModel> camera, PlannerParams params = {});
  const PlannerParams& params() const noexcept { return params_; }
  const CameraModel& camera() const noexcept { return *camera_; }
  int cell_size() const noexcept { return cell_; }  //!< [px]
  int grid_rows() const noexcept { return rows_; }
  int grid_cols() const noexcept { return cols_; }
  int offset() const noexcept { return offset_; }  //!< first pixel column of the cell grid [px]

  //! Plans on a binary image of the camera's size toward `goal` (robot frame, x
  //! right, y forward [m]). Never throws; the status says what happened.
  PlanStatus plan(const cv::Mat& binary, const Eigen::Vector2d& goal, ImagePath& path) noexcept;
  //! After plan(): cells (grid_rows x grid_cols, 8-bit) where the footprint is clear (255).
  const cv::Mat& clear_cells() const noexcept { return clear_; }
  //! After plan(): cells whose pixels are all free (255).
  const cv::Mat& free_cells() const noexcept { return free_; }

 private:
  CallLock lock_;
  std::shared_ptr<const CameraModel> camera_;
  PlannerParams params_;
  int cell_{4}, rows_{0}, cols_{0}, offset_{0};
  std::vector<Eigen::Vector2d> floor_;  // floor point per cell centre (row-major)
  std::vector<char> valid_;             // cell centre sees the floor
  std::vector<int> half_cells_;         // lateral footprint half-width per row [cells]
  std::vector<int> row_lo_, row_hi_;    // rows within the footprint's depth, per row
  std::vector<int> lateral_limit_;      // largest lateral step into row i from row i + 1
  std::vector<double> lateral_step_;    // metres per cell across, per row
  // The steps from cell row i + 1 into row i, fixed by the camera: for the cell (i + 1, jb) and
  // the cells (i, j), |j - jb| <= lateral_limit_[i], the floor length of the step, or -1 where
  // the step turns by more than max_heading (or does not go forward); row i's block starts at
  // step_start_[i], jb's entries at jb * (2 lateral_limit_[i] + 1), j - jb + lateral_limit_[i] in it.
  std::vector<double> step_len_;
  std::vector<std::size_t> step_start_;
  cv::Mat free_, clear_, lateral_;
  std::vector<double> cost_, clearance_, step_weight_;
  std::vector<std::uint8_t> and_row_;  // the AND of a cell row's pixel rows
  std::vector<int> parent_, prefix_, colsum_;
  std::vector<int> run_lo_, run_hi_;  // the run of cells clear in two rows that holds a cell
};

}  // namespace harmonav::vision
