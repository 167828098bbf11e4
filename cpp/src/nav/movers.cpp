// harmonav::nav: moving obstacles, estimated between looks.
#include "harmonav/nav/movers.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFarAway = 1e6;
constexpr double kMaxTurnRate = 1.5;  // [rad/s]: a circle of 0.2 m at 0.3 m/s
constexpr double kMaxExtent = 0.5;    // moved feet spread wider than this are a shifted wall, not a mover [m]
constexpr double kGate = 0.25;        // a track is found again within this of its prediction (plus its widening) [m]
constexpr double kTrailCell = 0.1;    // [m]
constexpr std::size_t kTrailCells = 200000;  // the trail is cleared past this many cells
constexpr std::size_t kHistory = 10;         // sightings kept per track
constexpr double kHistorySpan = 20.0;        // [s]
constexpr double kVelocityWindow = 2.5;      // a track's velocity: its sightings' over this long [s]
constexpr double kWallGap = 0.1;             // a course turns back this far from a wall, beyond its feet's spread [m]
constexpr double kFollowGap = 1.0;           // a track is followed through blobs this long after its last sighting [s]
constexpr double kFollowGate = 0.1;          // ... to a blob this near its prediction, plus its widening [m]
constexpr double kFollowSize = 0.05;   // ... whose spread differs from its feet's when first seen by this at most [m]
constexpr double kFollowExtent = 0.3;  // ... and is this at most (a mover's near half, not a wall's end) [m]
constexpr double kSameSpot = 0.01;     // births: looks from the same spot only (a still obstacle's feet the same) [m]
constexpr double kSameTurn = 0.02;     // ... and heading [rad]
constexpr double kFollowFit = 0.03;    // ... on a line within this (RMS) [m]
constexpr double kFollowStill = 0.05;  // a followed track slower than this stands still [m/s]
constexpr double kBirthWindow = 1.5;   // blobs of the looks this far back are held against a look's [s]
constexpr double kBirthShift = 0.06;   // a blob's middle moved this far at least: a mover [m]
constexpr double kBirthSpeed = 0.06;   // ... and this fast [m/s]
constexpr double kMiddleShift =
    0.54;  // a blob's middle: its centre this many spreads from the eye (a disc's near half)

long long trail_key(const Eigen::Vector2d& p) noexcept {
  // the cell's indices (clamped: a float beyond a long long's range has no defined conversion),
  // packed as two 32-bit halves in unsigned arithmetic (a negative index shifted is undefined)
  auto index = [](double v) {
    const double i = std::floor(v / kTrailCell);
    return i == i ? static_cast<long long>(std::clamp(i, -0x1p62, 0x1p62)) : 0LL;  // NaN: cell 0
  };
  const auto x = static_cast<unsigned long long>(index(p.x())), y = static_cast<unsigned long long>(index(p.y()));
  return static_cast<long long>((x << 32) ^ (y & 0xffffffffULL));
}

// The velocity of a track's prediction at time t (a centred difference, from `seen` on).
Eigen::Vector2d predicted_velocity(const MoverTrack& tr, double t) noexcept {
  const double h = 0.05, a = std::max(tr.seen, t - h), b = a + 2 * h;
  return (tr.predict(b) - tr.predict(a)) / (b - a);
}

double wrap(double a) noexcept {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The least-squares slope of y against t (y scalar or a vector); nullopt when the times spread
// less than `min_spread` (their sum of squared deviations) [s^2].
template <class Y>
std::optional<Y> slope(const std::vector<double>& t, const std::vector<Y>& y, double min_spread) {
  const std::size_t n = t.size();
  if (n < 2) return std::nullopt;
  double mt = 0.0;
  Y my = y[0] * 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mt += t[i];
    my += y[i];
  }
  mt /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double stt = 0.0;
  Y sty = y[0] * 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t[i] - mt) * (t[i] - mt);
    sty += (t[i] - mt) * (y[i] - my);
  }
  if (!(stt > min_spread)) return std::nullopt;
  return Y(sty / stt);
}

struct Circle {
  Eigen::Vector2d centre{0, 0};
  double radius{0.0}, angular_speed{0.0}, phase{0.0};  // phase: the angle at `seen`
};

