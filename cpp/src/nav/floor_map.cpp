// harmonav::nav: the floor map, read along ground rays.
#include "harmonav/nav/floor_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"

namespace harmonav::nav {

void erode_3x1(const cv::Mat& in, cv::Mat& out) {
  CV_Assert(in.type() == CV_8UC1);
  const int w = in.cols, h = in.rows;
  out.create(h, w, CV_8UC1);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* a = in.ptr<std::uint8_t>(v);
    std::uint8_t* b = out.ptr<std::uint8_t>(v);
    if (w == 1) {
      b[0] = a[0];
      continue;
    }
    b[0] = std::min(a[0], a[1]);
    for (int u = 1; u + 1 < w; ++u) b[u] = std::min(std::min(a[u - 1], a[u]), a[u + 1]);
    b[w - 1] = std::min(a[w - 2], a[w - 1]);
  }
}

namespace {
constexpr float kFar = 1e6f;
constexpr double kDistanceLimit = 1.0;  // distances to feet farther than this are only "far" [m]
constexpr double kFarFootGap =
    0.1;  // floor this near occupied_range on a ray whose foot lies beyond it: not mapped [m]
}  // namespace

void FloorMapParams::validate() const {
  require_positive(resolution, "resolution");
  require_non_negative(margin, "margin");
  require_positive(grow_step, "grow_step");
  require_positive(max_range, "max_range");
  require_positive(occupied_range, "occupied_range");
  require_positive(sample_spacing, "sample_spacing");
  require(
      sample_spacing <= resolution, "sample_spacing",
      "must not exceed the resolution (" + detail::to_text(resolution) + " m), got " + detail::to_text(sample_spacing));
  require_non_negative(obstacle_depth, "obstacle_depth");
  require_positive(hit, "hit");
  require_positive(miss, "miss");
  require_positive(clamp, "clamp");
  require(patterned_foot_pixels >= 1, "patterned_foot_pixels",
          "must be >= 1, got " + std::to_string(patterned_foot_pixels));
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
  traversed_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  const std::size_t n = static_cast<std::size_t>(rows_) * cols_;
  foot_.assign(n, Eigen::Vector2f::Zero());
  foot_range_.assign(n, kFar);
  blocked_.assign(n, 0);
  stamp_.assign(n, -1);
  build_rays();
}

void FloorMap::build_rays() {
  const vision::CameraModel& cam = *camera_;
  const int w = cam.width(), h = cam.height();
  const Eigen::Vector3d centre = cam.centre();
  foot_point_ = centre.head<2>();
  // The azimuths seen, from the camera's foot point: over the image border's floor points.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto consider = [&](double u, double v) {
    Eigen::Vector2d f;
    if (!cam.image_to_floor({u, v}, f)) return;
    const Eigen::Vector2d d = f - foot_point_;
    if (d.norm() < 1e-6) return;
    const double a = std::atan2(d.x(), d.y());  // from straight ahead, positive to the right
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  };
  for (int u = 0; u < w; ++u) {
    consider(u, h - 1);
    consider(u, 0);
  }
  for (int v = 0; v < h; ++v) {
    consider(0, v);
    consider(w - 1, v);
  }
  ray_begin_.assign(1, 0);
  if (!(hi > lo)) return;  // the camera sees no floor
  const double range = params_.max_range;
  const double ds = params_.sample_spacing;
  const int n_rays = std::max(2, static_cast<int>(std::ceil((hi - lo) * range / ds)) + 1);
  const int n_samples = static_cast<int>(std::floor(range / ds));
  for (int i = 0; i < n_rays; ++i) {
    const double a = lo + (hi - lo) * i / (n_rays - 1);
    const Eigen::Vector2d dir(std::sin(a), std::cos(a));
    ray_dir_.push_back(dir.cast<float>());
    for (int j = 1; j <= n_samples; ++j) {
      const double s = j * ds;
      const Eigen::Vector2d q = foot_point_ + s * dir;
      Eigen::Vector2d px;
      if (!cam.floor_to_image(q, px) || !px.allFinite()) break;
      if (px.y() > h - 0.5) continue;  // below the image: the blind zone in front of the robot
      if (px.x() < -0.5 || px.x() >= w - 0.5 || px.y() < -0.5) break;  // the ray leaves the view
      const int u = std::clamp(static_cast<int>(std::lround(px.x())), 0, w - 1);
      const int v = std::clamp(static_cast<int>(std::lround(px.y())), 0, h - 1);
      sample_pixel_.push_back(v * w + u);
      sample_point_.push_back(q.cast<float>());
      sample_range_.push_back(static_cast<float>(s));
      reach_ = std::max(reach_, q.norm());
    }
    ray_begin_.push_back(static_cast<int>(sample_pixel_.size()));
  }
  blind_radius_ = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < static_cast<int>(ray_begin_.size()); ++i)
    if (ray_begin_[i + 1] > ray_begin_[i])
      blind_radius_ = std::min(blind_radius_, static_cast<double>(sample_point_[ray_begin_[i]].norm()));
  if (!std::isfinite(blind_radius_)) blind_radius_ = 0.0;
}

