// harmonav::nav: the plan stage: the image-plane planner and the floor-map planner.
#include "harmonav/nav/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/robot/wheels.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string to_string(PlannerKind k) { return k == PlannerKind::image ? "image" : "floor_map"; }

PlannerKind planner_kind_from_string(const std::string& name) {
  if (name == "image") return PlannerKind::image;
  if (name == "floor_map") return PlannerKind::floor_map;
  throw ConfigError("planner", "expected image or floor_map, got '" + name + "'");
}

void GridPlannerParams::validate() const {
  require_non_negative(unknown_cost, "unknown_cost");
  require_non_negative(clearance_cost, "clearance_cost");
  require_positive(preferred_clearance, "preferred_clearance");
  require_non_negative(partial_progress, "partial_progress");
}

void PlanParams::validate() const {
  require_positive(horizon, "horizon");
  require_non_negative(inflation_margin, "inflation_margin");
  require_in_range(look_turn, 0.05, kPi, "look_turn");
  require_in_range(scan_turn, 0.05, kPi, "scan_turn");
  require_positive(no_path_timeout, "no_path_timeout");
  grid.validate();
  image.validate();
}

double half_view_angle(const vision::CameraModel& cam) noexcept {
  double best = kPi / 2;
  bool any = false;
  for (double fr : {0.5, 0.7, 0.9}) {
    const double v = fr * (cam.height() - 1);
    Eigen::Vector2d a, b;
    if (cam.image_to_floor({0.0, v}, a) && cam.image_to_floor({cam.width() - 1.0, v}, b)) {
      best = std::min({any ? best : kPi / 2, std::atan2(std::abs(a.x()), a.y()), std::atan2(std::abs(b.x()), b.y())});
      any = true;
    }
  }
  return any ? best : 0.5;
}

double polyline_length(const std::vector<Eigen::Vector2d>& p) noexcept {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

double distance_to_polyline(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& q) noexcept {
  double best = p.empty() ? kInf : (q - p[0]).norm();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector2d d = p[i] - p[i - 1];
    const double len2 = d.squaredNorm();
    const double a = len2 > 0.0 ? std::clamp((q - p[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - p[i - 1] - a * d).norm());
  }
  return best;
}

std::vector<Eigen::Vector2d> truncate(const std::vector<Eigen::Vector2d>& p, double length) {
  std::vector<Eigen::Vector2d> out;
  if (p.empty()) return out;
  out.push_back(p[0]);
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    if (s + d >= length) {
      if (d > 0) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * ((length - s) / d));
      return out;
    }
    s += d;
    out.push_back(p[i]);
  }
  return out;
}

// ------------------------------------------------------------------ A* on the floor map

GridPlanner::GridPlanner(GridPlannerParams params) : params_(params) { params_.validate(); }

