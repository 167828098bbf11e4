// harmonav::nav: the floor map and its planner.
#include "harmonav/nav/floor_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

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
  require_non_negative(unknown_cost, "unknown_cost");
  require_non_negative(clearance_cost, "clearance_cost");
  require_positive(preferred_clearance, "preferred_clearance");
  require_non_negative(partial_progress, "partial_progress");
}

FloorMap::FloorMap(const Eigen::Vector4d& area, std::shared_ptr<const vision::CameraModel> camera,
                   FloorMapParams params)
    : camera_(std::move(camera)), params_(params) {
  if (!camera_) throw ConfigError("camera", "missing");
  params_.validate();
  require(area.allFinite() && area[2] > area[0] && area[3] > area[1], "area", "needs min < max on both axes");
  origin_ = {area[0] - params_.margin, area[1] - params_.margin};
  cols_ = static_cast<int>(std::ceil((area[2] - area[0] + 2 * params_.margin) / params_.resolution));
  rows_ = static_cast<int>(std::ceil((area[3] - area[1] + 2 * params_.margin) / params_.resolution));
  require(static_cast<double>(rows_) * cols_ <= 2.5e7, "resolution", "the map would exceed 25 million cells");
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
  const double cph = std::cos(pose.phi), sph = std::sin(pose.phi);
  auto to_world = [&](const Eigen::Vector2d& f) {
    return Eigen::Vector2d(pose.x + f.x() * sph + f.y() * cph, pose.y - f.x() * cph + f.y() * sph);
  };
  const double range2 = params_.max_range * params_.max_range;
  auto update = [&](const Eigen::Vector2d& f, bool occupied) {
    int r, c;
    if (!cell_of(to_world(f), r, c)) return;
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

std::vector<Eigen::Vector2d> FloorMap::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double inflation,
                                            bool* reached_goal) noexcept {
  std::vector<Eigen::Vector2d> path;
  if (reached_goal) *reached_goal = false;
  try {
    update_distance();
    int sr, sc, gr, gc;
    if (!cell_of(start, sr, sc)) return path;
    Eigen::Vector2d g = goal;
    if (!cell_of(g, gr, gc)) {  // clamp the goal into the map
      g.x() = std::clamp(g.x(), origin_.x() + 1e-6, origin_.x() + cols_ * params_.resolution - 1e-6);
      g.y() = std::clamp(g.y(), origin_.y() + 1e-6, origin_.y() + rows_ * params_.resolution - 1e-6);
      if (!cell_of(g, gr, gc)) return path;
    }
    const std::size_t n = static_cast<std::size_t>(rows_) * cols_;
    g_.assign(n, kInf);
    parent_.assign(n, -1);
    const float* dist = distance_.ptr<float>();
    const std::uint8_t* seen = seen_.ptr<std::uint8_t>();
    const double res = params_.resolution;
    // The robot may stand within the inflation radius (it got there); it may only move outward there.
    auto blocked = [&](std::size_t k) { return dist[k] < inflation; };
    auto step_cost = [&](std::size_t k) {
      double extra = seen[k] ? 0.0 : params_.unknown_cost;
      const double d = dist[k];
      if (d < params_.preferred_clearance) {
        const double s = (params_.preferred_clearance - d) / std::max(params_.preferred_clearance - inflation, 1e-6);
        extra += params_.clearance_cost * std::min(1.0, s) * std::min(1.0, s);
      }
      return 1.0 + extra;
    };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const std::size_t s0 = static_cast<std::size_t>(sr) * cols_ + sc;
    const std::size_t goal_k = static_cast<std::size_t>(gr) * cols_ + gc;
    g_[s0] = 0.0;
    auto h = [&](std::size_t k) {
      const double dr = static_cast<double>(static_cast<int>(k / cols_) - gr);
      const double dc = static_cast<double>(static_cast<int>(k % cols_) - gc);
      return std::sqrt(dr * dr + dc * dc) * res;
    };
    open.push({h(s0), static_cast<int>(s0)});
    const int dr8[8] = {-1, 1, 0, 0, -1, -1, 1, 1}, dc8[8] = {0, 0, -1, 1, -1, 1, -1, 1};
    const double len8[8] = {1, 1, 1, 1, std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0)};
    bool found = false;
    while (!open.empty()) {
      const auto [f, ki] = open.top();
      open.pop();
      const std::size_t k = static_cast<std::size_t>(ki);
      if (f - h(k) > g_[k] + 1e-9) continue;
      if (k == goal_k) {
        found = true;
        break;
      }
      const int r = static_cast<int>(k / cols_), c = static_cast<int>(k % cols_);
      const bool here_blocked = blocked(k);
      for (int q = 0; q < 8; ++q) {
        const int nr = r + dr8[q], nc = c + dc8[q];
        if (nr < 0 || nc < 0 || nr >= rows_ || nc >= cols_) continue;
        const std::size_t nk = static_cast<std::size_t>(nr) * cols_ + nc;
        if (blocked(nk) && !(here_blocked && dist[nk] > dist[k])) continue;
        const double cost = g_[k] + len8[q] * res * step_cost(nk);
        if (cost < g_[nk]) {
          g_[nk] = cost;
          parent_[nk] = static_cast<int>(k);
          open.push({cost + h(nk), static_cast<int>(nk)});
        }
      }
    }
    std::size_t end_k = goal_k;
    if (!found) {
      // The goal cannot be reached on what is known: go as near to it as the map allows.
      double best = h(s0) - params_.partial_progress;
      end_k = n;
      for (std::size_t k = 0; k < n; ++k)
        if (std::isfinite(g_[k]) && h(k) < best) {
          best = h(k);
          end_k = k;
        }
      if (end_k == n) return path;
      g = {origin_.x() + (static_cast<double>(end_k % cols_) + 0.5) * res,
           origin_.y() + (static_cast<double>(end_k / cols_) + 0.5) * res};
    }
    if (reached_goal) *reached_goal = found;
    std::vector<Eigen::Vector2d> cells;
    for (int k = static_cast<int>(end_k); k >= 0; k = parent_[static_cast<std::size_t>(k)])
      cells.emplace_back(origin_.x() + (k % cols_ + 0.5) * res, origin_.y() + (k / cols_ + 0.5) * res);
    std::reverse(cells.begin(), cells.end());
    cells.front() = start;
    cells.back() = g;
    // Shortcuts: skip waypoints while the straight segment stays clear (string pulling).
    path.push_back(cells.front());
    std::size_t i = 0;
    while (i + 1 < cells.size()) {
      std::size_t j = i + 1;
      const std::size_t limit = std::min(cells.size() - 1, i + 40);
      for (std::size_t q = limit; q > i + 1; --q)
        if (segment_clear(cells[i], cells[q], inflation)) {
          j = q;
          break;
        }
      path.push_back(cells[j]);
      i = j;
    }
  } catch (...) {
    path.clear();
  }
  return path;
}

}  // namespace harmonav::nav