bool FloorMap::ensure(const Eigen::Vector4d& area) noexcept {
  if (!area.allFinite()) return false;
  return grow_to(area[0], area[1], area[2], area[3]);
}

bool FloorMap::grow_to(double x0, double y0, double x1, double y1) noexcept {
  const double res = params_.resolution;
  const double mx0 = origin_.x(), my0 = origin_.y();
  const double mx1 = mx0 + cols_ * res, my1 = my0 + rows_ * res;
  if (x0 >= mx0 && y0 >= my0 && x1 < mx1 && y1 < my1) return true;
  // Whole cells on each side that needs room, at least grow_step.
  const int step = static_cast<int>(std::ceil(params_.grow_step / res));
  auto extra = [&](double need) {
    return need > 0.0 ? std::max(step, static_cast<int>(std::ceil(need / res)) + 1) : 0;
  };
  const int left = extra(mx0 - x0), below = extra(my0 - y0), right = extra(x1 - mx1), above = extra(y1 - my1);
  const int nc = cols_ + left + right, nr = rows_ + below + above;
  if (static_cast<double>(nr) * nc > kMaxMapCells) return false;
  try {
    auto grow_mat = [&](cv::Mat& m) {
      cv::Mat bigger = cv::Mat::zeros(nr, nc, m.type());
      m.copyTo(bigger(cv::Rect(left, below, cols_, rows_)));
      m = bigger;
    };
    grow_mat(log_odds_);
    grow_mat(seen_);
    grow_mat(traversed_);
    auto grow_vec = [&](auto& v, auto fill) {
      std::remove_reference_t<decltype(v)> bigger(static_cast<std::size_t>(nr) * nc, fill);
      for (int r = 0; r < rows_; ++r)
        std::copy(v.begin() + static_cast<std::ptrdiff_t>(r) * cols_,
                  v.begin() + static_cast<std::ptrdiff_t>(r + 1) * cols_,
                  bigger.begin() + static_cast<std::ptrdiff_t>(r + below) * nc + left);
      v.swap(bigger);
    };
    grow_vec(foot_, Eigen::Vector2f::Zero().eval());
    grow_vec(foot_range_, kFar);
    grow_vec(blocked_, std::uint8_t{0});
    grow_vec(stamp_, -1);
  } catch (...) {
    return false;
  }
  origin_ -= Eigen::Vector2d(left * res, below * res);
  rows_ = nr;
  cols_ = nc;
  return true;  // the distances are computed afresh for the new size
}

