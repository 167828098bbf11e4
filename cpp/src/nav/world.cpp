// harmonav::nav: worlds and their files.
#include "harmonav/nav/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <queue>
#include <set>
#include <utility>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"

namespace harmonav::nav {

using json = nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

const Colour kPalette[] = {{40, 40, 160}, {150, 60, 30}, {40, 110, 40}, {30, 60, 110}, {110, 40, 110}, {60, 60, 60}};
}  // namespace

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

double Obstacle::distance(const Eigen::Vector2d& point, double t) const noexcept {
  const Eigen::Vector2d c = position_at(t);
  if (shape == Shape::cylinder) return (point - c).norm() - radius;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const Eigen::Vector2d d = point - c;
  const Eigen::Vector2d local(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y());
  const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * size;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside;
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

struct Reader {
  std::string src;

  [[noreturn]] void fail(const std::string& field, const std::string& msg) const { throw ConfigError(field, msg, src); }

  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "must be a number, got " + j.dump());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
  }

  std::vector<double> numbers(const json& j, const std::string& field, std::size_t lo, std::size_t hi) const {
    if (!j.is_array() || j.size() < lo || j.size() > hi)
      fail(field, "expected an array of " + std::to_string(lo) + (lo == hi ? "" : "-" + std::to_string(hi)) +
                      " numbers, got " + j.dump());
    std::vector<double> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], indexed(field, static_cast<long>(i))));
    return out;
  }

  Eigen::Vector2d point(const json& j, const std::string& field) const {
    const auto v = numbers(j, field, 2, 2);
    return {v[0], v[1]};
  }

  Colour colour(const json& j, const std::string& field) const {
    const auto v = numbers(j, field, 3, 3);
    Colour c{};
    for (int i = 0; i < 3; ++i) {
      if (v[i] < 0 || v[i] > 255 || v[i] != std::floor(v[i]))
        fail(indexed(field, i), "must be an integer in [0, 255], got " + j[i].dump());
      c[i] = static_cast<std::uint8_t>(v[i]);
    }
    return c;
  }

  void keys(const json& j, const std::string& field, const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(field, "expected an object, got " + j.dump());
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!allowed.count(it.key())) fail(field.empty() ? it.key() : field + "." + it.key(), "unknown key");
  }
};

Obstacle read_obstacle(const Reader& r, const json& j, const std::string& f, std::size_t index) {
  Obstacle o;
  o.colour = kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
  if (j.is_array()) {  // BARN: [x, y, radius]
    const auto v = r.numbers(j, f, 3, 3);
    o.position = {v[0], v[1]};
    o.radius = v[2];
    o.colour = kPalette[0];
    return o;
  }
  r.keys(j, f, {"shape", "position", "radius", "size", "yaw", "height", "colour", "stripes", "motion"});
  const std::string shape = j.value("shape", std::string("cylinder"));
  if (shape == "cylinder")
    o.shape = Shape::cylinder;
  else if (shape == "box")
    o.shape = Shape::box;
  else
    r.fail(f + ".shape", "expected cylinder or box, got '" + shape + "'");
  if (!j.contains("position")) r.fail(f + ".position", "missing");
  o.position = r.point(j["position"], f + ".position");
  if (o.shape == Shape::cylinder) {
    if (!j.contains("radius")) r.fail(f + ".radius", "missing");
    o.radius = r.number(j["radius"], f + ".radius");
  } else {
    if (!j.contains("size")) r.fail(f + ".size", "missing");
    o.size = r.point(j["size"], f + ".size");
    if (j.contains("yaw")) o.yaw = r.number(j["yaw"], f + ".yaw");
  }
  if (j.contains("height")) o.height = r.number(j["height"], f + ".height");
  if (j.contains("colour")) o.colour = r.colour(j["colour"], f + ".colour");
  if (j.contains("stripes")) o.stripes = r.number(j["stripes"], f + ".stripes");
  if (j.contains("motion")) {
    const json& m = j["motion"];
    const std::string mf = f + ".motion";
    r.keys(m, mf, {"kind", "to", "centre", "speed", "clockwise"});
    const std::string kind = m.value("kind", std::string("none"));
    if (kind == "none")
      o.motion.kind = MotionKind::none;
    else if (kind == "line")
      o.motion.kind = MotionKind::line;
    else if (kind == "circle")
      o.motion.kind = MotionKind::circle;
    else
      r.fail(mf + ".kind", "expected none, line or circle, got '" + kind + "'");
    if (m.contains("speed")) o.motion.speed = r.number(m["speed"], mf + ".speed");
    if (o.motion.kind == MotionKind::line) {
      if (!m.contains("to")) r.fail(mf + ".to", "missing");
      o.motion.to = r.point(m["to"], mf + ".to");
    }
    if (o.motion.kind == MotionKind::circle) {
      if (!m.contains("centre")) r.fail(mf + ".centre", "missing");
      o.motion.centre = r.point(m["centre"], mf + ".centre");
    }
    if (m.contains("clockwise")) {
      if (!m["clockwise"].is_boolean()) r.fail(mf + ".clockwise", "must be true or false");
      o.motion.clockwise = m["clockwise"];
    }
  }
  return o;
}