// A circle through four sightings or more (algebraic least squares, then the angle about its
// centre against time), accepted when they lie on it (RMS 5 cm), cover 1 rad of it at least,
// turn one way and go at a mover's speed.
std::optional<Circle> fit_circle(const std::vector<MoverTrack::Sighting>& h, double seen, const MoverParams& p) {
  const std::size_t n = h.size();
  if (n < 4) return std::nullopt;
  Eigen::Vector2d mean(0, 0);
  for (const auto& s : h) mean += s.centre;
  mean /= static_cast<double>(n);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& s : h) {  // |q|^2 + D q.x + E q.y + F = 0
    const Eigen::Vector2d q = s.centre - mean;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  const double r2 = 0.25 * (x(0) * x(0) + x(1) * x(1)) - x(2);
  if (!x.allFinite() || !(r2 > 0.0)) return std::nullopt;
  Circle c;
  c.centre = mean - 0.5 * Eigen::Vector2d(x(0), x(1));
  c.radius = std::sqrt(r2);
  if (c.radius < 0.2 || c.radius > 3.0) return std::nullopt;
  double rms = 0.0, prev = 0.0;
  std::vector<double> times(n), angle(n);  // angle: unwrapped from the first sighting's
  int forward = 0, backward = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d q = h[i].centre - c.centre;
    rms += std::pow(q.norm() - c.radius, 2);
    const double a = std::atan2(q.y(), q.x());
    if (i > 0) {
      const double step = wrap(a - prev);
      angle[i] = angle[i - 1] + step;
      (step > 0 ? forward : backward) += 1;
    }
    prev = a;
    times[i] = h[i].t;
  }
  rms = std::sqrt(rms / static_cast<double>(n));
  const auto w = slope(times, angle, 1e-9);
  if (!w || rms > 0.05 || std::abs(angle.back()) < 1.0 || (forward > 0 && backward > 0)) return std::nullopt;
  const double speed = std::abs(*w) * c.radius;
  if (speed > 1.2 * p.max_speed || speed < p.min_speed) return std::nullopt;
  c.angular_speed = *w;
  // the angle at `seen` on the fitted line through the (time, angle) points
  double mt = 0.0, ma = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mt += times[i];
    ma += angle[i];
  }
  mt /= static_cast<double>(n);
  ma /= static_cast<double>(n);
  const Eigen::Vector2d q0 = h.front().centre - c.centre;
  c.phase = std::atan2(q0.y(), q0.x()) + ma + *w * (seen - mt);
  return c;
}

struct Detection {
  Eigen::Vector2d centre{0, 0};
  std::vector<Eigen::Vector2d> points;  // world frame
};

// The largest distance of a set of points from their centre.
double spread_of(const std::vector<Eigen::Vector2d>& relative) noexcept {
  double s = 0.0;
  for (const auto& q : relative) s = std::max(s, q.norm());
  return s;
}
}  // namespace

void MoverParams::validate() const {
  require_positive(cluster, "cluster");
  require(min_points >= 1, "min_points", "must be >= 1, got " + std::to_string(min_points));
  require_non_negative(free_evidence, "free_evidence");
  require_non_negative(still_gap, "still_gap");
  require_non_negative(min_speed, "min_speed");
  require_positive(max_speed, "max_speed");
  require_non_negative(growth, "growth");
  require_positive(forget, "forget");
  require_positive(look_interval, "look_interval");
  require_non_negative(linger, "linger");
  require_non_negative(max_look_gap, "max_look_gap");
  require_non_negative(margin, "margin");
  require_positive(horizon, "horizon");
  require_positive(max_give_way, "max_give_way");
  require_positive(fitted_forget, "fitted_forget");
  require_non_negative(fitted_growth, "fitted_growth");
  require_positive(follow_baseline, "follow_baseline");
}