bool FloorMap::integrate(const cv::Mat& binary, const sim::Pose& pose, bool patterned) noexcept {
  const int foot_pixels = patterned ? params_.patterned_foot_pixels : 2;
  const int w = camera_->width(), h = camera_->height();
  if (binary.empty() || binary.type() != CV_8UC1 || binary.cols != w || binary.rows != h) return false;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.phi)) return false;
  const double reach = reach_ + 0.1;
  if (!grow_to(pose.x - reach, pose.y - reach, pose.x + reach, pose.y + reach)) return false;
  ++frame_;
  appeared_.clear();
  vanished_.clear();
  view_feet_.clear();
  const RobotFrame robot(pose);
  // Floor only where a pixel and its left and right neighbours are floor: a ray that grazes an
  // obstacle's silhouette (vertical edges run along the rays' images, toward the nadir's image)
  // must meet it at its foot, not wander in and out of it up its side.
  try {
    erode_3x1(binary, floor_);
  } catch (...) {
    return false;
  }
  const std::uint8_t* img = floor_.ptr<std::uint8_t>();
  auto pixel_free = [&](std::int32_t idx) { return img[idx] != 0; };
  float* L = log_odds_.ptr<float>();
  std::uint8_t* seen = seen_.ptr<std::uint8_t>();
  auto update = [&](const Eigen::Vector2d& world, bool occupied, float range) {
    int r, c;
    if (!cell_of(world, r, c)) return;
    const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
    const int mark = frame_ * 2 + (occupied ? 1 : 0);
    if (stamp_[k] == mark || (!occupied && stamp_[k] == frame_ * 2 + 1)) return;  // occupied wins in a frame
    const bool undo_free = occupied && stamp_[k] == frame_ * 2;
    const bool was_seen = seen[k] != 0 && stamp_[k] < frame_ * 2;  // seen before this frame
    stamp_[k] = mark;
    float& l = L[k];
    const float before = undo_free ? l + static_cast<float>(params_.miss) : l;
    l = static_cast<float>(std::clamp(static_cast<double>(before) + (occupied ? params_.hit : -params_.miss),
                                      -params_.clamp, params_.clamp));
    if ((before > 0.0f) != (l > 0.0f)) mark_dirty(r, c);
    if (occupied) {
      // The foot seen nearest, or a new one where the cell was not occupied before.
      if (before <= 0.0f || range <= foot_range_[k] + 0.3f) {
        const Eigen::Vector2f f = world.cast<float>();
        if (l > 0.0f && f != foot_[k]) mark_dirty(r, c);
        foot_[k] = f;
        foot_range_[k] = range;
      }
      if (before <= 0.0f && l > 0.0f && was_seen) appeared_.push_back(cell_centre(r, c));
    } else if (before > 0.0f && l <= 0.0f) {
      vanished_.push_back(cell_centre(r, c));
    }
    seen[k] = 1;
  };
  const double range_occ = params_.occupied_range;
  const int n_rays = rays();
  // Per ray: the foot of the nearest obstacle (robot frame), NaN where the ray meets none.
  feet_.assign(static_cast<std::size_t>(n_rays), Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (int i = 0; i < n_rays; ++i) {
    const int b = ray_begin_[i], e = ray_begin_[i + 1];
    int last_free = -1;  // last sample seen as floor
    int run_start = -1;  // first sample of the current run of non-floor samples
    int run_pixels = 0;  // distinct pixels in that run
    std::int32_t run_last_pixel = -1;
    int foot = -1;
    for (int j = b; j < e; ++j) {
      const std::int32_t px = sample_pixel_[j];
      if (pixel_free(px)) {
        // A run of non-floor samples over a single pixel is noise: neither floor nor obstacle.
        run_start = -1;
        run_pixels = 0;
        run_last_pixel = -1;
        last_free = j;
        continue;
      }
      if (run_start < 0) run_start = j;
      if (px != run_last_pixel) {
        ++run_pixels;
        run_last_pixel = px;
      }
      if (run_pixels >= foot_pixels) {
        foot = run_start;
        break;
      }
    }
    // Free evidence up to the foot. Where the foot lies beyond occupied_range it is not mapped
    // (coarse depth), and neither is the floor just before it: those cells would read as floor
    // seen free, and the foot mapped there from nearer as something that moved in.
    const bool far_foot = foot >= 0 && sample_range_[foot] > range_occ;
    const float free_limit = far_foot ? static_cast<float>(range_occ - kFarFootGap) : std::numeric_limits<float>::max();
    for (int j = b, stop = foot >= 0 ? foot : e; j < stop; ++j)
      if (pixel_free(sample_pixel_[j]) && sample_range_[j] <= free_limit)
        update(robot.to_world(sample_point_[j].cast<double>()), false, sample_range_[j]);
    // No floor before it on this ray: the obstacle's foot is out of view (beside the image or in the
    // blind zone), and what is seen is its side, above the ground: no occupancy from it.
    if (foot < 0 || last_free < b) continue;
    // The foot lies between the last floor sample and the first non-floor one: bisect on the floor.
    Eigen::Vector2d a = sample_point_[last_free].cast<double>();
    Eigen::Vector2d z = sample_point_[foot].cast<double>();
    for (int it = 0; it < 4; ++it) {
      const Eigen::Vector2d m = 0.5 * (a + z);
      Eigen::Vector2d px;
      if (!camera_->floor_to_image(m, px)) break;
      const int u = std::clamp(static_cast<int>(std::lround(px.x())), 0, w - 1);
      const int v = std::clamp(static_cast<int>(std::lround(px.y())), 0, h - 1);
      if (pixel_free(v * w + u))
        a = m;
      else
        z = m;
    }
    if ((a - foot_point_).norm() <= range_occ) feet_[static_cast<std::size_t>(i)] = a;
  }
  // A foot stands on a surface: a neighbouring ray meets it near by. A foot alone is a ray that
  // grazed a silhouette's edge (or noise), seen up the obstacle's side: not occupancy.
  auto range_of = [&](int i) { return (feet_[static_cast<std::size_t>(i)] - foot_point_).norm(); };
  for (int i = 0; i < n_rays; ++i) {
    const Eigen::Vector2d& f = feet_[static_cast<std::size_t>(i)];
    if (!f.allFinite()) continue;
    const double range = range_of(i);
    const double tol = std::max(0.08, 0.04 * range);
    bool supported = false;
    for (int k : {i - 1, i + 1})
      if (k >= 0 && k < n_rays && feet_[static_cast<std::size_t>(k)].allFinite() &&
          std::abs(range_of(k) - range) <= tol)
        supported = true;
    if (!supported) continue;
    view_feet_.push_back(robot.to_world(f));
    const Eigen::Vector2d dir = ray_dir_[i].cast<double>();
    for (double s = 0.0; s <= params_.obstacle_depth + 1e-9; s += 0.5 * params_.resolution)
      update(robot.to_world(f + s * dir), true, static_cast<float>(range));
  }
  return true;
}