Obstacle read_wall(const Reader& r, const json& j, const std::string& f) {
  Obstacle o;
  o.shape = Shape::box;
  o.colour = {90, 80, 75};
  o.stripes = 0.0;
  Eigen::Vector2d a, b;
  double thickness = 0.1;
  if (j.is_array()) {
    const auto v = r.numbers(j, f, 4, 5);
    a = {v[0], v[1]};
    b = {v[2], v[3]};
    if (v.size() == 5) thickness = v[4];
  } else {
    r.keys(j, f, {"from", "to", "thickness", "height", "colour"});
    if (!j.contains("from")) r.fail(f + ".from", "missing");
    if (!j.contains("to")) r.fail(f + ".to", "missing");
    a = r.point(j["from"], f + ".from");
    b = r.point(j["to"], f + ".to");
    if (j.contains("thickness")) thickness = r.number(j["thickness"], f + ".thickness");
    if (j.contains("height")) o.height = r.number(j["height"], f + ".height");
    if (j.contains("colour")) o.colour = r.colour(j["colour"], f + ".colour");
  }
  if (!(thickness > 0)) r.fail(f + ".thickness", "must be > 0");
  const Eigen::Vector2d d = b - a;
  if (!(d.norm() > 0)) r.fail(f, "a wall needs two different end points");
  o.position = 0.5 * (a + b);
  o.size = {d.norm() + thickness, thickness};
  o.yaw = std::atan2(d.y(), d.x());
  return o;
}

}  // namespace

