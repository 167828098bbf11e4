// harmonav::nav: worlds and their files.
#include "harmonav/nav/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"

namespace harmonav::nav {

using Json = json::Value;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

const Colour kPalette[] = {{40, 40, 160}, {150, 60, 30}, {40, 110, 40}, {30, 60, 110}, {110, 40, 110}, {60, 60, 60}};

constexpr NameTable<Shape, 2> kShapeNames{{{{Shape::cylinder, "cylinder"}, {Shape::box, "box"}}}};
constexpr NameTable<MotionKind, 3> kMotionKindNames{
    {{{MotionKind::none, "none"}, {MotionKind::line, "line"}, {MotionKind::circle, "circle"}}}};
}  // namespace

std::string to_string(Shape s) { return kShapeNames.name(s); }
Shape shape_from_string(const std::string& name) { return kShapeNames.parse(name, "shape", "shape"); }
std::string to_string(MotionKind k) { return kMotionKindNames.name(k); }
MotionKind motion_kind_from_string(const std::string& name) {
  return kMotionKindNames.parse(name, "kind", "motion kind");
}

Eigen::Vector2d Obstacle::position_at(double t) const noexcept {
  switch (motion.kind) {
    case MotionKind::none:
      return position;
    case MotionKind::line: {
      const Eigen::Vector2d d = motion.to - position;
      const double len = d.norm();
      if (!(len > 0.0) || !(motion.speed > 0.0)) return position;
      double s = std::fmod(motion.speed * t, 2.0 * len);
      if (s < 0) s += 2.0 * len;
      if (s > len) s = 2.0 * len - s;
      return position + d * (s / len);
    }
    case MotionKind::circle: {
      const Eigen::Vector2d r = position - motion.centre;
      const double rad = r.norm();
      if (!(rad > 0.0)) return position;
      const double a = std::atan2(r.y(), r.x()) + (motion.clockwise ? -1.0 : 1.0) * motion.speed / rad * t;
      return motion.centre + rad * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
  }
  return position;
}

namespace {
// Signed distance from the offset d (from a box's centre) to the outline of a box of full lengths
// `size` turned by the angle of cosine cy and sine sy.
inline double box_distance(const Eigen::Vector2d& d, double cy, double sy, const Eigen::Vector2d& size) noexcept {
  const Eigen::Vector2d local(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y());
  const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * size;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside;
}
}  // namespace

double Obstacle::distance(const Eigen::Vector2d& point, double t) const noexcept {
  const Eigen::Vector2d c = position_at(t);
  if (shape == Shape::cylinder) return (point - c).norm() - radius;
  return box_distance(point - c, std::cos(yaw), std::sin(yaw), size);
}

double Obstacle::bounding_radius() const noexcept { return shape == Shape::cylinder ? radius : 0.5 * size.norm(); }

bool World::has_moving_obstacles() const noexcept {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [](const Obstacle& o) { return o.motion.kind != MotionKind::none && o.motion.speed > 0.0; });
}

double World::clearance(const Eigen::Vector2d& point, double t) const noexcept {
  double best = kInf;
  for (const auto& o : obstacles) best = std::min(best, o.distance(point, t));
  return best;
}

