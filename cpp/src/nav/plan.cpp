// harmonav::nav: the plan stage: the image-plane planner and the floor-map planner.
#include "harmonav/nav/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/robot/wheels.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEnclosed = 1.0;  // a goal in unseen floor enclosed within this [m]: inside an obstacle
constexpr NameTable<PlannerKind, 2> kPlannerKindNames{
    {{{PlannerKind::image, "image"}, {PlannerKind::floor_map, "floor_map"}}}};
}  // namespace

std::string to_string(PlannerKind k) { return kPlannerKindNames.name(k); }

PlannerKind planner_kind_from_string(const std::string& name) {
  return kPlannerKindNames.parse(name, "planner", "planner");
}

void GridPlannerParams::validate() const {
  require_non_negative(unknown_cost, "unknown_cost");
  require_non_negative(unknown_near_cost, "unknown_near_cost");
  require_non_negative(unknown_near, "unknown_near");
  require_non_negative(narrow_cost, "narrow_cost");
  require_non_negative(clearance_cost, "clearance_cost");
  require_positive(preferred_clearance, "preferred_clearance");
  require_non_negative(partial_progress, "partial_progress");
}

void PlanParams::validate() const {
  require_positive(horizon, "horizon");
  require_non_negative(inflation_margin, "inflation_margin");
  require_non_negative(min_margin, "min_margin");
  require_in_range(narrow_speed, 0.05, 1.0, "narrow_speed");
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
  GridPath p = plan(map, start, goal, inflation, inflation);
  if (reached_goal) *reached_goal = p.reached_goal;
  return p.points;
}

namespace {

// Moves the points of a path where it passes nearer than `inflation` to a mapped obstacle toward
// the middle of the passage (up the clearance), a few centimetres at most; then resamples.
std::vector<Eigen::Vector2d> keep_to_the_middle(FloorMap& map, std::vector<Eigen::Vector2d> path, double inflation,
                                                double step) {
  if (path.size() < 2) return path;
  // Dense in the narrow stretches only.
  std::vector<Eigen::Vector2d> dense{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if ((i & 63) == 0 && cancel::requested()) return path;  // Ctrl-C (harmonav/cancel.hpp)
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    bool narrow = false;
    for (int k = 0; k <= n && !narrow; ++k) narrow = map.nearer_than(a + (b - a) * (double(k) / n), inflation);
    if (!narrow) {
      dense.push_back(b);
      continue;
    }
    for (int k = 1; k <= n; ++k) dense.push_back(a + (b - a) * (double(k) / n));
  }
  const double e = 0.005;
  for (std::size_t i = 1; i + 1 < dense.size(); ++i) {
    if ((i & 255) == 0 && cancel::requested()) return dense;
    Eigen::Vector2d q = dense[i];
    const Eigen::Vector2d q0 = q;
    double c = map.clearance(q);
    if (c >= inflation) continue;
    // Sideways only (perpendicular to the path), so the path keeps its course through the passage.
    const Eigen::Vector2d along = (dense[i + 1] - dense[i - 1]).normalized();
    const Eigen::Vector2d side(-along.y(), along.x());
    for (int it = 0; it < 8; ++it) {
      const double g = (map.clearance(q + e * side) - map.clearance(q - e * side)) / (2 * e);
      if (std::abs(g) < 1e-3) break;
      const Eigen::Vector2d next = q + std::clamp(0.01 * g, -0.01, 0.01) * side;
      const double cn = map.clearance(next);
      if (cn <= c || (next - q0).norm() > 0.06) break;
      q = next;
      c = cn;
    }
    dense[i] = q;
  }
  return dense;
}

}  // namespace

