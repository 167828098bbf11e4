// Speed of the floor-map planner (nav::GridPlanner), before and after: GridPlanner::plan with its
// default heuristic (euclidean_unseen) and with the earlier one (euclidean), against
// ReferenceGridPlanner (the implementation before the indexed heap and the per-cell caches, kept
// here as it was), on the same maps and requests.
//
// The maps: the navigation loop runs once on each world (default configuration for a 0.43 m robot,
// the preset pair, every look's binary image kept); its looks are replayed into a FloorMap (integrate,
// then mark_footprint, as the loop does), and at every look the three plan from the estimate to the
// goal with the loop's inflations and goal tolerance. The reference's and the euclidean heuristic's
// answers are compared exactly (the points, the clearances, reached_goal, why), the two heuristics'
// least costs (GridPath::cost) to 1e-9, before timing; the cells each expands are counted. Each
// figure is the sum over the looks of the best of `rounds` rounds of the thread's CPU time per plan
// (on a shared machine the time the thread was not running is left out), the three in alternating
// rounds.
// Worlds: BARN scenes (default 0, 60, 120, 180, 240, 299) and a 20 m corridor whose goal lies far
// beyond what is seen (the on-robot loop's, bench/robot/bench_on_robot_loop.py).
// Usage: bench_planner [data folder, default python/harmonav/data] [rounds, default 5] [BARN indices...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "bench_worlds.hpp"
#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/world.hpp"

namespace harmonav::nav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEnclosed = 1.0;

//! GridPlanner as it was: A* with a std::priority_queue of (f, cell) holding duplicates (stale
//! entries skipped when popped), h and the step cost computed at every use, the buffers assigned
//! afresh per plan.
class ReferenceGridPlanner {
 public:
  explicit ReferenceGridPlanner(GridPlannerParams params = {}) : params_(params) {}
  GridPath plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double inflation,
                double min_inflation, double goal_tolerance = 0.0) noexcept;

 private:
  GridPlannerParams params_;
  std::vector<double> g_;
  std::vector<int> parent_;
};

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
    for (int k = 0; k <= n && !narrow; ++k) narrow = map.clearance(a + (b - a) * (double(k) / n)) < inflation;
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

GridPath ReferenceGridPlanner::plan(FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                    double inflation, double min_inflation, double goal_tolerance) noexcept {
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
    g_.assign(n, kInf);
    parent_.assign(n, -1);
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
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const std::size_t s0 = static_cast<std::size_t>(sr) * cols + sc;
    g_[s0] = 0.0;
    const double h_slack = goal_open ? 0.0 : reach;
    auto h = [&](std::size_t k) {
      const double dr = static_cast<double>(static_cast<int>(k / cols) - gr);
      const double dc = static_cast<double>(static_cast<int>(k % cols) - gc);
      return std::max(0.0, std::sqrt(dr * dr + dc * dc) * res - h_slack);
    };
    open.push({h(s0), static_cast<int>(s0)});
    const int dr8[8] = {-1, 1, 0, 0, -1, -1, 1, 1}, dc8[8] = {0, 0, -1, 1, -1, 1, -1, 1};
    const double len8[8] = {1, 1, 1, 1, std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0), std::sqrt(2.0)};
    bool found = false;
    std::size_t end_k = goal_k;
    for (long expanded = 0; !open.empty(); ++expanded) {
      if ((expanded & 4095) == 0 && cancel::requested()) return {};  // Ctrl-C (harmonav/cancel.hpp)
      const auto [f, ki] = open.top();
      open.pop();
      const std::size_t k = static_cast<std::size_t>(ki);
      if (f - h(k) > g_[k] + 1e-9) continue;
      if (is_goal(k)) {
        found = true;
        end_k = k;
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
    if (found) {
      if (end_k != goal_k) g = map.cell_centre(static_cast<int>(end_k / cols), static_cast<int>(end_k % cols));
    } else {
      // The goal cannot be reached on what is known: go as near to it as the map allows.
      const double hs = std::sqrt(std::pow(double(sr - gr), 2) + std::pow(double(sc - gc), 2)) * res;
      double best = hs - params_.partial_progress;
      end_k = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(g_[k])) continue;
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
                    detail::to_text(near) + " m from the goal)";
        else if (map.enclosed_unseen(goal, open_above, kEnclosed))
          out.why = "the goal lies in an obstacle: the floor around it is enclosed by obstacles within " +
                    detail::to_text(kEnclosed) + " m and was never seen (an obstacle " + detail::to_text(near) +
                    " m from the goal)";
        else
          out.why = "the goal is walled off from the robot by the obstacles seen";
        return out;
      }
      g = map.cell_centre(static_cast<int>(end_k / cols), static_cast<int>(end_k % cols));
    }
    out.reached_goal = found;
    std::vector<Eigen::Vector2d> cells;
    std::vector<float> cell_clear;
    for (int k = static_cast<int>(end_k); k >= 0; k = parent_[static_cast<std::size_t>(k)]) {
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

bool same(const GridPath& a, const GridPath& b) {
  if (a.reached_goal != b.reached_goal || a.why != b.why || a.points.size() != b.points.size() ||
      a.clearance.size() != b.clearance.size())
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x() != b.points[i].x() || a.points[i].y() != b.points[i].y()) return false;
  for (std::size_t i = 0; i < a.clearance.size(); ++i)
    if (a.clearance[i] != b.clearance[i]) return false;
  return true;
}