Eigen::Vector2d MoverTrack::predict(double t) const noexcept {
  const double d = std::max(0.0, t - seen);
  if (!velocity_known) return centre;
  if (on_circle) {
    const double a = phase + angular_speed * d;
    return around + circle_radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  if (!course.empty()) {
    const double s = d / kCourseStep;
    const auto i = static_cast<std::size_t>(s);
    if (i + 1 >= course.size()) return course.back();
    const double f = s - static_cast<double>(i);
    return (1.0 - f) * course[i] + f * course[i + 1];
  }
  const double a = turn_rate * d;
  if (std::abs(a) < 1e-6) return centre + velocity * d;
  // constant speed and turn rate: the velocity turns by `a` over the time
  const double w = turn_rate;
  const Eigen::Vector2d disp(std::sin(a) * velocity.x() - (1.0 - std::cos(a)) * velocity.y(),
                             (1.0 - std::cos(a)) * velocity.x() + std::sin(a) * velocity.y());
  return centre + disp / w;
}

std::vector<Eigen::Vector2d> moved_in(const std::vector<Eigen::Vector2d>& feet, const cv::Mat& log_odds,
                                      const Eigen::Vector2d& origin, double resolution, const MoverParams& params) {
  std::vector<Eigen::Vector2d> out;
  if (log_odds.empty() || log_odds.type() != CV_32F || !(resolution > 0.0)) return out;
  const int span = static_cast<int>(std::ceil(params.still_gap / resolution));
  const float free_below = static_cast<float>(-params.free_evidence);
  for (const auto& p : feet) {
    const Eigen::Vector2d g = (p - origin) / resolution;
    if (!g.allFinite()) continue;
    const int c = static_cast<int>(std::floor(g.x())), r = static_cast<int>(std::floor(g.y()));
    if (r < 0 || c < 0 || r >= log_odds.rows || c >= log_odds.cols) continue;
    if (!(log_odds.at<float>(r, c) <= free_below)) continue;
    bool still = false;
    for (int dr = -span; dr <= span && !still; ++dr)
      for (int dc = -span; dc <= span && !still; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || cc < 0 || rr >= log_odds.rows || cc >= log_odds.cols) continue;
        if (std::hypot(dr, dc) * resolution > params.still_gap + 0.5 * resolution) continue;
        still = log_odds.at<float>(rr, cc) > 0.0f;
      }
    if (!still) out.push_back(p);
  }
  return out;
}

MoverWatch::MoverWatch(MoverParams params) : params_(params) { params_.validate(); }

bool MoverWatch::any_moving() const noexcept {
  for (const MoverTrack& tr : tracks_)
    if (tr.moving(params_.min_speed)) return true;
  return false;
}

bool MoverWatch::any_may_move() const noexcept {
  for (const MoverTrack& tr : tracks_)
    if (!tr.velocity_known || tr.moving(params_.min_speed)) return true;
  return false;
}

bool MoverWatch::on_trail(const Eigen::Vector2d& p) const {
  if (trail_.empty() || !p.allFinite()) return false;
  return trail_.count(trail_key(p)) > 0;
}

void MoverWatch::add_trail(const Eigen::Vector2d& p) {
  if (!p.allFinite()) return;
  if (trail_.size() >= kTrailCells) trail_.clear();
  // every cell within kTrailCell of p
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) trail_.insert(trail_key(p + kTrailCell * Eigen::Vector2d(dx, dy)));
}

// The circle the track's sightings lie on (fit_circle), else a straight course from its velocity,
// turned back where it meets a still obstacle.
void MoverWatch::fit_path(MoverTrack& tr, const std::function<bool(const Eigen::Vector2d&, double)>& still_near) const {
  tr.on_circle = false;
  tr.course.clear();
  if (!params_.paths || !tr.velocity_known) return;
  if (const auto circle = fit_circle(tr.history, tr.seen, params_)) {
    tr.on_circle = true;
    tr.around = circle->centre;
    tr.circle_radius = circle->radius;
    tr.angular_speed = circle->angular_speed;
    tr.phase = circle->phase;
    tr.velocity = circle->angular_speed * circle->radius * Eigen::Vector2d(-std::sin(tr.phase), std::cos(tr.phase));
    tr.turn_rate = circle->angular_speed;
    return;
  }
  if (tr.velocity.norm() < params_.min_speed) return;
  double body = 0.0;
  for (const auto& q : tr.points) body = std::max(body, q.norm());
  body += kWallGap;
  const int steps = static_cast<int>(std::ceil((params_.fitted_forget + params_.horizon) / MoverTrack::kCourseStep));
  Eigen::Vector2d p = tr.centre, v = tr.velocity;
  tr.course.reserve(static_cast<std::size_t>(steps) + 1);
  tr.course.push_back(p);
  for (int i = 0; i < steps; ++i) {
    Eigen::Vector2d q = p + v * MoverTrack::kCourseStep;
    if (still_near && still_near(q, body)) {  // turned back by a wall
      v = -v;
      q = p + v * MoverTrack::kCourseStep;
      if (still_near(q, body)) q = p;  // walled in: it stays
    }
    tr.course.push_back(q);
    p = q;
  }
}

