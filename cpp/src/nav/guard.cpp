// harmonav::nav: the guard stage.
#include "harmonav/nav/guard.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kRim = 24;  // points on the footprint's rim checked for unseen floor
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

GuardVerdict Guard::check(FloorMap& map, const sim::Pose& e, const StepCommand& s, double dt, double margin,
                          const MoverWatch* movers, double t) noexcept {
  GuardVerdict out;
  if (!params_.enabled) return out;
  const double keep = margin < 0.0 ? params_.margin : std::clamp(margin, params_.min_margin, params_.margin);
  const Eigen::Vector2d here(e.x, e.y);
  const double c_here = map.clearance(here);
  // The footprint's centre over the step: the turn part, then the straight part, every 2 cm at most.
  const double turn = std::clamp(s.turn_time, 0.0, dt);
  const double arc = std::abs(s.body.v) * turn, rest = std::max(0.0, s.v_after) * (dt - turn);
  const int n_arc = std::max(1, static_cast<int>(std::ceil(arc / 0.02)));
  const int n_rest = turn < dt ? std::max(1, static_cast<int>(std::ceil(rest / 0.02))) : 0;
  const sim::Pose end_turn = sim::unicycle_step(e, s.body.v, s.body.omega, turn);
  const double res = map.resolution();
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
    const double c = map.clearance(q);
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
      if ((b - here).norm() <= radius_ + res) continue;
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