World world_from_json(const std::string& text, const std::string& src) {
  Reader r{src};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ConfigError("", std::string("malformed JSON: ") + e.what(), src);
  }
  r.keys(j, "",
         {"format", "version", "name", "source", "description", "start", "goal", "goal_tolerance", "obstacles", "walls",
          "floor", "sky", "light", "reference_path_length"});
  if (j.contains("format")) {
    if (j["format"] != "harmonav.world") r.fail("format", "expected \"harmonav.world\", got " + j["format"].dump());
    if (!j.contains("version") || j["version"] != 1) r.fail("version", "expected 1");
  }
  World w;
  if (j.contains("name")) {
    if (!j["name"].is_string()) r.fail("name", "must be a string");
    w.name = j["name"];
  }
  if (!j.contains("start")) r.fail("start", "missing");
  const auto s = r.numbers(j["start"], "start", 2, 3);
  w.start = {s[0], s[1], s.size() == 3 ? s[2] : 0.0};
  if (!j.contains("goal")) r.fail("goal", "missing");
  w.goal = r.point(j["goal"], "goal");
  if (j.contains("goal_tolerance")) w.goal_tolerance = r.number(j["goal_tolerance"], "goal_tolerance");
  if (j.contains("reference_path_length"))
    w.reference_path_length = r.number(j["reference_path_length"], "reference_path_length");
  if (j.contains("obstacles")) {
    const json& obs = j["obstacles"];
    if (!obs.is_array()) r.fail("obstacles", "expected an array");
    for (std::size_t i = 0; i < obs.size(); ++i)
      w.obstacles.push_back(read_obstacle(r, obs[i], indexed("obstacles", static_cast<long>(i)), i));
  }
  if (j.contains("walls")) {
    const json& walls = j["walls"];
    if (!walls.is_array()) r.fail("walls", "expected an array");
    for (std::size_t i = 0; i < walls.size(); ++i)
      w.obstacles.push_back(read_wall(r, walls[i], indexed("walls", static_cast<long>(i))));
  }
  if (j.contains("floor")) {
    const json& f = j["floor"];
    r.keys(f, "floor", {"colour", "colour2", "tile", "grain", "noise"});
    if (f.contains("colour")) w.floor.colour = r.colour(f["colour"], "floor.colour");
    if (f.contains("colour2")) w.floor.colour2 = r.colour(f["colour2"], "floor.colour2");
    if (f.contains("tile")) w.floor.tile = r.number(f["tile"], "floor.tile");
    if (f.contains("grain")) w.floor.grain = r.number(f["grain"], "floor.grain");
    if (f.contains("noise")) w.floor.noise = r.number(f["noise"], "floor.noise");
  }
  if (j.contains("sky")) w.sky = r.colour(j["sky"], "sky");
  if (j.contains("light")) {
    const json& l = j["light"];
    r.keys(l, "light", {"gain", "variation", "period", "noise"});
    if (l.contains("gain")) w.light.gain = r.number(l["gain"], "light.gain");
    if (l.contains("variation")) w.light.variation = r.number(l["variation"], "light.variation");
    if (l.contains("period")) w.light.period = r.number(l["period"], "light.period");
    if (l.contains("noise")) w.light.noise = r.number(l["noise"], "light.noise");
  }
  try {
    w.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(e.field(), e.message(), src);
  }
  return w;
}

World load_world(const std::string& path) { return world_from_json(read_text_file(path), path); }

std::string world_to_json(const World& w, int indent) {
  auto colour = [](const Colour& c) { return json::array({c[0], c[1], c[2]}); };
  json obs = json::array();
  for (const auto& o : w.obstacles) {
    json jo = {{"shape", o.shape == Shape::cylinder ? "cylinder" : "box"},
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
      json m = {{"kind", o.motion.kind == MotionKind::line ? "line" : "circle"}, {"speed", o.motion.speed}};
      if (o.motion.kind == MotionKind::line) m["to"] = {o.motion.to.x(), o.motion.to.y()};
      if (o.motion.kind == MotionKind::circle) {
        m["centre"] = {o.motion.centre.x(), o.motion.centre.y()};
        m["clockwise"] = o.motion.clockwise;
      }
      jo["motion"] = m;
    }
    obs.push_back(jo);
  }
  json j = {{"format", "harmonav.world"},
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
    j["light"] = {{"gain", w.light.gain},
                  {"variation", w.light.variation},
                  {"period", w.light.period},
                  {"noise", w.light.noise}};
  if (std::isfinite(w.reference_path_length)) j["reference_path_length"] = w.reference_path_length;
  return j.dump(indent);
}

void save_world(const World& w, const std::string& path) { write_text_file_atomic(path, world_to_json(w, 2) + "\n"); }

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
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      clear[static_cast<std::size_t>(iy) * nx + ix] =
          static_cast<float>(still.clearance({x0 + ix * res, y0 + iy * res}, 0.0) - radius);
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
