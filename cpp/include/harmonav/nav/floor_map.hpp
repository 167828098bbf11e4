// harmonav::nav: the map-update stage of the navigation loop: a floor map
// accumulated from past camera frames, camera only.
//
// Each binary image is read along ground rays: straight lines on the floor from
// the camera's foot point, fanned across the field of view (inverse perspective
// mapping of the binary image). Every ground sample is projected into the image
// through the camera model; along a ray the floor is free up to the first
// non-floor point, which is the foot of the nearest obstacle in that vertical
// plane (a tilted pinhole camera sees vertical edges converge on the nadir's
// image, and the image of a ground ray from the foot point is a line through that
// same point, so reading rays, not image columns, is what keeps obstacle tops off
// the floor). What lies beyond the foot is hidden; nothing above the ground
// becomes occupancy. Cells are unknown (never seen), free or occupied; occupied
// cells keep the foot point seen, so clearances are measured to the obstacles'
// feet, not to cell centres. The map grows with what is seen (no fixed extent).
// The planner on it is GridPlanner (plan.hpp).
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
  double resolution{0.05};       //!< cell size [m]
  double margin{3.0};            //!< the first extent: the start, the goal and this much around them [m]
  double grow_step{2.0};         //!< the map grows by at least this on a side that needs room [m]
  double max_range{3.5};         //!< floor seen farther away (from the camera's foot point) is not used [m]
  double occupied_range{3.0};    //!< obstacle feet farther than this are not mapped (coarse depth there) [m]
  double sample_spacing{0.025};  //!< between ground samples along a ray, and between rays at max_range [m]
  double obstacle_depth{0.0};    //!< floor behind an obstacle's foot also marked occupied [m]
  double hit{0.9};               //!< log-odds added per frame for an occupied cell
  double miss{0.4};              //!< log-odds removed per frame for a free cell
  double clamp{4.0};             //!< log-odds bound
  //! On a floor found patterned, a ray's obstacle foot needs this many distinct non-floor pixels in a
  //! row (the appearance model's specks at the tiles' corners are one or two tall); elsewhere two.
  int patterned_foot_pixels{3};
  void validate() const;  //!< throws ConfigError
};

enum class CellState : std::uint8_t { unknown, free, occupied };
constexpr double kMaxMapCells = 2.5e7;  //!< cells of one floor map, at most

//! What cv::erode gives with a 3 x 1 rectangle and BORDER_REPLICATE, written out (on a 320 x 240
//! frame OpenCV's thread pool cost more than the pass): each pixel the least of itself and its
//! left and right neighbours, the image's edge columns taken as repeated. `out` is (re)allocated.
void erode_3x1(const cv::Mat& in, cv::Mat& out);

class FloorMap {
 public:
  //! A map first covering the rectangle (min x, min y, max x, max y) [m] plus `margin`; it grows as needed.
  FloorMap(const Eigen::Vector4d& area, std::shared_ptr<const vision::CameraModel> camera, FloorMapParams params = {});
  //! Throws ConfigError naming the size and the limit unless a map of `area` fits (at most kMaxMapCells cells).
  static void check_area(const Eigen::Vector4d& area, const FloorMapParams& params);
  const FloorMapParams& params() const noexcept { return params_; }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  Eigen::Vector2d origin() const noexcept { return origin_; }        //!< world point of cell (0, 0)'s corner [m]
  double resolution() const noexcept { return params_.resolution; }  //!< cell size [m]
  //! The ground rays of the camera: how many, and the ground samples over all of them that fall in the image.
  int rays() const noexcept { return static_cast<int>(ray_begin_.size()) - 1; }
  std::size_t ray_samples() const noexcept { return sample_pixel_.size(); }
  //! The nearest floor the camera sees, in its best direction, from the robot's centre [m]: floor
  //! nearer than this all around is never seen from where the robot stands, even turning on the spot.
  double blind_radius() const noexcept { return blind_radius_; }

  //! Adds one binary image (free 255) seen from `pose`; the map grows to hold what it sees. A ray's
  //! obstacle foot needs two distinct non-floor pixels in a row along it, `patterned_foot_pixels` when
  //! the floor is `patterned` (fewer: speckle, neither floor nor obstacle). False (and nothing changed)
  //! for an image of the wrong size or type or a non-finite pose. Never throws.
  bool integrate(const cv::Mat& binary, const sim::Pose& pose, bool patterned = false) noexcept;
  //! The cells under a footprint of `radius` [m] at `pose` are known free (the robot stands there).
  void mark_footprint(const sim::Pose& pose, double radius) noexcept;
  //! Marks the cell holding `p` as an obstacle for planning and the guard (not as evidence: log_odds
  //! and state() do not show it): where the loop found the way blocked. Never throws.
  void block(const Eigen::Vector2d& p) noexcept;
  //! Undoes block(p) (the cell holding `p` is planned as what was seen of it again). Never throws.
  void unblock(const Eigen::Vector2d& p) noexcept;
  //! Grows the map so that it covers the rectangle (min x, min y, max x, max y) [m]; false past 25 million cells.
  bool ensure(const Eigen::Vector4d& area) noexcept;