int World::nearest(const Eigen::Vector2d& point, double t) const noexcept {
  int best = -1;
  double d = kInf;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const double di = obstacles[i].distance(point, t);
    if (di < d) {
      d = di;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Eigen::Vector4d World::bounds() const {
  Eigen::Vector4d b(std::min(start.x, goal.x()), std::min(start.y, goal.y()), std::max(start.x, goal.x()),
                    std::max(start.y, goal.y()));
  auto grow = [&](const Eigen::Vector2d& p, double r) {
    b[0] = std::min(b[0], p.x() - r);
    b[1] = std::min(b[1], p.y() - r);
    b[2] = std::max(b[2], p.x() + r);
    b[3] = std::max(b[3], p.y() + r);
  };
  for (const auto& o : obstacles) {
    const double r = o.bounding_radius();
    grow(o.position, r);
    if (o.motion.kind == MotionKind::line) grow(o.motion.to, r);
    if (o.motion.kind == MotionKind::circle) grow(o.motion.centre, r + (o.position - o.motion.centre).norm());
  }
  return b;
}

void World::validate() const {
  require_finite(start.x, "start[0]");
  require_finite(start.y, "start[1]");
  require_finite(start.phi, "start[2]");
  require_finite(goal.x(), "goal[0]");
  require_finite(goal.y(), "goal[1]");
  require_positive(goal_tolerance, "goal_tolerance");
  require_positive(floor.tile, "floor.tile");
  require_positive(floor.grain, "floor.grain");
  require_in_range(floor.noise, 0.0, 128.0, "floor.noise");
  require_positive(light.gain, "light.gain");
  require_in_range(light.variation, 0.0, 1.0, "light.variation");
  require_positive(light.period, "light.period");
  require_in_range(light.noise, 0.0, 128.0, "light.noise");
  if (!std::isnan(reference_path_length)) require_positive(reference_path_length, "reference_path_length");
  require(obstacles.size() <= kMaxObstacles, "obstacles",
          "holds " + std::to_string(obstacles.size()) + " obstacles, more than the limit of " +
              std::to_string(kMaxObstacles));
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    const std::string f = indexed("obstacles", static_cast<long>(i));
    require_finite(o.position.x(), f + ".position[0]");
    require_finite(o.position.y(), f + ".position[1]");
    require_positive(o.height, f + ".height");
    require_in_range(o.stripes, 0.0, 1.0, f + ".stripes");
    if (o.shape == Shape::cylinder) {
      require_positive(o.radius, f + ".radius");
    } else {
      require_positive(o.size.x(), f + ".size[0]");
      require_positive(o.size.y(), f + ".size[1]");
      require_finite(o.yaw, f + ".yaw");
    }
    require_non_negative(o.motion.speed, f + ".motion.speed");
    require(o.motion.to.allFinite() && o.motion.centre.allFinite(), f + ".motion", "must be finite");
  }
}

// ------------------------------------------------------------------ JSON

namespace {

using json::Array;
using json::Object;

Eigen::Vector2d point(const Array& a) {
  const auto v = a.numbers(2, 2);
  return {v[0], v[1]};
}

Colour colour(const Array& a) {
  const auto v = a.numbers(3, 3);
  Colour c{};
  for (std::size_t i = 0; i < 3; ++i) c[i] = static_cast<std::uint8_t>(a.integer(i, 0, 255));
  return c;
}

Obstacle read_obstacle(const Array& list, std::size_t index) {
  Obstacle o;
  o.colour = kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
  if (list[index].is_array()) {  // BARN: [x, y, radius]
    const auto v = list.array(index).numbers(3, 3);
    o.position = {v[0], v[1]};
    o.radius = v[2];
    o.colour = kPalette[0];
    return o;
  }
  const Object j = list.object(index);
  j.only({"shape", "position", "radius", "size", "yaw", "height", "colour", "stripes", "motion"});
  o.shape = json::within(j.path(), [&] { return shape_from_string(j.text("shape", to_string(o.shape))); });
  o.position = point(j.array("position"));
  if (o.shape == Shape::cylinder) {
    o.radius = j.number("radius");
  } else {
    o.size = point(j.array("size"));
    o.yaw = j.number("yaw", o.yaw);
  }
  o.height = j.number("height", o.height);
  if (j.has("colour")) o.colour = colour(j.array("colour"));
  o.stripes = j.number("stripes", o.stripes);
  if (j.has("motion")) {
    const Object m = j.object("motion");
    m.only({"kind", "to", "centre", "speed", "clockwise"});
    o.motion.kind =
        json::within(m.path(), [&] { return motion_kind_from_string(m.text("kind", to_string(o.motion.kind))); });
    o.motion.speed = m.number("speed", o.motion.speed);
    if (o.motion.kind == MotionKind::line) o.motion.to = point(m.array("to"));
    if (o.motion.kind == MotionKind::circle) o.motion.centre = point(m.array("centre"));
    o.motion.clockwise = m.boolean("clockwise", o.motion.clockwise);
  }
  return o;
}

Obstacle read_wall(const Array& list, std::size_t index) {
  Obstacle o;
  o.shape = Shape::box;
  o.colour = {90, 80, 75};
  o.stripes = 0.0;
  Eigen::Vector2d a, b;
  double thickness = 0.1;
  const std::string f = list.field(index);
  if (list[index].is_array()) {
    const auto v = list.array(index).numbers(4, 5);
    a = {v[0], v[1]};
    b = {v[2], v[3]};
    if (v.size() == 5) thickness = v[4];
  } else {
    const Object j = list.object(index);
    j.only({"from", "to", "thickness", "height", "colour"});
    a = point(j.array("from"));
    b = point(j.array("to"));
    thickness = j.number("thickness", thickness);
    o.height = j.number("height", o.height);
    if (j.has("colour")) o.colour = colour(j.array("colour"));
  }
  if (!(thickness > 0)) throw ConfigError(f + ".thickness", "must be > 0, got " + detail::to_text(thickness));
  const Eigen::Vector2d d = b - a;
  if (!(d.norm() > 0)) throw ConfigError(f, "a wall needs two different end points");
  o.position = 0.5 * (a + b);
  o.size = {d.norm() + thickness, thickness};
  o.yaw = std::atan2(d.y(), d.x());
  return o;
}

World read_world(const json::Value& value, const std::string& src) {
  const Object j(value, "", src);
  // Two formats: harmonav.world (the header is required) and the BARN scene, which has
  // no header and only its own keys (start, goal, obstacles as [x, y, radius], ...).
  const bool barn = !value.contains("format");
  if (barn) {
    for (auto it = value.begin(); it != value.end(); ++it)
      if (!(it.key() == "name" || it.key() == "source" || it.key() == "start" || it.key() == "goal" ||
            it.key() == "obstacles" || it.key() == "reference_path_length"))
        j.fail(it.key(),
               "unknown key in a BARN scene (name, source, start, goal, obstacles, reference_path_length); "
               "a harmonav world file starts with \"format\": \"harmonav.world\", \"version\": 1");
  } else {
    j.header("harmonav.world", 1);
    j.only({"format", "version", "name", "source", "description", "start", "goal", "goal_tolerance", "obstacles",
            "walls", "floor", "sky", "light", "reference_path_length"});
  }
  World w;
  w.name = j.text("name", w.name);
  j.text("source", "");  // free text, checked to be text
  j.text("description", "");
  const auto s = j.numbers("start", 2, 3);
  w.start = {s[0], s[1], s.size() == 3 ? s[2] : 0.0};
  w.goal = point(j.array("goal"));
  w.goal_tolerance = j.number("goal_tolerance", w.goal_tolerance);
  if (j.has("reference_path_length")) w.reference_path_length = j.number("reference_path_length");
  if (j.has("obstacles")) {
    const Array obs = j.array("obstacles");
    require(
        obs.size() <= kMaxObstacles, "obstacles",
        "holds " + std::to_string(obs.size()) + " obstacles, more than the limit of " + std::to_string(kMaxObstacles));
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (barn && !obs[i].is_array())
        throw ConfigError(obs.field(i), "a BARN scene's obstacle is [x, y, radius], got " + json::preview(obs[i]), src);
      w.obstacles.push_back(read_obstacle(obs, i));
    }
  }
  if (j.has("walls")) {
    const Array walls = j.array("walls");
    require(walls.size() + w.obstacles.size() <= kMaxObstacles, "walls",
            "obstacles and walls together exceed the limit of " + std::to_string(kMaxObstacles));
    for (std::size_t i = 0; i < walls.size(); ++i) w.obstacles.push_back(read_wall(walls, i));
  }
  if (j.has("floor")) {
    const Object f = j.object("floor");
    f.only({"colour", "colour2", "tile", "grain", "noise"});
    if (f.has("colour")) w.floor.colour = colour(f.array("colour"));
    if (f.has("colour2")) w.floor.colour2 = colour(f.array("colour2"));
    w.floor.tile = f.number("tile", w.floor.tile);
    w.floor.grain = f.number("grain", w.floor.grain);
    w.floor.noise = f.number("noise", w.floor.noise);
  }
  if (j.has("sky")) w.sky = colour(j.array("sky"));
  if (j.has("light")) {
    const Object l = j.object("light");
    l.only({"gain", "variation", "period", "noise"});
    w.light.gain = l.number("gain", w.light.gain);
    w.light.variation = l.number("variation", w.light.variation);
    w.light.period = l.number("period", w.light.period);
    w.light.noise = l.number("noise", w.light.noise);
  }
  w.validate();
  return w;
}

}  // namespace

