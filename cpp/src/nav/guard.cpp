// harmonav::nav: the guard stage.
#include "harmonav/nav/guard.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kRim = 24;            // points on the footprint's rim checked for unseen floor
constexpr double kSquare = 0.05;    // the remembered feet's squares [m]
constexpr double kSameFoot = 0.01;  // a foot this near one remembered is not kept again [m]
constexpr std::size_t kPerSquare = 16;
constexpr double kCellSpan = 0.075;  // more than a map cell's diagonal: how far a remembered foot can be nearer [m]

std::int64_t square_key(std::int64_t i, std::int64_t j) noexcept {
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(j));
}
std::int64_t square_of(double v) noexcept { return static_cast<std::int64_t>(std::floor(v / kSquare)); }
}  // namespace

void GuardParams::validate() const {
  require_in_range(back_off, 0.0, 0.5, "back_off");
  require_non_negative(margin, "margin");
  require_non_negative(min_margin, "min_margin");
  require(min_margin <= margin, "min_margin",
          "must not exceed margin (" + detail::to_text(margin) + " m), got " + detail::to_text(min_margin));
}

Guard::Guard(GuardParams params, double robot_radius) : params_(params), radius_(robot_radius) {
  params_.validate();
  require_positive(radius_, "robot_radius");
}

void Guard::remember(const std::vector<Eigen::Vector2d>& feet) {
  for (const Eigen::Vector2d& f : feet) {
    if (!f.allFinite()) continue;
    std::vector<Eigen::Vector2f>& in = feet_[square_key(square_of(f.x()), square_of(f.y()))];
    const Eigen::Vector2f g = f.cast<float>();
    bool known = in.size() >= kPerSquare;
    for (const Eigen::Vector2f& h : in)
      if ((h - g).norm() < kSameFoot) known = true;
    if (!known) in.push_back(g);
  }
}

double Guard::clearance(FloorMap& map, const Eigen::Vector2d& p) const noexcept {
  double best = map.clearance(p);
  // A remembered foot lies in an occupied cell whose own foot is within a cell's diagonal of it.
  const double reach = std::min(best, radius_ + params_.margin + kCellSpan);
  if (feet_.empty() || best >= radius_ + params_.margin + kCellSpan) return best;
  const std::int64_t i0 = square_of(p.x() - reach), i1 = square_of(p.x() + reach);
  const std::int64_t j0 = square_of(p.y() - reach), j1 = square_of(p.y() + reach);
  const Eigen::Vector2f q = p.cast<float>();
  for (std::int64_t i = i0; i <= i1; ++i)
    for (std::int64_t j = j0; j <= j1; ++j) {
      const auto it = feet_.find(square_key(i, j));
      if (it == feet_.end()) continue;
      for (const Eigen::Vector2f& f : it->second) {
        const double d = static_cast<double>((f - q).norm());
        if (d < best && map.occupied(f.cast<double>())) best = d;
      }
    }
  return best;
}

GuardVerdict Guard::check(FloorMap& map, const sim::Pose& e, const StepCommand& s, double dt, double margin,
                          const MoverWatch* movers, double t) noexcept {
  GuardVerdict out;
  if (!params_.enabled) return out;
  const double keep = margin < 0.0 ? params_.margin : std::clamp(margin, params_.min_margin, params_.margin);
  const Eigen::Vector2d here(e.x, e.y);
  const double c_here = clearance(map, here);
  // The footprint's centre over the step: the turn part, then the straight part, every 2 cm at most.
  const double turn = std::clamp(s.turn_time, 0.0, dt);
  const double arc = std::abs(s.body.v) * turn, rest = std::max(0.0, s.v_after) * (dt - turn);
  const int n_arc = std::max(1, static_cast<int>(std::ceil(arc / 0.02)));
  const int n_rest = turn < dt ? std::max(1, static_cast<int>(std::ceil(rest / 0.02))) : 0;
  const sim::Pose end_turn = sim::unicycle_step(e, s.body.v, s.body.omega, turn);
  const bool watch = movers && !movers->tracks().empty();
  for (int m = 1; m <= n_arc + n_rest; ++m) {
    Eigen::Vector2d q;
    double when;  // into the step [s]
    if (m <= n_arc) {
      when = turn * m / n_arc;
      const sim::Pose p = sim::unicycle_step(e, s.body.v, s.body.omega, when);
      q = {p.x, p.y};
    } else {
      const double d = rest * (m - n_arc) / n_rest;
      when = turn + (dt - turn) * (m - n_arc) / n_rest;
      q = {end_turn.x + d * std::cos(end_turn.phi), end_turn.y + d * std::sin(end_turn.phi)};
    }
    const double c = clearance(map, q);
    out.clearance = std::min(out.clearance, c);
    if (c < radius_ + keep && c < c_here - 1e-4) {  // nearer to an obstacle than allowed, and coming nearer
      out.allowed = false;
      out.where = q;
      return out;
    }
    if (watch) {  // a mover where it will be then: nearer than allowed, and nearer than standing still
      const double cm = movers->clearance(q, t + when);
      if (cm < radius_ + params_.margin && cm < movers->clearance(here, t + when) - 1e-4) {
        out.allowed = false;
        out.mover = true;
        out.where = q;
        return out;
      }
    }
    if (!params_.unknown || (q - here).norm() < 1e-9) continue;
    // Floor the footprint would cover that it does not cover now must have been seen.
    for (int k = 0; k < kRim; ++k) {
      const double a = 2.0 * kPi * k / kRim;
      const Eigen::Vector2d b = q + radius_ * Eigen::Vector2d(std::cos(a), std::sin(a));
      // The floor under the footprint now is floor (the robot stands on it); beyond it, none is
      // skipped: steps shorter than a cell (1.5 cm at 0.15 m/s, a pivot's few millimetres) add up.
      if ((b - here).norm() <= radius_ + 1e-3) continue;
      if (!map.known(b)) {
        out.allowed = false;
        out.unknown = true;
        out.where = b;
        return out;
      }
    }
  }
  return out;
}

}  // namespace harmonav::nav
