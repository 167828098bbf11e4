// harmonav::nav: the guard stage.
#include "harmonav/nav/guard.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::nav {

void GuardParams::validate() const { require_non_negative(margin, "margin"); }

Guard::Guard(GuardParams params, double robot_radius) : params_(params), radius_(robot_radius) {
  params_.validate();
  require_positive(radius_, "robot_radius");
}

bool Guard::allows(FloorMap& map, const sim::Pose& e, const StepCommand& s, double dt) noexcept {
  if (!params_.enabled) return true;
  const Eigen::Vector2d here(e.x, e.y);
  double c_next;
  if (s.turn_time < dt) {  // the turn, then the straight part in pieces of at most 5 cm
    sim::Pose p = sim::unicycle_step(e, s.body.v, s.body.omega, s.turn_time);
    c_next = map.clearance({p.x, p.y});
    const double rest = s.v_after * (dt - s.turn_time);
    const int pieces = std::max(1, static_cast<int>(std::ceil(rest / 0.05)));
    for (int m = 1; m <= pieces; ++m)
      c_next = std::min(c_next, map.clearance({p.x + rest * m / pieces * std::cos(p.phi),
                                               p.y + rest * m / pieces * std::sin(p.phi)}));
  } else {
    c_next = map.clearance(here + s.body.v * dt * Eigen::Vector2d(std::cos(e.phi), std::sin(e.phi)));
  }
  return !(c_next < radius_ + params_.margin && c_next < map.clearance(here));
}

}  // namespace harmonav::nav