void FloorMap::block(const Eigen::Vector2d& p) noexcept {
  if (!p.allFinite() || !grow_to(p.x() - 0.1, p.y() - 0.1, p.x() + 0.1, p.y() + 0.1)) return;
  int r, c;
  if (!cell_of(p, r, c)) return;
  const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
  if (!(log_odds_.at<float>(r, c) > 0.0f)) foot_[k] = p.cast<float>();
  blocked_[k] = 1;
  mark_dirty(r, c);
}

void FloorMap::unblock(const Eigen::Vector2d& p) noexcept {
  int r, c;
  if (!p.allFinite() || !cell_of(p, r, c)) return;
  const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
  if (!blocked_[k]) return;
  blocked_[k] = 0;
  mark_dirty(r, c);
}

void FloorMap::mark_footprint(const sim::Pose& pose, double radius) noexcept {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !(radius >= 0.0)) return;
  if (!grow_to(pose.x - radius - 0.1, pose.y - radius - 0.1, pose.x + radius + 0.1, pose.y + radius + 0.1)) return;
  int r0, c0, r1, c1;
  if (!cell_of({pose.x - radius, pose.y - radius}, r0, c0) || !cell_of({pose.x + radius, pose.y + radius}, r1, c1))
    return;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if ((cell_centre(r, c) - Eigen::Vector2d(pose.x, pose.y)).norm() <= radius) traversed_.at<std::uint8_t>(r, c) = 1;
}

CellState FloorMap::state(const Eigen::Vector2d& p) const noexcept {
  int r, c;
  if (!cell_of(p, r, c)) return CellState::unknown;
  if (log_odds_.at<float>(r, c) > 0.0f) return CellState::occupied;
  if (seen_.at<std::uint8_t>(r, c) || traversed_.at<std::uint8_t>(r, c)) return CellState::free;
  return CellState::unknown;
}

std::vector<Eigen::Vector2d> FloorMap::obstacle_points() const {
  std::vector<Eigen::Vector2d> out;
  const float* L = log_odds_.ptr<float>();
  for (std::size_t k = 0; k < foot_.size(); ++k)
    if (L[k] > 0.0f) out.push_back(foot_[k].cast<double>());
  return out;
}

