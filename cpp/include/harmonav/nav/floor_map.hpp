// harmonav::nav: the map-update stage of the navigation loop: a floor map
// accumulated from past camera frames. The sensing stays camera-only: each
// binary image is projected onto the floor through the camera model; per image
// column the floor up to the first obstacle pixel is free, the floor just behind
// it occupied, and what lies behind that is unknown (hidden). The planner on it
// is GridPlanner (plan.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "harmonav/sim/unicycle.hpp"
#include "harmonav/vision/camera.hpp"

namespace harmonav::nav {

struct FloorMapParams {
  double resolution{0.05};      //!< cell size [m]
  double margin{3.0};           //!< the map covers the start, the goal and this much around them [m]
  double max_range{3.5};        //!< floor seen farther away is not used [m]
  double obstacle_depth{0.15};  //!< floor behind an obstacle edge marked occupied [m]
  double hit{0.9};              //!< log-odds added per frame for an occupied cell
  double miss{0.4};             //!< log-odds removed per frame for a free cell
  double clamp{4.0};            //!< log-odds bound
  int column_step{2};           //!< image columns used [px]
  int row_step{2};              //!< image rows used for free space [px]
  void validate() const;
};

constexpr double kMaxMapCells = 2.5e7;  //!< cells of one floor map, at most

class FloorMap {
 public:
  //! A map covering the rectangle (min x, min y, max x, max y) [m].
  FloorMap(const Eigen::Vector4d& area, std::shared_ptr<const vision::CameraModel> camera, FloorMapParams params = {});
  //! Throws ConfigError naming the size and the limit unless a map of `area` fits (at most kMaxMapCells cells).
  static void check_area(const Eigen::Vector4d& area, const FloorMapParams& params);
  const FloorMapParams& params() const noexcept { return params_; }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  Eigen::Vector2d origin() const noexcept { return origin_; }        //!< world point of cell (0, 0)'s corner [m]
  double resolution() const noexcept { return params_.resolution; }  //!< cell size [m]

  //! Adds one binary image (free 255) seen from `pose`. Never throws.
  bool integrate(const cv::Mat& binary, const sim::Pose& pose) noexcept;
  //! Log-odds per cell (rows x cols, CV_32F; row 0 at min y).
  const cv::Mat& log_odds() const noexcept { return log_odds_; }
  //! 0 never seen, 1 seen.
  const cv::Mat& seen() const noexcept { return seen_; }
  bool occupied(const Eigen::Vector2d& p) const noexcept;
  //! Distance from a point to the nearest occupied cell centre [m] (large where none is near; 0 outside the map).
  double clearance(const Eigen::Vector2d& p) noexcept;
  //! Whether the straight segment is clear of cells within `inflation` of an occupied cell.
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) noexcept;
  //! Per cell, the distance from its centre to the nearest occupied cell centre [m] (rows x cols, CV_32F).
  const cv::Mat& distance() noexcept;
  //! The cell (row, column) holding a world point; false outside the map.
  bool cell_of(const Eigen::Vector2d& p, int& r, int& c) const noexcept;

 private:
  void update_distance() noexcept;
  std::shared_ptr<const vision::CameraModel> camera_;
  FloorMapParams params_;
  Eigen::Vector2d origin_;
  int rows_{0}, cols_{0};
  cv::Mat log_odds_, seen_, distance_;
  bool distance_dirty_{true};
  std::vector<Eigen::Vector2d> pixel_floor_;  // per used pixel, robot frame; NaN when not on the floor
  std::vector<int> stamp_;
  int frame_{0};
};

}  // namespace harmonav::nav