World world_from_json(const std::string& text, const std::string& src) {
  return json::with_source(src, [&] { return read_world(json::parse(text, src), src); });
}

World load_world(const std::string& path) {
  return json::with_source(path, [&] { return read_world(json::parse_file(path), path); });
}

std::string world_to_json(const World& w, int indent) {
  auto colour = [](const Colour& c) { return Json::array({c[0], c[1], c[2]}); };
  Json obs = Json::array();
  for (const auto& o : w.obstacles) {
    Json jo = {{"shape", to_string(o.shape)},
               {"position", {o.position.x(), o.position.y()}},
               {"height", o.height},
               {"colour", colour(o.colour)},
               {"stripes", o.stripes}};
    if (o.shape == Shape::cylinder) {
      jo["radius"] = o.radius;
    } else {
      jo["size"] = {o.size.x(), o.size.y()};
      jo["yaw"] = o.yaw;
    }
    if (o.motion.kind != MotionKind::none) {
      Json m = {{"kind", to_string(o.motion.kind)}, {"speed", o.motion.speed}};
      if (o.motion.kind == MotionKind::line) m["to"] = {o.motion.to.x(), o.motion.to.y()};
      if (o.motion.kind == MotionKind::circle) {
        m["centre"] = {o.motion.centre.x(), o.motion.centre.y()};
        m["clockwise"] = o.motion.clockwise;
      }
      jo["motion"] = m;
    }
    obs.push_back(jo);
  }
  Json j = {{"format", "harmonav.world"},
            {"version", 1},
            {"name", w.name},
            {"start", {w.start.x, w.start.y, w.start.phi}},
            {"goal", {w.goal.x(), w.goal.y()}},
            {"goal_tolerance", w.goal_tolerance},
            {"floor",
             {{"colour", colour(w.floor.colour)},
              {"colour2", colour(w.floor.colour2)},
              {"tile", w.floor.tile},
              {"grain", w.floor.grain},
              {"noise", w.floor.noise}}},
            {"sky", colour(w.sky)},
            {"obstacles", obs}};
  const LightStyle plain;
  if (w.light.gain != plain.gain || w.light.variation != plain.variation || w.light.noise != plain.noise)
    j["light"] = {
        {"gain", w.light.gain}, {"variation", w.light.variation}, {"period", w.light.period}, {"noise", w.light.noise}};
  if (std::isfinite(w.reference_path_length)) j["reference_path_length"] = w.reference_path_length;
  return j.dump(indent);
}

