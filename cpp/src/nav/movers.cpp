// harmonav::nav: moving obstacles, estimated between looks.
#include "harmonav/nav/movers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFarAway = 1e6;
constexpr double kMaxTurnRate = 1.5;  // [rad/s]: a circle of 0.2 m at 0.3 m/s
constexpr double kMaxExtent = 0.5;    // moved feet spread wider than this are a shifted wall, not a mover [m]
constexpr double kGate = 0.25;        // a track is found again within this of its prediction (plus its widening) [m]

double wrap(double a) noexcept {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

struct Detection {
  Eigen::Vector2d centre{0, 0};
  std::vector<Eigen::Vector2d> points;  // world frame
};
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
}

Eigen::Vector2d MoverTrack::predict(double t) const noexcept {
  const double d = std::max(0.0, t - seen);
  if (!velocity_known) return centre;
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

void MoverWatch::update(double t, const std::vector<Eigen::Vector2d>& feet,
                        const std::vector<Eigen::Vector2d>& moved_feet,
                        const std::function<bool(const Eigen::Vector2d&)>& in_view) {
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
    if (count < params_.min_points) continue;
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
    const double gate = kGate + (tr.velocity_known ? params_.growth : params_.max_speed) * dt;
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
        const Eigen::Vector2d before = rotate(tr.velocity, tr.turn_rate * dt);
        if (v.norm() > 0.08 && tr.velocity.norm() > 0.08) {
          const double w = wrap(std::atan2(v.y(), v.x()) - std::atan2(tr.velocity.y(), tr.velocity.x())) / dt;
          tr.turn_rate = std::clamp(0.5 * tr.turn_rate + 0.5 * w, -kMaxTurnRate, kMaxTurnRate);
        }
        tr.velocity = 0.5 * before + 0.5 * v;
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
    if (tr.moving(params_.min_speed)) last_motion_ = t;
  }
  // Not found: dropped where the look saw its predicted place, or when not seen for long.
  std::vector<MoverTrack> kept;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const MoverTrack& tr = tracks_[k];
    if (!matched[k] && (t - tr.seen > params_.forget || (in_view && in_view(tr.predict(t))))) continue;
    kept.push_back(tr);
  }
  // New: the detections no track claimed.
  for (std::size_t j = 0; j < found.size(); ++j) {
    if (taken[j]) continue;
    MoverTrack tr;
    tr.centre = found[j].centre;
    for (const auto& p : found[j].points) tr.points.push_back(p - tr.centre);
    tr.seen = t;
    kept.push_back(std::move(tr));
  }
  tracks_.swap(kept);
}

double MoverWatch::clearance(const Eigen::Vector2d& p, double t, bool moving_only) const noexcept {
  double best = kFarAway;
  for (const MoverTrack& tr : tracks_) {
    if (moving_only && tr.velocity_known && !tr.moving(params_.min_speed)) continue;
    const double dt = std::clamp(t - tr.seen, 0.0, params_.forget);
    // without a velocity: anywhere within max_speed, over one look's interval at most for moving_only
    // (the next look sees it again; a still obstacle seen anew must not block the way for long)
    const double widen = tr.velocity_known
                             ? params_.growth * dt
                             : params_.max_speed * (moving_only ? std::min(dt, params_.look_interval) : dt);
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
