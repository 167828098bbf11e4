// harmonav::nav: the guard stage of the navigation loop: before a commanded step
// is driven, the footprint is predicted over it from the commanded wheels and
// checked against the floor map; a step that would bring the robot onto an
// obstacle seen before is not driven.
#pragma once

#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

struct GuardParams {
  bool enabled{true};     //!< stop a step that would bring the footprint onto an obstacle of the floor map
  double margin{0.05};    //!< the guard keeps this much beyond the robot radius from mapped obstacles [m]
  void validate() const;  //!< throws ConfigError
};

class Guard {
 public:
  //! Throws ConfigError for bad parameters or radius.
  Guard(GuardParams params, double robot_radius);
  const GuardParams& params() const noexcept { return params_; }
  //! Whether the commanded step, from the estimated pose `from`, may be driven. A step that
  //! ends nearer than radius + margin to a mapped obstacle is refused unless it moves away
  //! from the obstacle. Always true when disabled. Never throws.
  bool allows(FloorMap& map, const sim::Pose& from, const StepCommand& step, double dt) noexcept;

 private:
  GuardParams params_;
  double radius_;
};

}  // namespace harmonav::nav