bool FloorMap::occupied(const Eigen::Vector2d& p) const noexcept { return state(p) == CellState::occupied; }

bool FloorMap::known(const Eigen::Vector2d& p) const noexcept {
  int r, c;
  if (!cell_of(p, r, c)) return false;
  return seen_.at<std::uint8_t>(r, c) || traversed_.at<std::uint8_t>(r, c);
}

double FloorMap::nearest_feet2(const Eigen::Vector2d& p, int r, int c) const noexcept {
  double best2 = static_cast<double>(kFar) * kFar;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || cc < 0 || rr >= rows_ || cc >= cols_) continue;
      const int s = nearest_[static_cast<std::size_t>(rr) * cols_ + cc];
      if (s < 0) continue;
      best2 = std::min(best2, (foot_[static_cast<std::size_t>(s)].cast<double>() - p).squaredNorm());
    }
  return best2;
}

double FloorMap::clearance(const Eigen::Vector2d& p) noexcept {
  update_distance();
  int r, c;
  if (!cell_of(p, r, c)) return kFar;
  // A first answer from the nearest feet of the cells around (the propagated field can miss the
  // nearest foot by a centimetre or so), then every foot within that distance, exactly.
  double best2 = nearest_feet2(p, r, c);
  if (best2 >= kDistanceLimit * kDistanceLimit) return kFar;
  const int span = static_cast<int>(std::ceil(std::sqrt(best2) / params_.resolution)) + 1;
  return std::sqrt(static_cast<double>(least_foot2(p, r, c, span, static_cast<float>(best2), 0.0)));
}

float FloorMap::least_foot2(const Eigen::Vector2d& p, int r, int c, int span, float b2, double stop) const noexcept {
  const int r0 = std::max(0, r - span), r1 = std::min(rows_ - 1, r + span);
  const int c0 = std::max(0, c - span), c1 = std::min(cols_ - 1, c + span);
  const float* L = log_odds_.ptr<float>();
  const float px = static_cast<float>(p.x()), py = static_cast<float>(p.y());
  for (int rr = r0; rr <= r1; ++rr) {
    const std::size_t row = static_cast<std::size_t>(rr) * cols_;
    for (int cc = c0; cc <= c1; ++cc) {
      if (!(L[row + cc] > 0.0f) && !blocked_[row + cc]) continue;
      const Eigen::Vector2f& f = foot_[row + cc];
      const float dx = f.x() - px, dy = f.y() - py;
      const float d2 = dx * dx + dy * dy;
      if (d2 < b2) {
        b2 = d2;
        if (std::sqrt(static_cast<double>(b2)) < stop) return b2;
      }
    }
  }
  return b2;
}

bool FloorMap::nearer_than(const Eigen::Vector2d& p, double limit) noexcept {
  update_distance();
  int r, c;
  if (!cell_of(p, r, c)) return static_cast<double>(kFar) < limit;
  return nearer_than(p, r, c, limit);
}

bool FloorMap::nearer_than(const Eigen::Vector2d& p, int r, int c, double limit) noexcept {
  // clearance(p) < limit, step by step: clearance() is at least 0, and is the square root of the
  // least of the same squared distances; a foot lies in its cell, so one nearer than `limit` lies
  // within ceil(limit / resolution) + 1 cells of p's (a cell to spare), inside clearance()'s square.
  if (!(limit > 0.0)) return false;
  double best2 = nearest_feet2(p, r, c);
  if (best2 >= kDistanceLimit * kDistanceLimit) return static_cast<double>(kFar) < limit;
  float b2 = static_cast<float>(best2);
  if (std::sqrt(static_cast<double>(b2)) < limit) return true;
  int span = static_cast<int>(std::ceil(std::sqrt(best2) / params_.resolution)) + 1;
  const double near = std::ceil(limit / params_.resolution) + 1.0;
  if (near < static_cast<double>(span)) span = static_cast<int>(near);
  return std::sqrt(static_cast<double>(least_foot2(p, r, c, span, b2, limit))) < limit;
}