void save_world(const World& w, const std::string& path) { write_text_file_atomic(path, world_to_json(w, 2) + "\n"); }

namespace {
// An obstacle standing still, for distances from many points: Obstacle::distance with the box's
// cosine and sine computed once (the same values).
struct StillShape {
  bool cylinder{true};
  Eigen::Vector2d c{0, 0}, size{0, 0};
  double radius{0.0}, cy{1.0}, sy{0.0}, reach{0.0};  // reach: the footprint lies within this of c
  explicit StillShape(const Obstacle& o)
      : cylinder(o.shape == Shape::cylinder),
        c(o.position_at(0.0)),
        size(o.size),
        radius(o.radius),
        cy(std::cos(o.yaw)),
        sy(std::sin(o.yaw)),
        reach(o.bounding_radius()) {}
  double distance(const Eigen::Vector2d& point) const noexcept {
    return cylinder ? (point - c).norm() - radius : box_distance(point - c, cy, sy, size);
  }
};
}  // namespace

void clearance_grid(const std::vector<Obstacle>& obstacles, double x0, double y0, double res, int nx, int ny,
                    double radius, std::vector<float>& out) {
  std::vector<StillShape> shapes;
  shapes.reserve(obstacles.size());
  for (const auto& o : obstacles) shapes.emplace_back(o);
  out.assign(static_cast<std::size_t>(nx) * ny, static_cast<float>(kInf - radius));
  // Blocks of cells: an obstacle whose nearest possible distance to the block exceeds another's
  // farthest cannot be the nearest of any of its cells (a millimetre of slack for rounding).
  constexpr int kBlock = 16;
  constexpr double kSlack = 1e-3;
  std::vector<std::size_t> near;
  for (int by = 0; by < ny; by += kBlock)
    for (int bx = 0; bx < nx; bx += kBlock) {
      const int ex = std::min(nx, bx + kBlock), ey = std::min(ny, by + kBlock);
      const Eigen::Vector2d lo(x0 + bx * res, y0 + by * res), hi(x0 + (ex - 1) * res, y0 + (ey - 1) * res);
      double farthest = kInf;
      std::vector<double> nearest(shapes.size());
      for (std::size_t i = 0; i < shapes.size(); ++i) {
        const StillShape& sh = shapes[i];
        const Eigen::Vector2d gap = (lo - sh.c).cwiseMax(sh.c - hi).cwiseMax(0.0);
        nearest[i] = gap.norm() - sh.reach;
        const Eigen::Vector2d far = (sh.c - lo).cwiseAbs().cwiseMax((hi - sh.c).cwiseAbs());
        farthest = std::min(farthest, far.norm() - (sh.cylinder ? sh.radius : 0.0));
      }
      near.clear();
      for (std::size_t i = 0; i < shapes.size(); ++i)
        if (nearest[i] - kSlack <= farthest) near.push_back(i);
      for (int iy = by; iy < ey; ++iy)
        for (int ix = bx; ix < ex; ++ix) {
          const Eigen::Vector2d p(x0 + ix * res, y0 + iy * res);
          double best = kInf;
          for (std::size_t i : near) best = std::min(best, shapes[i].distance(p));
          out[static_cast<std::size_t>(iy) * nx + ix] = static_cast<float>(best - radius);
        }
    }
}