std::vector<Eigen::Vector2d> GridPlanner::plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                               double inflation, bool* reached_goal) noexcept {
  std::vector<Eigen::Vector2d> path;
  if (reached_goal) *reached_goal = false;
  try {
    const cv::Mat& distance = map.distance();
    const int rows = map.rows(), cols = map.cols();
    const Eigen::Vector2d origin = map.origin();
    const double res = map.resolution();
    int sr, sc, gr, gc;
    if (!map.cell_of(start, sr, sc)) return path;
    Eigen::Vector2d g = goal;
    if (!map.cell_of(g, gr, gc)) {  // clamp the goal into the map
      g.x() = std::clamp(g.x(), origin.x() + 1e-6, origin.x() + cols * res - 1e-6);
      g.y() = std::clamp(g.y(), origin.y() + 1e-6, origin.y() + rows * res - 1e-6);
      if (!map.cell_of(g, gr, gc)) return path;
    }
    const std::size_t n = static_cast<std::size_t>(rows) * cols;
    g_.assign(n, kInf);
    parent_.assign(n, -1);
    const float* dist = distance.ptr<float>();
    const std::uint8_t* seen = map.seen().ptr<std::uint8_t>();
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
    const std::size_t s0 = static_cast<std::size_t>(sr) * cols + sc;
    const std::size_t goal_k = static_cast<std::size_t>(gr) * cols + gc;
    g_[s0] = 0.0;
    auto h = [&](std::size_t k) {
      const double dr = static_cast<double>(static_cast<int>(k / cols) - gr);
      const double dc = static_cast<double>(static_cast<int>(k % cols) - gc);
      return std::sqrt(dr * dr + dc * dc) * res;
    };
    open.push({h(s0), static_cast<int>(s0)});
    const int dr8[8] = {-1, 1, 0, 0, -1, -1, 1, 1}, dc8[8] = {0, 0, -1, 1, -1, 1, -1, 1};
    const double len8[8] = {1, 1, 1, 1, std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0)};
    bool found = false;
    for (long expanded = 0; !open.empty(); ++expanded) {
      if ((expanded & 4095) == 0 && cancel::requested()) return {};  // Ctrl-C (harmonav/cancel.hpp)
      const auto [f, ki] = open.top();
      open.pop();
      const std::size_t k = static_cast<std::size_t>(ki);
      if (f - h(k) > g_[k] + 1e-9) continue;
      if (k == goal_k) {
        found = true;
        break;
      }
      const int r = static_cast<int>(k / cols), c = static_cast<int>(k % cols);
      const bool here_blocked = blocked(k);
      for (int q = 0; q < 8; ++q) {
        const int nr = r + dr8[q], nc = c + dc8[q];
        if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
        const std::size_t nk = static_cast<std::size_t>(nr) * cols + nc;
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
      g = {origin.x() + (static_cast<double>(end_k % cols) + 0.5) * res,
           origin.y() + (static_cast<double>(end_k / cols) + 0.5) * res};
    }
    if (reached_goal) *reached_goal = found;
    std::vector<Eigen::Vector2d> cells;
    for (int k = static_cast<int>(end_k); k >= 0; k = parent_[static_cast<std::size_t>(k)])
      cells.emplace_back(origin.x() + (k % cols + 0.5) * res, origin.y() + (k / cols + 0.5) * res);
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
        if (map.segment_clear(cells[i], cells[q], inflation)) {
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

// ------------------------------------------------------------------ the two planners of the loop

namespace {

//! The paper's: plan in the current image; first turn toward a goal outside the view.
class ImagePathPlanner final : public PathPlanner {
 public:
  ImagePathPlanner(std::shared_ptr<const vision::CameraModel> camera, vision::PlannerParams params)
      : planner_(camera, params), half_fov_(half_view_angle(*camera)) {}

  Plan plan(const PlanRequest& q, FloorMap&) noexcept override {
    Plan out;
    const RobotFrame frame(q.estimate);
    const Eigen::Vector2d goal_r = frame.to_robot(q.goal);
    const double goal_bearing = std::atan2(-goal_r.x(), goal_r.y());  // counterclockwise positive
    if (!q.searching && std::abs(goal_bearing) > half_fov_ && goal_r.norm() > q.goal_tolerance) {
      out.status = vision::PlanStatus::ok;
      out.turn_first = true;
      out.turn = robot::wrap_angle(goal_bearing);
      return out;
    }
    vision::ImagePath ip;
    out.status = planner_.plan(*q.binary, goal_r, ip);
    out.message = ip.message;
    if (out.status == vision::PlanStatus::ok) {
      for (const auto& f : ip.floor) out.path.push_back(frame.to_world(f));
      out.pixels = ip.pixels;
      if (out.path.size() < 2) out.status = vision::PlanStatus::no_path;
    }
    return out;
  }

 private:
  vision::ImagePlanner planner_;
  double half_fov_;
};

//! Beyond the paper: A* on the floor map of past frames; first turn to see where the path goes.
class MapPathPlanner final : public PathPlanner {
 public:
  MapPathPlanner(const PlanParams& params, double robot_radius)
      : params_(params), grid_(params.grid), inflation_(robot_radius + params.inflation_margin) {}

  Plan plan(const PlanRequest& q, FloorMap& map) noexcept override {
    Plan out;
    const Eigen::Vector2d here(q.estimate.x, q.estimate.y);
    std::vector<Eigen::Vector2d> path = grid_.plan(map, here, q.goal, inflation_);
    if (path.size() < 2) return out;
    out.status = vision::PlanStatus::ok;
    out.path = truncate(path, params_.horizon);
    // Camera only: turn to see where the path goes before following it (at most twice in a row).
    const std::vector<Eigen::Vector2d> near = truncate(out.path, std::min(polyline_length(out.path), 0.8));
    const Eigen::Vector2d d = near.back() - here;
    const double bearing = robot::wrap_angle(std::atan2(d.y(), d.x()) - q.estimate.phi);
    if (std::abs(bearing) > params_.look_turn && d.norm() > 0.1 && turns_in_a_row_ < 2) {
      ++turns_in_a_row_;
      out.turn_first = true;
      out.turn = bearing;
    }
    return out;
  }
  void followed() noexcept override { turns_in_a_row_ = 0; }

 private:
  PlanParams params_;
  GridPlanner grid_;
  double inflation_;
  int turns_in_a_row_{0};  // turns to look without tracking in between
};

}  // namespace

std::unique_ptr<PathPlanner> make_path_planner(const PlanParams& params,
                                               std::shared_ptr<const vision::CameraModel> camera, double robot_radius) {
  if (!camera) throw ConfigError("camera", "missing");
  params.validate();
  if (params.kind == PlannerKind::image) {
    vision::PlannerParams pp = params.image;
    pp.half_width = robot_radius;
    return std::make_unique<ImagePathPlanner>(std::move(camera), pp);
  }
  return std::make_unique<MapPathPlanner>(params, robot_radius);
}

}  // namespace harmonav::nav