void MoverWatch::update(double t, const std::vector<Eigen::Vector2d>& feet,
                        const std::vector<Eigen::Vector2d>& moved_feet,
                        const std::function<bool(const Eigen::Vector2d&)>& in_view,
                        const std::function<bool(const Eigen::Vector2d&, double)>& still_near,
                        const Eigen::Vector3d* eye) {
  if (!params_.enabled) return;
  // Which feet moved in; then the view's feet in groups (single link within `cluster`).
  const std::size_t n = feet.size();
  std::vector<char> moved(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& m : moved_feet)
      if ((feet[i] - m).squaredNorm() < 1e-6) {
        moved[i] = 1;
        break;
      }
  std::vector<int> group(n, -1);
  std::vector<Detection> found;
  std::vector<MoverWatch::Blob> blobs;  // the other compact groups, for the tracks not found among what moved in
  const double link2 = params_.cluster * params_.cluster;
  std::vector<std::size_t> queue;
  int groups = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (group[s] >= 0) continue;
    queue.assign(1, s);
    group[s] = groups;
    std::vector<std::size_t> members;
    while (!queue.empty()) {
      const std::size_t i = queue.back();
      queue.pop_back();
      members.push_back(i);
      for (std::size_t j = 0; j < n; ++j)
        if (group[j] < 0 && (feet[i] - feet[j]).squaredNorm() <= link2) {
          group[j] = groups;
          queue.push_back(j);
        }
    }
    ++groups;
    // The moved feet of the group: enough of them, and no wider than a mover.
    Eigen::Vector2d mc(0, 0);
    int count = 0;
    for (std::size_t i : members)
      if (moved[i]) {
        mc += feet[i];
        ++count;
      }
    if (count < params_.min_points) {
      if (!params_.follow || members.size() < static_cast<std::size_t>(params_.min_points)) continue;
      MoverWatch::Blob b;
      for (std::size_t i : members) b.centre += feet[i];
      b.centre /= static_cast<double>(members.size());
      for (std::size_t i : members) {
        b.points.push_back(feet[i]);
        b.spread = std::max(b.spread, (feet[i] - b.centre).norm());
      }
      if (b.spread <= kMaxExtent) blobs.push_back(std::move(b));
      continue;
    }
    mc /= count;
    double spread = 0.0;
    for (std::size_t i : members)
      if (moved[i]) spread = std::max(spread, (feet[i] - mc).norm());
    if (spread > kMaxExtent) continue;
    // The obstacle: the group's feet near the moved ones (not the wall it passes).
    Detection d;
    for (std::size_t i : members)
      if ((feet[i] - mc).norm() <= spread + params_.cluster) d.points.push_back(feet[i]);
    for (const auto& p : d.points) d.centre += p;
    d.centre /= static_cast<double>(d.points.size());
    found.push_back(std::move(d));
  }
  // Found again: the nearest detection to each track's prediction, within its gate, greedily.
  std::vector<char> taken(found.size(), 0), matched(tracks_.size(), 0);
  struct Pair {
    double distance;
    std::size_t track, detection;
  };
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const MoverTrack& tr = tracks_[k];
    const double dt = std::max(0.0, t - tr.seen);
    const double grow = !tr.velocity_known ? params_.max_speed : tr.fitted() ? params_.fitted_growth : params_.growth;
    const double gate = kGate + grow * dt;
    const Eigen::Vector2d p = tr.predict(t);
    for (std::size_t j = 0; j < found.size(); ++j) {
      const double d = (found[j].centre - p).norm();
      if (d <= gate) pairs.push_back({d, k, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  for (const Pair& pr : pairs) {
    if (matched[pr.track] || taken[pr.detection]) continue;
    matched[pr.track] = taken[pr.detection] = 1;
    MoverTrack& tr = tracks_[pr.track];
    const Detection& d = found[pr.detection];
    const double dt = t - tr.seen;
    if (dt > 0.05) {
      Eigen::Vector2d v = (d.centre - tr.centre) / dt;
      if (v.norm() > params_.max_speed) v *= params_.max_speed / v.norm();
      if (tr.velocity_known) {
        // paths: the prediction's own velocity now (on its circle, turned back at a wall), corrected
        // toward where it was found; else the last velocity turned on, averaged with this step's
        Eigen::Vector2d next;
        if (params_.paths) {
          next = predicted_velocity(tr, t) + 0.5 * (d.centre - tr.predict(t)) / dt;
          if (next.norm() > params_.max_speed) next *= params_.max_speed / next.norm();
        } else {
          next = 0.5 * rotate(tr.velocity, tr.turn_rate * dt) + 0.5 * v;
        }
        if (v.norm() > 0.08 && tr.velocity.norm() > 0.08) {
          const double w = wrap(std::atan2(v.y(), v.x()) - std::atan2(tr.velocity.y(), tr.velocity.x())) / dt;
          tr.turn_rate = std::clamp(0.5 * tr.turn_rate + 0.5 * w, -kMaxTurnRate, kMaxTurnRate);
        }
        tr.velocity = next;
      } else {
        tr.velocity = v;
        tr.velocity_known = true;
      }
    }
    tr.centre = d.centre;
    tr.points.clear();
    for (const auto& p : d.points) tr.points.push_back(p - d.centre);
    tr.seen = t;
    ++tr.sightings;
    tr.history.push_back({t, d.centre});
    tr.followed.clear();  // a detection's centre: not the whole blob's
    while (tr.history.size() > kHistory || (tr.history.size() > 1 && t - tr.history.front().t > kHistorySpan))
      tr.history.erase(tr.history.begin());
    if (params_.paths && tr.velocity_known) {  // the least-squares velocity of the recent sightings
      std::vector<double> times;
      std::vector<Eigen::Vector2d> places;
      for (const auto& h : tr.history)
        if (t - h.t <= kVelocityWindow) {
          times.push_back(h.t);
          places.push_back(h.centre);
        }
      if (times.size() >= 3)
        if (auto v = slope(times, places, 0.05)) {
          if (v->norm() > params_.max_speed) *v *= params_.max_speed / v->norm();
          tr.velocity = *v;
        }
    }
    if (tr.moving(params_.min_speed)) last_motion_ = t;
  }
  std::vector<char> used(blobs.size(), 0);
  if (eye && eye->allFinite())
    for (Blob& b : blobs) {  // the camera sees an obstacle's near side: its middle lies farther from the eye
      const Eigen::Vector2d away = b.centre - eye->head<2>();
      const double r = away.norm();
      b.middle = r > 1e-6 ? Eigen::Vector2d(b.centre + kMiddleShift * b.spread * away / r) : b.centre;
    }
  else
    for (Blob& b : blobs) b.middle = b.centre;
  if (params_.follow) follow(t, blobs, matched, used);
  if (params_.paths)  // the trail serves the courses only
    for (const Detection& d : found)
      for (const auto& p : d.points) add_trail(p);
  // Not found: dropped where the look saw its predicted place, or when not seen for long.
  std::vector<MoverTrack> kept;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const MoverTrack& tr = tracks_[k];
    const double keep = params_.paths && tr.fitted() ? params_.fitted_forget : params_.forget;
    if (!matched[k] && (t - tr.seen > keep || (in_view && in_view(tr.predict(t))))) continue;
    kept.push_back(tr);
    if (matched[k]) fit_path(kept.back(), still_near);
  }
  // New: the detections no track claimed.
  for (std::size_t j = 0; j < found.size(); ++j) {
    if (taken[j]) continue;
    MoverTrack tr;
    tr.centre = found[j].centre;
    for (const auto& p : found[j].points) tr.points.push_back(p - tr.centre);
    tr.size = spread_of(tr.points);
    tr.seen = t;
    tr.history.push_back({t, tr.centre});
    kept.push_back(std::move(tr));
  }
  tracks_.swap(kept);
  if (params_.follow) birth(t, blobs, used, eye);
}

// A compact obstacle that no track claims, seen by a look between follow_baseline and kBirthWindow
// before at least kBirthShift away (its middle, corrected for the view) at kBirthSpeed at least:
// a new moving track. The looks' blobs are kept for this over kBirthWindow.
void MoverWatch::birth(double t, std::vector<Blob>& blobs, const std::vector<char>& used, const Eigen::Vector3d* eye) {
  if (!eye || !eye->allFinite()) {
    past_.clear();
    return;
  }
  const Eigen::Vector2d at = eye->head<2>();
  while (!past_.empty() && t - past_.front().t > kBirthWindow) past_.erase(past_.begin());
  const PastLook* old = nullptr;  // the earliest look within the window, at least follow_baseline before
  for (const PastLook& pl : past_)
    if (t - pl.t >= params_.follow_baseline && (pl.eye.head<2>() - at).norm() <= kSameSpot &&
        std::abs(wrap(pl.eye.z() - eye->z())) <= kSameTurn) {
      old = &pl;
      break;
    }
  if (old) {
    const double dt = t - old->t;
    for (std::size_t j = 0; j < blobs.size(); ++j) {
      if (used[j]) continue;
      const Blob& b = blobs[j];
      bool claimed = false;  // a track there already
      for (const MoverTrack& tr : tracks_)
        if ((tr.predict(t) - b.centre).norm() < kGate) claimed = true;
      if (claimed) continue;
      // the blob it was: the nearest of the old look's (a slow mover: a fast one moves in), and
      // no other blob of this look nearer to that one (not a neighbour that the old look did not see)
      const Blob* was = nullptr;
      double best = std::min(kGate, kFollowGate + params_.max_speed * dt);
      for (const Blob& o : old->blobs) {
        const double d = (o.middle - b.middle).norm();
        if (d <= best && b.spread <= kFollowExtent && std::abs(o.spread - b.spread) <= kFollowSize) {
          best = d;
          was = &o;
        }
      }
      if (!was || best < kBirthShift || best < kBirthSpeed * dt) continue;
      bool mutual = true;
      for (std::size_t i = 0; i < blobs.size() && mutual; ++i)
        if (i != j && (blobs[i].middle - was->middle).norm() < best) mutual = false;
      if (!mutual) continue;
      MoverTrack tr;
      tr.centre = b.centre;
      for (const auto& p : b.points) tr.points.push_back(p - b.centre);
      tr.size = b.spread;
      tr.seen = t;
      tr.sightings = 2;
      tr.velocity = (b.middle - was->middle) / dt;
      if (tr.velocity.norm() > params_.max_speed) tr.velocity *= params_.max_speed / tr.velocity.norm();
      tr.velocity_known = true;
      tr.history.push_back({t, tr.centre});
      tr.followed.push_back({old->t, was->middle});
      tr.followed.push_back({t, b.middle});
      if (tr.moving(params_.min_speed)) last_motion_ = t;
      tracks_.push_back(std::move(tr));
    }
  }
  past_.push_back({t, *eye, std::move(blobs)});
}

// The tracks not found among what moved in, followed through the look's compact blobs: each to
// the nearest within a tight gate of where it was last followed to (or its prediction), of about
// its size when first seen, greedily. The centre of a whole blob is not that of a detection (the
// feet near the moved ones), so the followed sightings are kept apart (MoverTrack::followed) and
// their least-squares velocity, once they span `follow_baseline`, is what counts. A still
// obstacle's feet drift as the view changes: the track takes what following found (its place,
// its velocity; it is then found again and not dropped) only once two such velocities in a row are
// kFollowStill or faster, or while it is moving already; till then it stays as it was.
void MoverWatch::follow(double t, const std::vector<Blob>& blobs, std::vector<char>& matched, std::vector<char>& used) {
  struct Pair {
    double distance;
    std::size_t track, blob;
  };
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    if (matched[k]) continue;
    const MoverTrack& tr = tracks_[k];
    const bool moving = tr.moving(params_.min_speed);
    const double last = tr.followed.empty() ? tr.seen : tr.followed.back().t, dt = t - last;
    if (!(dt > 0.0) || dt > kFollowGap) continue;
    // the followed sightings are middles, the track's centre a centre
    const bool middles = !tr.followed.empty();
    const Eigen::Vector2d p = !middles ? tr.predict(t)
                              : moving ? Eigen::Vector2d(tr.followed.back().centre + tr.velocity * dt)
                                       : tr.followed.back().centre;
    const double gate = kFollowGate + (moving ? params_.growth : params_.max_speed) * dt;
    for (std::size_t j = 0; j < blobs.size(); ++j) {
      const double d = ((middles ? blobs[j].middle : blobs[j].centre) - p).norm();
      if (d <= gate && blobs[j].spread <= kFollowExtent && std::abs(blobs[j].spread - tr.size) <= kFollowSize)
        pairs.push_back({d, k, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<char> followed(tracks_.size(), 0);
  for (const Pair& pr : pairs) {
    if (followed[pr.track] || used[pr.blob]) continue;
    followed[pr.track] = used[pr.blob] = 1;
    MoverTrack& tr = tracks_[pr.track];
    const Blob& b = blobs[pr.blob];
    tr.followed.push_back({t, b.middle});
    while (tr.followed.size() > 1 && t - tr.followed.front().t > kVelocityWindow)
      tr.followed.erase(tr.followed.begin());
    std::vector<double> times;
    std::vector<Eigen::Vector2d> places;
    for (const auto& h : tr.followed) {
      times.push_back(h.t);
      places.push_back(h.centre);
    }
    if (!(times.back() - times.front() >= params_.follow_baseline)) continue;
    auto v = slope(times, places, 1e-9);
    if (!v) continue;
    // the sightings on a line at that velocity (a blob that took other feet, of a neighbouring post, jumps)
    double mt = 0.0, rms = 0.0;
    Eigen::Vector2d mp(0, 0);
    for (std::size_t i = 0; i < times.size(); ++i) {
      mt += times[i];
      mp += places[i];
    }
    mt /= static_cast<double>(times.size());
    mp /= static_cast<double>(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) rms += (places[i] - mp - *v * (times[i] - mt)).squaredNorm();
    rms = std::sqrt(rms / static_cast<double>(times.size()));
    if (v->norm() > params_.max_speed) *v *= params_.max_speed / v->norm();
    const bool moving = tr.moving(params_.min_speed);  // a track already moving (what moved in, a birth) counts as one
    if (rms > kFollowFit) {
      tr.fast_follows = 0;
      continue;
    }
    tr.fast_follows = v->norm() >= kFollowStill ? std::max(tr.fast_follows, moving ? 1 : 0) + 1 : 0;
    if (tr.fast_follows < 2 && !moving) continue;
    matched[pr.track] = 1;
    tr.centre = b.centre;
    tr.points.clear();
    for (const auto& q : b.points) tr.points.push_back(q - b.centre);
    tr.seen = t;
    ++tr.sightings;
    tr.velocity = *v;
    tr.velocity_known = true;
    if (tr.moving(params_.min_speed)) last_motion_ = t;
  }
}

double MoverWatch::clearance(const Eigen::Vector2d& p, double t, bool moving_only) const noexcept {
  double best = kFarAway;
  for (const MoverTrack& tr : tracks_) {
    if (moving_only && tr.velocity_known && !tr.moving(params_.min_speed)) continue;
    const bool fitted = params_.paths && tr.fitted();
    const double dt = std::clamp(t - tr.seen, 0.0, fitted ? params_.fitted_forget : params_.forget);
    // without a velocity: anywhere within max_speed, over one look's interval at most for moving_only
    // (the next look sees it again; a still obstacle seen anew must not block the way for long)
    const double widen = !tr.velocity_known
                             ? params_.max_speed * (moving_only ? std::min(dt, params_.look_interval) : dt)
                         : fitted ? params_.fitted_growth * dt
                                  : params_.growth * dt;
    const Eigen::Vector2d c = tr.predict(tr.seen + dt);
    double d = std::numeric_limits<double>::infinity();
    for (const auto& q : tr.points) d = std::min(d, (p - c - q).norm());
    if (tr.points.empty()) d = (p - c).norm();
    best = std::min(best, d - widen);
  }
  return best;
}

double MoverWatch::clearance_standing(const Eigen::Vector2d& p, double t, double duration,
                                      bool moving_only) const noexcept {
  double best = kFarAway;
  const int n = std::max(1, static_cast<int>(std::ceil(duration / 0.1)));
  for (int i = 0; i <= n; ++i) best = std::min(best, clearance(p, t + duration * i / n, moving_only));
  return best;
}

}  // namespace harmonav::nav