  //! Log-odds per cell (rows x cols, CV_32F; row 0 at min y).
  const cv::Mat& log_odds() const noexcept { return log_odds_; }
  //! 0 never seen, 1 seen by the camera.
  const cv::Mat& seen() const noexcept { return seen_; }
  //! 1 where the robot's footprint has stood.
  const cv::Mat& traversed() const noexcept { return traversed_; }
  CellState state(const Eigen::Vector2d& p) const noexcept;  //!< unknown outside the map
  bool occupied(const Eigen::Vector2d& p) const noexcept;
  //! Seen by the camera or stood on by the robot.
  bool known(const Eigen::Vector2d& p) const noexcept;
  //! Distance from a point to the nearest mapped obstacle foot [m] (1e6 where none lies within 1 m).
  double clearance(const Eigen::Vector2d& p) noexcept;
  //! Whether clearance(p) < limit (the same answer, from fewer cells: only those that can hold a
  //! foot nearer than `limit`, and only until one is found).
  bool nearer_than(const Eigen::Vector2d& p, double limit) noexcept;
  //! Whether the straight segment keeps `inflation` from every mapped obstacle foot.
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) noexcept;
  //! Per cell, the distance from its centre to the nearest mapped obstacle foot [m] (rows x cols, CV_32F;
  //! 1e6 where none lies within 1 m).
  const cv::Mat& distance() noexcept;
  //! Whether the open floor around `p` (the cells 4-connected to p's whose distance to the nearest
  //! mapped obstacle foot is at least `open_above` [m]) is enclosed by mapped obstacles within `within`
  //! [m] of p and was never seen as floor nor stood on: the inside of an obstacle, which the camera
  //! sees only from outside. False when p's cell is not open or lies off the map. Never throws.
  bool enclosed_unseen(const Eigen::Vector2d& p, double open_above, double within) noexcept;
  //! The cell (row, column) holding a world point; false outside the map.
  bool cell_of(const Eigen::Vector2d& p, int& r, int& c) const noexcept {
    const double fc = (p.x() - origin_.x()) / params_.resolution, fr = (p.y() - origin_.y()) / params_.resolution;
    if (!(fc >= 0 && fr >= 0 && fc < cols_ && fr < rows_)) return false;
    c = static_cast<int>(fc);
    r = static_cast<int>(fr);
    return true;
  }
  //! The centre of cell (r, c), world frame [m].
  Eigen::Vector2d cell_centre(int r, int c) const noexcept {
    return {origin_.x() + (c + 0.5) * params_.resolution, origin_.y() + (r + 0.5) * params_.resolution};
  }
  //! The obstacle feet of the occupied cells (world frame [m]), one per cell.
  std::vector<Eigen::Vector2d> obstacle_points() const;
  //! Occupied cells whose state changed from free (seen) to occupied at the last integrate(): where
  //! something appeared since it was last seen as floor (world points of the cell centres).
  const std::vector<Eigen::Vector2d>& appeared() const noexcept { return appeared_; }
  //! Cells seen occupied before and free at the last integrate(): where something left.
  const std::vector<Eigen::Vector2d>& vanished() const noexcept { return vanished_; }
  //! The obstacle feet the last integrate() mapped (world frame [m], one per ground ray that met one).
  const std::vector<Eigen::Vector2d>& view_feet() const noexcept { return view_feet_; }

 private:
  void build_rays();
  void update_distance() noexcept;
  bool nearer_than(const Eigen::Vector2d& p, int r, int c, double limit) noexcept;
  // The least squared distance from p to the nearest feet the distance field gives the 3 x 3
  // cells around p's cell (r, c): clearance's first answer (kFar squared when none).
  double nearest_feet2(const Eigen::Vector2d& p, int r, int c) const noexcept;
  // The least of b2 and the squared distances from p to the feet of the cells within `span` of
  // (r, c); returns as soon as the least one's root falls below `stop` (0: it never does).
  float least_foot2(const Eigen::Vector2d& p, int r, int c, int span, float b2, double stop) const noexcept;
  void mark_dirty(int r, int c) noexcept;
  bool grow_to(double x0, double y0, double x1, double y1) noexcept;
  std::shared_ptr<const vision::CameraModel> camera_;
  FloorMapParams params_;
  Eigen::Vector2d origin_;
  int rows_{0}, cols_{0};
  cv::Mat log_odds_, seen_, traversed_, distance_;
  cv::Mat floor_;                      // the binary image of the last frame, obstacles widened by a pixel sideways
  std::vector<Eigen::Vector2f> foot_;  // per cell: the obstacle foot seen in it (world frame)
  std::vector<float> foot_range_;      // its distance from the camera when seen [m]
  std::vector<std::uint8_t> blocked_;  // per cell: blocked by the loop (block())
  std::vector<int> nearest_;           // per cell: the occupied cell whose foot is nearest (-1: none)
  std::vector<int> stamp_;
  int dirty_r0_{0}, dirty_c0_{0}, dirty_r1_{-1}, dirty_c1_{-1};  // cells whose foot or state changed
  std::vector<int> near_tmp_;
  std::vector<float> d2_tmp_;
  int frame_{0};
  // The ground rays, robot frame: per ray a run of samples [ray_begin_[i], ray_begin_[i + 1]).
  std::vector<int> ray_begin_;
  std::vector<std::int32_t> sample_pixel_;  // pixel index v * width + u of the sample
  std::vector<Eigen::Vector2f> sample_point_;
  std::vector<float> sample_range_;
  std::vector<Eigen::Vector2f> ray_dir_;
  Eigen::Vector2d foot_point_;  // the camera's foot point, robot frame
  double reach_{0.0};           // farthest a sample lies from the robot frame origin [m]
  double blind_radius_{0.0};
  std::vector<Eigen::Vector2d> appeared_, vanished_, view_feet_;
  std::vector<Eigen::Vector2d> feet_;  // per ray, this frame's obstacle foot (robot frame; NaN: none)
};

}  // namespace harmonav::nav