PassageCheck check_passage(const World& w, double radius, double side_margin, double res) {
  require_positive(radius, "radius");
  require_non_negative(side_margin, "side_margin");
  require_positive(res, "resolution");
  World still = w;
  still.obstacles.clear();
  for (const auto& o : w.obstacles)
    if (o.motion.kind == MotionKind::none || o.motion.speed <= 0.0) still.obstacles.push_back(o);
  Eigen::Vector4d b = w.bounds();
  const double pad = radius + 0.5;
  const double x0 = b[0] - pad, y0 = b[1] - pad;
  const int nx = static_cast<int>(std::ceil((b[2] - b[0] + 2 * pad) / res)) + 1;
  const int ny = static_cast<int>(std::ceil((b[3] - b[1] + 2 * pad) / res)) + 1;
  require(static_cast<double>(nx) * ny <= 2e7, "resolution", "the search grid would exceed 20 million cells");
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<float> clear(n);
  clearance_grid(still.obstacles, x0, y0, res, nx, ny, radius, clear);
  auto cell = [&](const Eigen::Vector2d& p) {
    const int ix = std::clamp(static_cast<int>(std::lround((p.x() - x0) / res)), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>(std::lround((p.y() - y0) / res)), 0, ny - 1);
    return static_cast<std::size_t>(iy) * nx + ix;
  };
  PassageCheck out;
  const std::size_t s0 = cell({w.start.x, w.start.y});
  if (!(clear[s0] >= 0.0f)) return out;  // the start itself is not clear
  // Dijkstra over the cells with the margin (the start's cell may have less: the robot is there).
  std::vector<double> dist(n, kInf);
  std::vector<float> narrow(n, 0.0f);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[s0] = 0.0;
  narrow[s0] = clear[s0];
  open.push({0.0, s0});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[k]) continue;
    const int ix = static_cast<int>(k % nx), iy = static_cast<int>(k / nx);
    if (Eigen::Vector2d(x0 + ix * res - w.goal.x(), y0 + iy * res - w.goal.y()).norm() <= w.goal_tolerance) {
      out.passable = true;
      out.length = d;
      out.narrowest = narrow[k];
      return out;
    }
    for (int q = 0; q < 8; ++q) {
      const int jx = ix + dx[q], jy = iy + dy[q];
      if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
      const std::size_t m = static_cast<std::size_t>(jy) * nx + jx;
      if (!(clear[m] >= side_margin)) continue;
      const double nd = d + res * (q < 4 ? 1.0 : std::sqrt(2.0));
      if (nd < dist[m]) {
        dist[m] = nd;
        narrow[m] = std::min(narrow[k], clear[m]);
        open.push({nd, m});
      }
    }
  }
  return out;
}

}  // namespace harmonav::nav