struct Figures {
  int plans{0}, differing{0}, reached{0};
  int cost_differing{0};                                // plans whose least cost differs between the heuristics
  double reference{0.0}, euclidean{0.0}, current{0.0};  // [s], summed over the plans
  double expanded_euclidean{0.0}, expanded_current{0.0};
};

Figures measure(const World& world, int rounds) {
  using bench::cpu_seconds;
  NavConfig config = default_config(0.43);
  config.look.record_frames_every = 1;
  std::shared_ptr<vision::PinholeCamera> camera = default_camera();
  Navigator navigator(world, default_controller_pair(), camera, config);
  const NavResult run = navigator.run();
  const double radius = config.loop.robot_radius;
  const double inflation = radius + config.plan.inflation_margin;
  const double min_inflation = radius + std::min(config.plan.min_margin, config.plan.inflation_margin);
  const Eigen::Vector4d area(std::min(world.start.x, world.goal.x()), std::min(world.start.y, world.goal.y()),
                             std::max(world.start.x, world.goal.x()) + 1e-3,
                             std::max(world.start.y, world.goal.y()) + 1e-3);
  FloorMap map(area, camera, config.map);
  ReferenceGridPlanner reference(config.plan.grid);
  GridPlanner euclidean(config.plan.grid), current(config.plan.grid);
  euclidean.use_heuristic(GridHeuristic::euclidean);
  Figures out;
  int look = 0;
  for (const LookRecord& lr : run.looks_log) {
    if (lr.binary.empty()) continue;
    ++look;
    map.integrate(lr.binary, lr.estimate);
    map.mark_footprint(lr.estimate, look == 1 ? std::max(radius, map.blind_radius()) : radius);
    const Eigen::Vector2d here(lr.estimate.x, lr.estimate.y);
    const GridPath a = reference.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
    const GridPath b = euclidean.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
    const GridPath c = current.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
    ++out.plans;
    out.reached += a.reached_goal ? 1 : 0;
    if (!same(a, b)) ++out.differing;
    if (b.reached_goal != c.reached_goal || std::abs(b.cost - c.cost) > 1e-9 * std::max(1.0, b.cost))
      ++out.cost_differing;
    out.expanded_euclidean += static_cast<double>(b.expanded);
    out.expanded_current += static_cast<double>(c.expanded);
    double best_a = kInf, best_b = kInf, best_c = kInf;
    for (int r = 0; r < rounds; ++r) {
      double t0 = cpu_seconds();
      reference.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
      best_a = std::min(best_a, cpu_seconds() - t0);
      t0 = cpu_seconds();
      euclidean.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
      best_b = std::min(best_b, cpu_seconds() - t0);
      t0 = cpu_seconds();
      current.plan(map, here, world.goal, inflation, min_inflation, world.goal_tolerance);
      best_c = std::min(best_c, cpu_seconds() - t0);
    }
    out.reference += best_a;
    out.euclidean += best_b;
    out.current += best_c;
  }
  return out;
}

}  // namespace
}  // namespace harmonav::nav

int main(int argc, char** argv) {
  using namespace harmonav;
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<int> barn;
  for (int i = 3; i < argc; ++i) barn.push_back(std::atoi(argv[i]));
  const auto worlds = bench::named_worlds(data, barn);
  std::printf(
      "| world | plans | reached goal | reference [ms per plan] | euclidean [ms per plan] | euclidean_unseen (the "
      "default) "
      "[ms per plan] | reference / euclidean_unseen | cells expanded: euclidean / euclidean_unseen [per plan] | "
      "reference and "
      "euclidean answers differing | least costs differing |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  nav::Figures all;
  auto row = [](const char* name, const nav::Figures& f) {
    const double n = std::max(f.plans, 1);
    std::printf("| %s | %d | %d | %.3f | %.3f | %.3f | %.2f | %.0f / %.0f | %d | %d |\n", name, f.plans, f.reached,
                1e3 * f.reference / n, 1e3 * f.euclidean / n, 1e3 * f.current / n,
                f.reference / std::max(f.current, 1e-12), f.expanded_euclidean / n, f.expanded_current / n, f.differing,
                f.cost_differing);
  };
  for (const auto& [name, world] : worlds) {
    const nav::Figures f = nav::measure(world, rounds);
    row(name.c_str(), f);
    all.plans += f.plans;
    all.reached += f.reached;
    all.differing += f.differing;
    all.cost_differing += f.cost_differing;
    all.reference += f.reference;
    all.euclidean += f.euclidean;
    all.current += f.current;
    all.expanded_euclidean += f.expanded_euclidean;
    all.expanded_current += f.expanded_current;
  }
  row("all", all);
  const bool ok = all.differing == 0 && all.cost_differing == 0;
  std::printf(ok ? "every answer of the reference and euclidean equal, every least cost equal\n" : "ANSWERS DIFFER\n");
  return ok ? 0 : 1;
}