GridPath GridPlanner::plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double inflation,
                           double min_inflation, double goal_tolerance) noexcept {
  GridPath out;
  min_inflation = std::min(min_inflation, inflation);
  try {
    // Room on the map for the start, the goal and a way around them.
    map.ensure({std::min(start.x(), goal.x()) - 1.0, std::min(start.y(), goal.y()) - 1.0,
                std::max(start.x(), goal.x()) + 1.0, std::max(start.y(), goal.y()) + 1.0});
    const cv::Mat& distance = map.distance();
    const int rows = map.rows(), cols = map.cols();
    const Eigen::Vector2d origin = map.origin();
    const double res = map.resolution();
    int sr, sc, gr, gc;
    if (!map.cell_of(start, sr, sc)) {
      out.why = "the robot is off the map";
      return out;
    }
    Eigen::Vector2d g = goal;
    if (!map.cell_of(g, gr, gc)) {
      out.why = "the goal is off the map";
      return out;
    }
    const std::size_t n = static_cast<std::size_t>(rows) * cols;
    // The cells an earlier plan reached are reset; a map of another size starts afresh.
    if (cells_.size() != n) {
      touched_.clear();
      cells_.assign(n, Cell{kInf, -1.0});
      h_.assign(n, -1.0);
      parent_.assign(n, -1);
      open_.assign(n, -1);
    } else {
      for (const int k : touched_) cells_[static_cast<std::size_t>(k)] = Cell{kInf, -1.0};
      touched_.clear();
    }
    heap_.clear();
    Cell* const cell = cells_.data();
    double* const hc = h_.data();
    int* const parent = parent_.data();
    int* const open = open_.data();
    const float* dist = distance.ptr<float>();
    const std::uint8_t* seen = map.seen().ptr<std::uint8_t>();
    const std::uint8_t* stood = map.traversed().ptr<std::uint8_t>();
    // A cell is open when a point within it may keep min_inflation (its centre, less half a cell's
    // diagonal: the path is moved to the passage's middle afterwards).
    const double open_above = min_inflation - 0.5 * std::sqrt(2.0) * res;
    // The robot may stand within the inflation radius (it got there); it may only move outward there.
    auto blocked = [&](std::size_t k) { return dist[k] < open_above; };
    const double narrow_span = std::max(inflation - min_inflation, 1e-6);
    auto step_cost = [&](std::size_t k) {
      const double d = dist[k];
      double extra = 0.0;
      if (!seen[k] && !stood[k])
        extra += params_.unknown_cost + (d < params_.unknown_near ? params_.unknown_near_cost : 0.0);
      if (d < params_.preferred_clearance) {
        const double s = (params_.preferred_clearance - d) / std::max(params_.preferred_clearance - inflation, 1e-6);
        extra += params_.clearance_cost * std::min(1.0, s) * std::min(1.0, s);
      }
      if (d < inflation) extra += params_.narrow_cost * std::min(1.0, (inflation - d) / narrow_span);
      return 1.0 + extra;
    };
    // Where the path may end: the goal's cell, or, when the footprint cannot stand there, any open
    // cell within the goal tolerance.
    const std::size_t goal_k = static_cast<std::size_t>(gr) * cols + gc;
    const bool goal_open = !blocked(goal_k);
    const double reach = std::max(0.0, goal_tolerance - 0.05);
    auto is_goal = [&](std::size_t k) {
      if (k == goal_k) return true;
      if (goal_open || reach <= 0.0) return false;
      const Eigen::Vector2d c = map.cell_centre(static_cast<int>(k / cols), static_cast<int>(k % cols));
      return (c - goal).norm() <= reach;
    };
    const std::size_t s0 = static_cast<std::size_t>(sr) * cols + sc;
    const double h_slack = goal_open ? 0.0 : reach;
    // octile_unseen: the octile distance o(n) to the goal [cells], plus unknown_cost on the part of
    // the way through cells neither seen nor stood on, all of which cost at least 1 + unknown_cost
    // per unit: after its last seen cell a way runs through unseen cells only, at least
    // min(o(n), d_unseen) long, d_unseen the octile distance from the goal to the nearest seen cell.
    // Each term changes by at most the step's cost from one cell to the next (consistent). With a
    // goal tolerance the way may end up to `reach` from the goal (octile at most 1.0824 times
    // the Euclidean distance: sqrt(4 - 2 sqrt(2))), so both terms give up that much.
    const bool octile = heuristic_ == GridHeuristic::octile_unseen;
    const bool unseen_bound = heuristic_ != GridHeuristic::euclidean;
    const double diag_extra = std::sqrt(2.0) - 1.0;
    auto metric = [&](double dr, double dc) {  // dr, dc >= 0 [cells]
      return octile ? std::max(dr, dc) + diag_extra * std::min(dr, dc) : std::sqrt(dr * dr + dc * dc);
    };
    const double unknown = unseen_bound ? params_.unknown_cost : 0.0;
    double d_unseen = 0.0;  // [cells]
    if (unknown > 0.0) {
      d_unseen = kInf;
      for (int r = 0; r < rows && d_unseen > 0.0; ++r) {
        const double dr = std::abs(r - gr);
        if (dr >= d_unseen) continue;
        const std::uint8_t* sr_row = seen + static_cast<std::size_t>(r) * cols;
        const std::uint8_t* tr_row = stood + static_cast<std::size_t>(r) * cols;
        // The seen cell of this row nearest to the goal's column, looking outward from it (both
        // metrics are at least the larger of dr and dc).
        int best = -1;
        const int reach_c = std::max(gc, cols - 1 - gc);
        for (int dc = 0; dc <= reach_c; ++dc) {
          const int c1 = gc - dc, c2 = gc + dc;
          if ((c1 >= 0 && (sr_row[c1] | tr_row[c1])) || (c2 < cols && (sr_row[c2] | tr_row[c2]))) {
            best = dc;
            break;
          }
          if (std::max(dr, double(dc)) >= d_unseen) break;
        }
        if (best >= 0) d_unseen = std::min(d_unseen, metric(dr, best));
      }
      if (!std::isfinite(d_unseen)) d_unseen = 0.0;  // nothing seen: no bound from it
    }
    const double m_slack = h_slack * (octile ? std::sqrt(4.0 - 2.0 * std::sqrt(2.0)) : 1.0) * (1.0 + unknown);
    auto h = [&](int r, int c) {
      const double dr = std::abs(static_cast<double>(r - gr));
      const double dc = std::abs(static_cast<double>(c - gc));
      if (!unseen_bound) return std::max(0.0, std::sqrt(dr * dr + dc * dc) * res - h_slack);
      const double o = metric(dr, dc);
      return std::max(0.0, (o + unknown * std::min(o, d_unseen)) * res - m_slack);
    };
    // The open set: a binary min-heap of (f, cell), one entry per cell (the keys are distinct), each
    // cell knowing its entry's place; popped in the order of the (f, cell) pairs, as a priority queue
    // of pairs pops them.
    auto before = [](const OpenEntry& a, const OpenEntry& b) { return (a.f < b.f) | ((a.f == b.f) & (a.k < b.k)); };
    OpenEntry* heap = nullptr;  // heap_.data(), kept up to date
    auto place = [&](std::size_t i, const OpenEntry& e) {
      heap[i] = e;
      open[e.k] = static_cast<int>(i);
    };
    auto sift_up = [&](std::size_t i, const OpenEntry e) {
      while (i > 0) {
        const std::size_t up = (i - 1) / 2;
        if (!before(e, heap[up])) break;
        place(i, heap[up]);
        i = up;
      }
      place(i, e);
    };
    auto push = [&](const OpenEntry& e) {
      heap_.push_back(e);
      heap = heap_.data();
      sift_up(heap_.size() - 1, e);
    };
    // The top leaves: the hole goes down along the lesser children to a leaf, the last entry fills
    // it and rises (it rarely does far).
    auto pop = [&]() {
      const int top = heap[0].k;
      open[top] = -1;
      const std::size_t size = heap_.size() - 1;
      const OpenEntry e = heap[size];
      heap_.pop_back();
      if (size > 0) {
        std::size_t i = 0;
        for (;;) {
          std::size_t child = 2 * i + 1;
          if (child >= size) break;
          if (child + 1 < size && before(heap[child + 1], heap[child])) ++child;
          place(i, heap[child]);
          i = child;
        }
        sift_up(i, e);
      }
      return static_cast<std::size_t>(top);
    };
    touched_.push_back(static_cast<int>(s0));
    cell[s0] = Cell{0.0, step_cost(s0)};
    hc[s0] = h(sr, sc);
    parent[s0] = -1;
    open[s0] = -1;
    push({hc[s0], static_cast<int>(s0)});
    const int dr8[8] = {-1, 1, 0, 0, -1, -1, 1, 1}, dc8[8] = {0, 0, -1, 1, -1, 1, -1, 1};
    const double len8[8] = {1, 1, 1, 1, std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0)};
    double step_len[8];
    std::ptrdiff_t offset[8];
    for (int q = 0; q < 8; ++q) {
      step_len[q] = len8[q] * res;
      offset[q] = static_cast<std::ptrdiff_t>(dr8[q]) * cols + dc8[q];
    }
    bool found = false;
    std::size_t end_k = goal_k;
    long expanded = 0;
    for (; !heap_.empty(); ++expanded) {
      if ((expanded & 4095) == 0 && cancel::requested()) return {};  // Ctrl-C (harmonav/cancel.hpp)
      const std::size_t k = pop();
      if (is_goal(k)) {
        found = true;
        end_k = k;
        break;
      }
      const int r = static_cast<int>(k / cols), c = static_cast<int>(k % cols);
      const bool here_blocked = blocked(k);
      const double gk = cell[k].g;
      const bool inside = r > 0 && c > 0 && r < rows - 1 && c < cols - 1;
      for (int q = 0; q < 8; ++q) {
        if (!inside) {
          const int nr = r + dr8[q], nc = c + dc8[q];
          if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
        }
        const std::size_t nk = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + offset[q]);
        if (blocked(nk) && !(here_blocked && dist[nk] > dist[k])) continue;
        Cell& x = cell[nk];
        if (x.step < 0.0) {
          // First reached in this plan: its heuristic, and no place in the open heap yet.
          touched_.push_back(static_cast<int>(nk));
          x.step = step_cost(nk);
          hc[nk] = h(r + dr8[q], c + dc8[q]);
          open[nk] = -1;
        }
        const double cost = gk + step_len[q] * x.step;
        if (cost < x.g) {
          x.g = cost;
          parent[nk] = static_cast<int>(k);
          const OpenEntry e{cost + hc[nk], static_cast<int>(nk)};
          if (open[nk] < 0) {
            push(e);
          } else {
            sift_up(static_cast<std::size_t>(open[nk]), e);
          }
        }
      }
    }
    if (found) {
      if (end_k != goal_k) g = map.cell_centre(static_cast<int>(end_k / cols), static_cast<int>(end_k % cols));
    } else {
      // The goal cannot be reached on what is known: go as near to it as the map allows.
      const double hs = std::sqrt(std::pow(double(sr - gr), 2) + std::pow(double(sc - gc), 2)) * res;
      double best = hs - params_.partial_progress;
      end_k = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(cell[k].g)) continue;
        const double dk = (map.cell_centre(static_cast<int>(k / cols), static_cast<int>(k % cols)) - goal).norm();
        if (dk < best) {
          best = dk;
          end_k = k;
        }
      }
      if (end_k == n) {
        // Why: the goal's own place, or the way to it.
        bool room = false;
        const int span = static_cast<int>(std::ceil(std::max(goal_tolerance, res) / res));
        for (int dr = -span; dr <= span && !room; ++dr)
          for (int dc = -span; dc <= span && !room; ++dc) {
            const int rr = gr + dr, cc = gc + dc;
            if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
            if ((map.cell_centre(rr, cc) - goal).norm() > std::max(goal_tolerance, res)) continue;
            room = !blocked(static_cast<std::size_t>(rr) * cols + cc);
          }
        const double near = map.clearance(goal);
        if (!room && near < 1.0)
          out.why = "the goal lies in an obstacle: no place for the footprint within the goal tolerance (an obstacle " +
                    detail::fixed(near, 3) + " m from the goal)";
        else if (map.enclosed_unseen(goal, open_above, kEnclosed))
          out.why = "the goal lies in an obstacle: the floor around it is enclosed by obstacles within " +
                    detail::to_text(kEnclosed) + " m and was never seen (an obstacle " + detail::fixed(near, 3) +
                    " m from the goal)";
        else
          out.why = "the goal is walled off from the robot by the obstacles seen";
        return out;
      }
      g = map.cell_centre(static_cast<int>(end_k / cols), static_cast<int>(end_k % cols));
    }
    out.reached_goal = found;
    out.cost = cell[end_k].g;
    out.expanded = expanded;
    std::vector<Eigen::Vector2d> cells;
    std::vector<float> cell_clear;
    for (int k = static_cast<int>(end_k); k >= 0; k = parent[static_cast<std::size_t>(k)]) {
      cells.emplace_back(origin.x() + (k % cols + 0.5) * res, origin.y() + (k / cols + 0.5) * res);
      cell_clear.push_back(dist[static_cast<std::size_t>(k)]);
    }
    std::reverse(cells.begin(), cells.end());
    std::reverse(cell_clear.begin(), cell_clear.end());
    cells.front() = start;
    cells.back() = g;
    // Shortcuts: skip waypoints while the straight segment stays as clear as the cells it skips
    // (up to the inflation) (string pulling).
    std::vector<Eigen::Vector2d> path{cells.front()};
    std::size_t i = 0;
    while (i + 1 < cells.size()) {
      if (cancel::requested()) return {};
      std::size_t j = i + 1;
      const std::size_t limit = std::min(cells.size() - 1, i + 40);
      for (std::size_t q = limit; q > i + 1; --q) {
        double need = inflation;
        for (std::size_t m = i + 1; m < q; ++m) need = std::min(need, static_cast<double>(cell_clear[m]) - 0.01);
        if (map.segment_clear(cells[i], cells[q], std::max(need, min_inflation))) {
          j = q;
          break;
        }
      }
      path.push_back(cells[j]);
      i = j;
    }
    out.points = keep_to_the_middle(map, path, inflation, 0.05);
    out.clearance.reserve(out.points.size());
    for (const auto& p : out.points) out.clearance.push_back(map.clearance(p));
  } catch (...) {
    out = GridPath{};
    out.why = "planning failed";
  }
  return out;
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
      : params_(params),
        grid_(params.grid),
        radius_(robot_radius),
        inflation_(robot_radius + params.inflation_margin),
        min_inflation_(robot_radius + std::min(params.min_margin, params.inflation_margin)) {}

  Plan plan(const PlanRequest& q, FloorMap& map) noexcept override {
    Plan out;
    const Eigen::Vector2d here(q.estimate.x, q.estimate.y);
    GridPath gp = grid_.plan(map, here, q.goal, inflation_, min_inflation_, q.goal_tolerance);
    if (gp.points.size() < 2) {
      out.why = gp.why;
      return out;
    }
    out.status = vision::PlanStatus::ok;
    // The first `horizon` of it, with its clearances, speeds and the margin it needs.
    double s = 0.0;
    out.path.push_back(gp.points[0]);
    out.clearance.push_back(gp.clearance[0]);
    for (std::size_t i = 1; i < gp.points.size(); ++i) {
      const double d = (gp.points[i] - gp.points[i - 1]).norm();
      if (s + d >= params_.horizon) {
        const double a = d > 0 ? (params_.horizon - s) / d : 0.0;
        const Eigen::Vector2d p = gp.points[i - 1] + a * (gp.points[i] - gp.points[i - 1]);
        out.path.push_back(p);
        out.clearance.push_back(map.clearance(p));
        break;
      }
      s += d;
      out.path.push_back(gp.points[i]);
      out.clearance.push_back(gp.clearance[i]);
    }
    const double span = std::max(inflation_ - min_inflation_, 1e-6);
    for (double c : out.clearance) out.needed_margin = std::min(out.needed_margin, c - radius_);
    for (double c : out.clearance) {
      const double f = std::clamp((c - min_inflation_) / span, 0.0, 1.0);
      out.speed.push_back(params_.narrow_speed + (1.0 - params_.narrow_speed) * f);
    }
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
  double radius_, inflation_, min_inflation_;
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