const cv::Mat& FloorMap::distance() noexcept {
  update_distance();
  return distance_;
}

void FloorMap::mark_dirty(int r, int c) noexcept {
  dirty_r0_ = std::min(dirty_r0_, r);
  dirty_c0_ = std::min(dirty_c0_, c);
  dirty_r1_ = std::max(dirty_r1_, r);
  dirty_c1_ = std::max(dirty_c1_, c);
}

void FloorMap::update_distance() noexcept {
  const std::size_t n = static_cast<std::size_t>(rows_) * cols_;
  if (nearest_.size() != n || distance_.rows != rows_ || distance_.cols != cols_) {
    nearest_.assign(n, -1);
    distance_.create(rows_, cols_, CV_32F);
    distance_.setTo(kFar);
    dirty_r0_ = 0;
    dirty_c0_ = 0;
    dirty_r1_ = rows_ - 1;
    dirty_c1_ = cols_ - 1;
  }
  if (dirty_r0_ > dirty_r1_) return;
  // Only cells within distance_limit of a changed cell can change: recompute those, from the
  // feet within distance_limit of them.
  const int reach = static_cast<int>(std::ceil(kDistanceLimit / params_.resolution)) + 1;
  const int wr0 = std::max(0, dirty_r0_ - reach), wc0 = std::max(0, dirty_c0_ - reach);
  const int wr1 = std::min(rows_ - 1, dirty_r1_ + reach), wc1 = std::min(cols_ - 1, dirty_c1_ + reach);
  const int gr0 = std::max(0, wr0 - reach), gc0 = std::max(0, wc0 - reach);
  const int gr1 = std::min(rows_ - 1, wr1 + reach), gc1 = std::min(cols_ - 1, wc1 + reach);
  dirty_r0_ = dirty_c0_ = std::numeric_limits<int>::max();
  dirty_r1_ = dirty_c1_ = -1;
  // Exact distances to the feet, propagated as the nearest foot's cell (8-point sequential
  // Euclidean distance transform, forward and backward passes) over the region. The region's
  // arrays have a rim of one cell without a foot, so a neighbour off the region is one without.
  const int R = gr1 - gr0 + 1, C = gc1 - gc0 + 1;
  const std::size_t W = static_cast<std::size_t>(C) + 2;  // a row of the arrays, rim included
  try {
    near_tmp_.assign((static_cast<std::size_t>(R) + 2) * W, -1);
    d2_tmp_.assign((static_cast<std::size_t>(R) + 2) * W, kFar * kFar);
  } catch (...) {
    return;
  }
  auto at = [W](int r, int c) { return static_cast<std::size_t>(r + 1) * W + static_cast<std::size_t>(c + 1); };
  const float* L = log_odds_.ptr<float>();
  const float res = static_cast<float>(params_.resolution);
  const float ox = static_cast<float>(origin_.x()) + (static_cast<float>(gc0) + 0.5f) * res;
  const float oy = static_cast<float>(origin_.y()) + (static_cast<float>(gr0) + 0.5f) * res;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) {
      const std::size_t g = static_cast<std::size_t>(r + gr0) * cols_ + (c + gc0);
      if (!(L[g] > 0.0f) && !blocked_[g]) continue;
      const std::size_t k = at(r, c);
      near_tmp_[k] = static_cast<int>(g);
      const float dx = foot_[g].x() - (ox + static_cast<float>(c) * res),
                  dy = foot_[g].y() - (oy + static_cast<float>(r) * res);
      d2_tmp_[k] = dx * dx + dy * dy;
    }
  int* const near = near_tmp_.data();
  float* const d2 = d2_tmp_.data();
  const Eigen::Vector2f* const foot = foot_.data();
  // Cell k (centre x, y) takes the neighbour's nearest foot when that is nearer. A neighbour whose
  // nearest foot is k's own gives the distance k holds already (the same sums), so it is skipped.
  auto relax = [&](std::size_t k, float x, float y, std::size_t kn) {
    const int s = near[kn];
    if (s < 0 || s == near[k]) return;
    const Eigen::Vector2f& f = foot[static_cast<std::size_t>(s)];
    const float dx = f.x() - x, dy = f.y() - y;
    const float dd = dx * dx + dy * dy;
    if (dd < d2[k]) {
      d2[k] = dd;
      near[k] = s;
    }
  };
  const std::size_t up = W, down = W;
  for (int r = 0; r < R; ++r) {
    const float y = oy + static_cast<float>(r) * res;
    for (int c = 0; c < C; ++c) {
      const std::size_t k = at(r, c);
      const float x = ox + static_cast<float>(c) * res;
      relax(k, x, y, k - up - 1);
      relax(k, x, y, k - up);
      relax(k, x, y, k - up + 1);
      relax(k, x, y, k - 1);
    }
    for (int c = C - 1; c >= 0; --c) {
      const std::size_t k = at(r, c);
      relax(k, ox + static_cast<float>(c) * res, y, k + 1);
    }
  }
  for (int r = R - 1; r >= 0; --r) {
    const float y = oy + static_cast<float>(r) * res;
    for (int c = C - 1; c >= 0; --c) {
      const std::size_t k = at(r, c);
      const float x = ox + static_cast<float>(c) * res;
      relax(k, x, y, k + down + 1);
      relax(k, x, y, k + down);
      relax(k, x, y, k + down - 1);
      relax(k, x, y, k + 1);
    }
    for (int c = 0; c < C; ++c) {
      const std::size_t k = at(r, c);
      relax(k, ox + static_cast<float>(c) * res, y, k - 1);
    }
  }
  // Written back where the region holds every foot within distance_limit; farther counts as far.
  const float limit2 = static_cast<float>(kDistanceLimit * kDistanceLimit);
  float* d = distance_.ptr<float>();
  for (int r = wr0; r <= wr1; ++r)
    for (int c = wc0; c <= wc1; ++c) {
      const std::size_t k = at(r - gr0, c - gc0);
      const std::size_t g = static_cast<std::size_t>(r) * cols_ + c;
      if (d2_tmp_[k] < limit2) {
        d[g] = std::sqrt(d2_tmp_[k]);
        nearest_[g] = near_tmp_[k];
      } else {
        d[g] = kFar;
        nearest_[g] = -1;
      }
    }
}

