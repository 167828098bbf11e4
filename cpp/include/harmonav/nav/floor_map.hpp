// harmonav::nav: a floor map accumulated from past camera frames, and a path
// planner on it. The sensing stays camera-only: each binary image is projected
// onto the floor through the camera model; per image column the floor up to the
// first obstacle pixel is free, the floor just behind it occupied, and what lies
// behind that is unknown (hidden).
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
  double unknown_cost{0.5};     //!< extra cost per metre through cells never seen
  double clearance_cost{2.0};   //!< extra cost per metre at the inflation radius, falling to 0 at preferred_clearance
  double preferred_clearance{0.5};  //!< [m] beyond this no extra cost
  double partial_progress{0.3};     //!< a path toward an unreachable goal must gain this much [m]
  void validate() const;
};

class FloorMap {
 public:
  //! A map covering the rectangle (min x, min y, max x, max y) [m].
  FloorMap(const Eigen::Vector4d& area, std::shared_ptr<const vision::CameraModel> camera, FloorMapParams params = {});
  const FloorMapParams& params() const noexcept { return params_; }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  Eigen::Vector2d origin() const noexcept { return origin_; }  //!< world point of cell (0, 0)'s corner [m]

  //! Adds one binary image (free 255) seen from `pose`. Never throws.
  bool integrate(const cv::Mat& binary, const sim::Pose& pose) noexcept;
  //! Plans from `start` to `goal` [m] with `inflation` [m] clear of occupied cells;
  //! returns world points (empty: no path). When the goal cannot be reached on the
  //! map, the path goes to the reachable point nearest to the goal, if that is at
  //! least partial_progress nearer than the start (`reached_goal` says which). Never throws.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double inflation,
                                    bool* reached_goal = nullptr) noexcept;
  //! Log-odds per cell (rows x cols, CV_32F; row 0 at min y).
  const cv::Mat& log_odds() const noexcept { return log_odds_; }
  //! 0 never seen, 1 seen.
  const cv::Mat& seen() const noexcept { return seen_; }
  bool occupied(const Eigen::Vector2d& p) const noexcept;
  //! Distance from a point to the nearest occupied cell centre [m] (large where none is near; 0 outside the map).
  double clearance(const Eigen::Vector2d& p) noexcept;
  //! Whether the straight segment is clear of cells within `inflation` of an occupied cell.
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) noexcept;

 private:
  bool cell_of(const Eigen::Vector2d& p, int& r, int& c) const noexcept;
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
  std::vector<double> g_;
  std::vector<int> parent_;
};

}  // namespace harmonav::nav
