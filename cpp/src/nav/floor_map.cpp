// harmonav::nav: the floor map and its planner.
#include "harmonav/nav/floor_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"

namespace harmonav::nav {

void FloorMapParams::validate() const {
  require_positive(resolution, "resolution");
  require_non_negative(margin, "margin");
  require_positive(max_range, "max_range");
  require_non_negative(obstacle_depth, "obstacle_depth");
  require_positive(hit, "hit");
  require_positive(miss, "miss");
  require_positive(clamp, "clamp");
  require(column_step >= 1, "column_step", "must be >= 1");
  require(row_step >= 1, "row_step", "must be >= 1");
}

void FloorMap::check_area(const Eigen::Vector4d& area, const FloorMapParams& params) {
  params.validate();
  require(area.allFinite() && area[2] > area[0] && area[3] > area[1], "area", "needs min < max on both axes");
  const double w = area[2] - area[0] + 2 * params.margin, h = area[3] - area[1] + 2 * params.margin;
  // in doubles, before anything is narrowed to int: a goal 1e6 m away must not wrap
  const double cells = std::ceil(w / params.resolution) * std::ceil(h / params.resolution);
  require(cells <= kMaxMapCells, "area",
          "the floor map of " + detail::to_text(w) + " m x " + detail::to_text(h) + " m at " +
              detail::to_text(params.resolution) + " m per cell would have " + detail::to_text(cells) +
              " cells, more than the limit of " + detail::to_text(kMaxMapCells) +
              " (is the goal that far? a coarser map.resolution covers more)");
}

FloorMap::FloorMap(const Eigen::Vector4d& area, std::shared_ptr<const vision::CameraModel> camera,
                   FloorMapParams params)
    : camera_(std::move(camera)), params_(params) {
  if (!camera_) throw ConfigError("camera", "missing");
  params_.validate();
  check_area(area, params_);
  origin_ = {area[0] - params_.margin, area[1] - params_.margin};
  cols_ = static_cast<int>(std::ceil((area[2] - area[0] + 2 * params_.margin) / params_.resolution));
  rows_ = static_cast<int>(std::ceil((area[3] - area[1] + 2 * params_.margin) / params_.resolution));
  log_odds_ = cv::Mat::zeros(rows_, cols_, CV_32F);
  seen_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  stamp_.assign(static_cast<std::size_t>(rows_) * cols_, -1);
  const int w = camera_->width(), h = camera_->height();
  pixel_floor_.resize(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      Eigen::Vector2d f;
      if (!camera_->image_to_floor({static_cast<double>(u), static_cast<double>(v)}, f))
        f = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
      pixel_floor_[static_cast<std::size_t>(v) * w + u] = f;
    }
}

bool FloorMap::cell_of(const Eigen::Vector2d& p, int& r, int& c) const noexcept {
  const double fc = (p.x() - origin_.x()) / params_.resolution, fr = (p.y() - origin_.y()) / params_.resolution;
  if (!(fc >= 0 && fr >= 0 && fc < cols_ && fr < rows_)) return false;
  c = static_cast<int>(fc);
  r = static_cast<int>(fr);
  return true;
}

bool FloorMap::integrate(const cv::Mat& binary, const sim::Pose& pose) noexcept {
  const int w = camera_->width(), h = camera_->height();
  if (binary.empty() || binary.type() != CV_8UC1 || binary.cols != w || binary.rows != h) return false;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.phi)) return false;
  ++frame_;
  const RobotFrame robot(pose);
  const double range2 = params_.max_range * params_.max_range;
  auto update = [&](const Eigen::Vector2d& f, bool occupied) {
    int r, c;
    if (!cell_of(robot.to_world(f), r, c)) return;
    const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
    if (stamp_[k] == frame_ * 2 + (occupied ? 1 : 0)) return;
    if (occupied && stamp_[k] == frame_ * 2) {
      // free and occupied in one frame: occupied wins
    } else if (!occupied && stamp_[k] == frame_ * 2 + 1) {
      return;
    }
    stamp_[k] = frame_ * 2 + (occupied ? 1 : 0);
    float& l = log_odds_.at<float>(r, c);
    l = static_cast<float>(std::clamp(l + (occupied ? params_.hit : -params_.miss), -params_.clamp, params_.clamp));
    seen_.at<std::uint8_t>(r, c) = 1;
  };
  for (int u = 0; u < w; u += params_.column_step) {
    // First obstacle pixel from the bottom (two in a row, against single noisy pixels).
    int edge = -1;
    for (int v = h - 1; v >= 1; --v)
      if (binary.at<std::uint8_t>(v, u) == 0 && binary.at<std::uint8_t>(v - 1, u) == 0) {
        edge = v;
        break;
      }
    for (int v = h - 1; v > edge; v -= params_.row_step) {
      const Eigen::Vector2d& f = pixel_floor_[static_cast<std::size_t>(v) * w + u];
      if (!f.allFinite() || f.squaredNorm() > range2) break;
      update(f, false);
    }
    if (edge >= 0) {
      const Eigen::Vector2d& f = pixel_floor_[static_cast<std::size_t>(edge) * w + u];
      if (f.allFinite() && f.squaredNorm() <= range2) {
        const Eigen::Vector2d dir = f.normalized();
        for (double s = 0.0; s <= params_.obstacle_depth + 1e-9; s += 0.5 * params_.resolution)
          update(f + s * dir, true);
      }
    }
  }
  distance_dirty_ = true;
  return true;
}

bool FloorMap::occupied(const Eigen::Vector2d& p) const noexcept {
  int r, c;
  if (!cell_of(p, r, c)) return false;
  return log_odds_.at<float>(r, c) > 0.0f;
}

double FloorMap::clearance(const Eigen::Vector2d& p) noexcept {
  update_distance();
  int r, c;
  if (!cell_of(p, r, c)) return 0.0;
  return distance_.at<float>(r, c);
}

void FloorMap::update_distance() noexcept {
  if (!distance_dirty_) return;
  cv::Mat freemask = log_odds_ <= 0.0f;  // 255 where not occupied
  cv::distanceTransform(freemask, distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance_ *= params_.resolution;  // [m] to the nearest occupied cell centre
  distance_dirty_ = false;
}

bool FloorMap::segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) noexcept {
  update_distance();
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * params_.resolution))));
  for (int i = 0; i <= n; ++i) {
    int r, c;
    if (!cell_of(a + (b - a) * (static_cast<double>(i) / n), r, c)) return false;
    if (distance_.at<float>(r, c) < inflation) return false;
  }
  return true;
}

const cv::Mat& FloorMap::distance() noexcept {
  update_distance();
  return distance_;
}

}  // namespace harmonav::nav