bool FloorMap::enclosed_unseen(const Eigen::Vector2d& p, double open_above, double within) noexcept {
  update_distance();
  int r0, c0;
  if (!p.allFinite() || !(within > 0.0) || !cell_of(p, r0, c0)) return false;
  const float* d = distance_.ptr<float>();
  const float* L = log_odds_.ptr<float>();
  const std::uint8_t* seen = seen_.ptr<std::uint8_t>();
  const std::uint8_t* stood = traversed_.ptr<std::uint8_t>();
  auto open = [&](std::size_t k) { return static_cast<double>(d[k]) >= open_above && !blocked_[k]; };
  const std::size_t start = static_cast<std::size_t>(r0) * cols_ + c0;
  if (!open(start)) return false;
  try {
    std::vector<std::size_t> todo{start};
    std::vector<std::uint8_t> mark(static_cast<std::size_t>(rows_) * cols_, 0);
    mark[start] = 1;
    while (!todo.empty()) {
      const std::size_t k = todo.back();
      todo.pop_back();
      const int r = static_cast<int>(k / cols_), c = static_cast<int>(k % cols_);
      if ((seen[k] && !(L[k] > 0.0f)) || stood[k]) return false;  // floor seen or stood on
      if ((cell_centre(r, c) - p).norm() > within) return false;  // not enclosed near by
      if (r == 0 || c == 0 || r == rows_ - 1 || c == cols_ - 1) return false;
      const std::size_t next[4] = {k - 1, k + 1, k - static_cast<std::size_t>(cols_),
                                   k + static_cast<std::size_t>(cols_)};
      for (std::size_t q : next)
        if (!mark[q] && open(q)) {
          mark[q] = 1;
          todo.push_back(q);
        }
    }
  } catch (...) {
    return false;
  }
  return true;
}

bool FloorMap::segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double inflation) noexcept {
  update_distance();
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * params_.resolution))));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    int r, c;
    if (!cell_of(p, r, c)) return false;
    if (nearer_than(p, r, c, inflation)) return false;
  }
  return true;
}

}  // namespace harmonav::nav
